package org.netconsole.core.stats;

import java.util.Arrays;

/** The sort-and-middle median every robust estimate of dr-core uses (the mean of the middle two when even). */
public final class Medians {
    private Medians() {}

    /** Median of the first {@code n} values of {@code v}, which it reorders; NaN when {@code n == 0}. */
    public static double ofFirst(double[] v, int n) {
        if (n == 0) {
            return Double.NaN;
        }
        Arrays.sort(v, 0, n);
        return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
    }

    /** Median of the first {@code n} values of {@code v}, left as they are; NaN when {@code n == 0}. */
    public static double ofCopy(double[] v, int n) {
        return ofFirst(Arrays.copyOf(v, n), n);
    }
}
