package org.netconsole.bench;

import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.output.GroundTruth;

/**
 * What each loss profile does to a 3-lap track walk, seeds 0..5 (docs/SIMULATOR.md, "Loss
 * profiles"). Run: {@code java -cp bench/target/benchmarks.jar org.netconsole.bench.LossProfileReport}.
 */
public final class LossProfileReport {
    private LossProfileReport() {}

    public static void main(String[] args) {
        System.out.println("profile seed lines missing loss% duplicates eepromCorrupted eepromLost corruptFrames");
        for (LossProfile p : new LossProfile[] {LossProfile.CLEAN, LossProfile.FIELD, LossProfile.HARSH}) {
            for (int seed = 0; seed < 6; seed++) {
                GroundTruth.Summary s = FieldTest.run(ScenarioSpec.track(3), seed, p, Dialect.TINYOS1)
                        .truth()
                        .summary();
                System.out.printf(
                        "%s %d %d %d %.2f %d %d %d %d%n",
                        p.name(),
                        seed,
                        s.lines(),
                        s.linesMissing(),
                        100 * s.lossShare(),
                        s.duplicateCopies(),
                        s.corruptedLines(),
                        s.eepromLostLines(),
                        s.relayFramesCorrupted());
            }
        }
    }
}
