package org.netconsole.bench;

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.netconsole.core.text.AsciiBytes;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * {@link AsciiBytes#append(int)} on the numbers of decode's EXFIL lines, as the 25 MiB 1.x capture has them: the
 * frame's offset (35 bytes a frame), the line's sequence number and tick (7 a line), and the six axes in the
 * capture's ranges (ax, ay -300..299, az 600..1399, mx, my -2000..1999, mz -5000..4999: 1-4 digits, either sign).
 * Per op: 9,000 numbers.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(2)
public class NumberWriterBenchmark {
    private static final int LINES = 1000;
    private static final int[] AXIS_FROM = {-300, -300, 600, -2000, -2000, -5000};
    private static final int[] AXIS_TO = {300, 300, 1400, 2000, 2000, 5000};
    private final int[] values = new int[9 * LINES];
    private final AsciiBytes out = new AsciiBytes(16 * values.length);

    @Setup
    public void makeLines() {
        SplittableRandom r = new SplittableRandom(7);
        for (int i = 0; i < LINES; i++) {
            values[9 * i] = 4_000_000 + 35 * i;
            values[9 * i + 1] = 50_000 + i;
            values[9 * i + 2] = 5_000_000 + 7 * i;
            for (int j = 0; j < 6; j++) {
                values[9 * i + 3 + j] = r.nextInt(AXIS_FROM[j], AXIS_TO[j]);
            }
        }
    }

    @Benchmark
    public int exfilNumbers() {
        out.reset();
        for (int v : values) {
            out.append(v).append(',');
        }
        return out.size();
    }
}
