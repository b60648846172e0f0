package org.netconsole.bench;

import java.util.List;
import java.util.concurrent.TimeUnit;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.StepTable;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryBuffer;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Steps 3-6 (length, heading with calibration/rotation/declination, gap compensation, positions)
 * re-run from a prepared session: what the GUI does on every slider move. A 2-hour session at
 * about 3.5 steps/s is 25,000 steps; target <= 5 ms. Each invocation moves the knobs, as a
 * dragged slider does.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class TrajectoryBenchmark {
    @Param("25000")
    public int steps;

    private StepTable table;
    private final TrajectoryBuffer buffer = new TrajectoryBuffer();
    private int tick;

    @Setup(Level.Trial)
    public void prepare() {
        List<SessionLines> s = DeadReckoning.reassemble(SyntheticSession.exfil(steps, 0.02, 0.05, 3));
        PreparedSession p = DeadReckoning.prepare(s.get(0), DetectorSettings.DEFAULTS);
        table = p.table();
        int n = table.size();
        System.out.println("\nsteps: " + n + " (" + table.inferredSteps() + " interpolated)");
    }

    /** Into reused arrays, as the GUI does: no allocation. */
    @Benchmark
    public double rerunInto() {
        tick++;
        TrajectoryParams p = new TrajectoryParams(
                0.50 + (tick % 100) * 0.001,
                2.0,
                tick % 360,
                0,
                0,
                new CompassCalibration(1.05, 1.0, 0.3 + (tick % 7) * 0.1, -0.2, "manual"));
        Trajectory t = table.computeInto(p, buffer);
        return t.distanceM() + t.endEast();
    }

    /** With fresh result arrays. */
    @Benchmark
    public double rerunAllocating() {
        tick++;
        Trajectory t = table.compute(
                new TrajectoryParams(0.50 + (tick % 100) * 0.001, 2.0, tick % 360, 0, 0, CompassCalibration.NONE));
        return t.distanceM() + t.endEast();
    }
}
