package org.netconsole.core.trajectory;

import org.netconsole.core.stats.Medians;

/** Medians over the received steps around a gap: the local step period and Weinberg factor gap compensation uses. */
final class NeighbourMedians {
    /** Received steps each side. */
    private static final int NEIGHBOURS = 5;

    private NeighbourMedians() {}

    static double localPeriod(double[] delta, boolean[] clean, int i, int m, double fallback) {
        return localPeriod(delta, clean, i, m, fallback, 0);
    }

    /**
     * The local period on one side of gap i only ({@code side} -1 the steps before it, +1 those after it, 0 both): a
     * hole walked on one side was walked at that side's cadence (a calibration circle's slower steps before a stand,
     * the walk after it). Both sides when that side has fewer than two gap-free steps.
     */
    static double localPeriod(double[] delta, boolean[] clean, int i, int m, double fallback, int side) {
        double[] buf = new double[2 * NEIGHBOURS];
        int c = 0;
        for (int j = i - 1, got = 0; side <= 0 && j >= 1 && got < NEIGHBOURS; j--) {
            if (clean[j]) {
                buf[c++] = delta[j];
                got++;
            }
        }
        for (int j = i + 1, got = 0; side >= 0 && j < m && got < NEIGHBOURS; j++) {
            if (clean[j]) {
                buf[c++] = delta[j];
                got++;
            }
        }
        if (side != 0 && c < 2) {
            return localPeriod(delta, clean, i, m, fallback, 0);
        }
        if (c == 0) {
            return fallback;
        }
        return sortedMedian(buf, c);
    }

    /** Median of f over up to NEIGHBOURS steps ending at {@code before} and starting at {@code after}. */
    static double neighbourMedian(double[] f, int before, int after) {
        double[] buf = new double[2 * NEIGHBOURS];
        int c = 0;
        for (int j = before; j >= 0 && j > before - NEIGHBOURS; j--) {
            buf[c++] = f[j];
        }
        for (int j = after; j < f.length && j < after + NEIGHBOURS; j++) {
            buf[c++] = f[j];
        }
        return sortedMedian(buf, c);
    }

    static double medianOf(double[] v, boolean[] use, int from, int to) {
        double[] buf = new double[Math.max(0, to - from)];
        int c = 0;
        for (int i = from; i < to; i++) {
            if (use[i]) {
                buf[c++] = v[i];
            }
        }
        if (c == 0) {
            return Double.NaN;
        }
        return sortedMedian(buf, c);
    }

    /** Median of the first c values of buf (reorders them). */
    private static double sortedMedian(double[] buf, int c) {
        return Medians.ofFirst(buf, c);
    }
}
