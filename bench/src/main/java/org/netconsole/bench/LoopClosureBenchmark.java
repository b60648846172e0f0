package org.netconsole.bench;

import java.util.concurrent.TimeUnit;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.LoopClosureBuffer;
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
 * What the GUI's Close loop adds to a knob move (issue 7): the compass-rule closure of the whole walk
 * into the reused arrays of a {@link LoopClosureBuffer}, alone, on the 2-hour session of
 * {@link KnobRepaintBenchmark} (25 000 steps). Steps 3-6 into their reused buffer are measured beside
 * it for scale.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = "-Djava.awt.headless=true")
public class LoopClosureBenchmark {
    @Param("25000")
    public int steps;

    private SessionAnalysis analysis;
    private Trajectory open;
    private LoopClosure whole;
    private final LoopClosureBuffer closer = new LoopClosureBuffer();
    private int tick;

    @Setup(Level.Trial)
    public void prepare() {
        analysis = SessionAnalysis.prepare(
                SyntheticSession.exfil(steps, 0.02, 0.05, 3),
                new SessionKey(0x8001, 1),
                DetectorSettings.DEFAULTS,
                p -> {},
                () -> false);
        // fresh arrays, not the analysis' buffer: the closure's input stays as it is
        open = analysis.prepared().table().compute(analysis.params(analysis.defaults()));
        whole = LoopClosureBuffer.wholeWalk(open);
    }

    @Benchmark
    public double closeTheWalk() {
        return closer.close(open, whole).spanM();
    }

    @Benchmark
    public double stepsThreeToSix() {
        tick++;
        return analysis.compute(
                        analysis.defaults().with(org.netconsole.app.session.Knobs.Knob.K, 0.50 + (tick % 100) * 0.001))
                .distanceM();
    }
}
