package org.netconsole.core.dr;

import org.netconsole.core.step.ExtremumColumns;

/**
 * The step extrema inside (or outside) a span of time, counted and picked, for {@link PreparedSession}'s fields. Each
 * is a method over {@link #CHUNK} steps a call: compiled by invocation (the pipeline's warm-up makes most calls)
 * instead of interpreted until the loop's OSR compile after ~60,000 of a day's steps; the steps in the same order as
 * one loop (docs/PERFORMANCE.md "Branch speed20").
 */
final class StepSpans {
    /** Steps a call takes. */
    private static final int CHUNK = 64;

    private StepSpans() {}

    /**
     * A span of the session's time at its sample rate: the extrema inside {@code fromS..toS} ({@code inside}) or
     * outside it.
     */
    record Span(double sampleRateHz, double fromS, double toS, boolean inside) {
        boolean holds(int tick) {
            double t = tick / sampleRateHz;
            return (t >= fromS && t <= toS) == inside;
        }
    }

    /**
     * Where picked extrema are read and written: (fx, fy, fz) per extremum (step i's maximum at 2i, its minimum at
     * 2i + 1), (x, y, z) from index 0; x null: only counted, z null: no Hz.
     */
    record Pick(double[] fx, double[] fy, double[] fz, double[] x, double[] y, double[] z) {
        static final Pick COUNT = new Pick(null, null, null, null, null, null);
    }

    /** Steps 0..n-1's extrema inside (or outside) the span picked into {@code pick}; how many. */
    static int field(ExtremumColumns max, ExtremumColumns min, int n, Span span, Pick pick) {
        int c = 0;
        for (int i = 0; i < n; i += CHUNK) {
            c = field(max, min, span, pick, c, i, Math.min(n, i + CHUNK));
        }
        return c;
    }

    /** How many of steps 0..n-1's extrema lie inside (or outside) the span: {@link #field} writing nothing. */
    static int count(ExtremumColumns max, ExtremumColumns min, int n, Span span) {
        return field(max, min, n, span, Pick.COUNT);
    }

    /** Steps from..to-1's extrema inside (or outside) the span appended from index c on; the count after. */
    private static int field(ExtremumColumns max, ExtremumColumns min, Span span, Pick pick, int c, int from, int to) {
        final double[] x = pick.x;
        final double[] y = pick.y;
        final double[] z = pick.z;
        for (int i = from; i < to; i++) {
            for (int j = 0; j < 2; j++) {
                if (span.holds(j == 0 ? max.tick(i) : min.tick(i))) {
                    if (x != null) {
                        x[c] = pick.fx[2 * i + j];
                        y[c] = pick.fy[2 * i + j];
                        if (z != null) {
                            z[c] = pick.fz[2 * i + j];
                        }
                    }
                    c++;
                }
            }
        }
        return c;
    }
}
