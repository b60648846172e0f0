package org.netconsole.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;

/**
 * CPU time (this thread) of a 3-lap track simulation, repeated: on a machine shared with other
 * builds, wall-clock JMH figures mostly measure the contention; thread CPU time does not. Run:
 * {@code java -cp bench/target/benchmarks.jar org.netconsole.bench.SimulatorCpuTime [runs]}.
 */
public final class SimulatorCpuTime {
    private SimulatorCpuTime() {}

    public static void main(String[] args) {
        int runs = args.length > 0 ? Integer.parseInt(args[0]) : 10;
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        for (int i = 0; i < runs; i++) {
            long c0 = mx.getCurrentThreadCpuTime();
            long w0 = System.nanoTime();
            FieldTest.run(ScenarioSpec.track(3), i, LossProfile.FIELD, Dialect.TINYOS1);
            System.out.printf(
                    "run %d: cpu %.0f ms, wall %.0f ms%n",
                    i, (mx.getCurrentThreadCpuTime() - c0) / 1e6, (System.nanoTime() - w0) / 1e6);
        }
    }
}
