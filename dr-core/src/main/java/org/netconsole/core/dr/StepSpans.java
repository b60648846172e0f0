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
     * Steps 0..n-1's extrema inside (or outside) fromS..toS written to (x, y, z) from index 0 (x null: only counted,
     * z null: no Hz); how many.
     */
    static int field(
            ExtremumColumns max,
            ExtremumColumns min,
            int n,
            double sampleRateHz,
            double fromS,
            double toS,
            boolean inside,
            double[] fx,
            double[] fy,
            double[] fz,
            double[] x,
            double[] y,
            double[] z) {
        int c = 0;
        for (int i = 0; i < n; i += CHUNK) {
            c = field(max, min, sampleRateHz, fromS, toS, inside, fx, fy, fz, x, y, z, c, i, Math.min(n, i + CHUNK));
        }
        return c;
    }

    /** How many of steps 0..n-1's extrema lie inside (or outside) fromS..toS: {@link #field} writing nothing. */
    static int count(
            ExtremumColumns max,
            ExtremumColumns min,
            int n,
            double sampleRateHz,
            double fromS,
            double toS,
            boolean inside) {
        return field(max, min, n, sampleRateHz, fromS, toS, inside, null, null, null, null, null, null);
    }

    /** Steps from..to-1's extrema inside (or outside) fromS..toS appended from index c on; the count after. */
    private static int field(
            ExtremumColumns max,
            ExtremumColumns min,
            double sampleRateHz,
            double fromS,
            double toS,
            boolean inside,
            double[] fx,
            double[] fy,
            double[] fz,
            double[] x,
            double[] y,
            double[] z,
            int c,
            int from,
            int to) {
        for (int i = from; i < to; i++) {
            for (int j = 0; j < 2; j++) {
                int tick = j == 0 ? max.tick(i) : min.tick(i);
                double t = tick / sampleRateHz;
                if ((t >= fromS && t <= toS) == inside) {
                    if (x != null) {
                        x[c] = fx[2 * i + j];
                        y[c] = fy[2 * i + j];
                        if (z != null) {
                            z[c] = fz[2 * i + j];
                        }
                    }
                    c++;
                }
            }
        }
        return c;
    }
}
