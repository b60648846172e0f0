package org.netconsole.bench;

import java.util.concurrent.TimeUnit;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One whole simulated field test (walker, sensor physics, firmware, network, both UART captures,
 * truth records; not the JSON writing): the paper's 14-minute 3-lap track walk and the 75 m
 * straight walk. Target: a 3-lap walk well under a second or two.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 3)
@Measurement(iterations = 5, time = 3)
@Fork(1)
public class SimulatorBenchmark {
    @Param({"track3", "straight75"})
    public String scenario;

    @Param({"field"})
    public String profile;

    @Benchmark
    public SimulationResult fieldTest() {
        ScenarioSpec spec = scenario.equals("track3") ? ScenarioSpec.track(3) : ScenarioSpec.straight(75);
        return FieldTest.run(spec, 1, LossProfile.byName(profile), Dialect.TINYOS1);
    }
}
