package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;

/**
 * Issue 12 section 2: the stand between the calibration circle and the 75 m walk lost single lines only (our
 * simulator's seed 10, field loss). Its noise lines between those holes are not walking: no steps inferred there
 * (before, three steps filled the stand, and K came out 2.6 % low).
 */
class KWalkStandTest {
    @TempDir
    Path dir;

    @Test
    void singleLinesLostInTheStandAfterTheCircleAddNoSteps() throws Exception {
        double clean = k(LossProfile.CLEAN, 10);
        assertThat(k(LossProfile.FIELD, 10)).isCloseTo(clean, within(0.005 * clean));
    }

    /**
     * The 40-line gap of harsh loss over the stand after the circle and the walk's first steps (seeds 5 and 18): the
     * stand's edges write fewer noise extrema than its middle, and the walk's steps come at the walk's cadence, not
     * the circle's. Before, K came out 1.2 and 2.8 % low (two and three steps too many in the hole).
     */
    @Test
    void aGapOverTheStandAndTheWalksStartKeepsKWithinOnePercent() throws Exception {
        for (long seed : new long[] {5, 18}) {
            double clean = k(LossProfile.CLEAN, seed);
            assertThat(k(LossProfile.HARSH, seed)).as("seed %d", seed).isCloseTo(clean, within(0.01 * clean));
        }
    }

    private double k(LossProfile loss, long seed) throws Exception {
        Path cap = dir.resolve(loss.name() + seed + ".uart");
        Files.write(
                cap,
                FieldTest.run(ScenarioSpec.straight(75), seed, loss, Dialect.TINYOS1)
                        .relayCapture());
        var r = DrCommandsTest.run("calibrate-k", cap.toString(), "--distance", "75");
        assertThat(r.code()).as(r.err()).isZero();
        return Double.parseDouble(r.out().strip());
    }
}
