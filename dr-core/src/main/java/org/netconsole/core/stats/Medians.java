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

    /**
     * {@link #ofFirst}'s value, the first {@code n} values of {@code v} left in some order: a selection (linear
     * time) instead of the sort, for a day's arrays (135,000 steps: the sort is most of such a pass). Values with
     * a NaN or a -0.0 among them, whose order the sort defines its own way, are sorted as {@link #ofFirst} does.
     */
    public static double select(double[] v, int n) {
        if (n < SELECT_FROM) {
            return ofFirst(v, n);
        }
        for (int i = 0; i < n; i++) {
            double x = v[i];
            if (x != x || Double.doubleToRawLongBits(x) == NEGATIVE_ZERO) {
                return ofFirst(v, n);
            }
        }
        int k = n / 2;
        if (!selectKth(v, n, k)) {
            return ofFirst(v, n);
        }
        if (n % 2 == 1) {
            return v[k];
        }
        double below = v[0]; // the largest of those left before the k-th: the (k-1)-th
        for (int i = 1; i < k; i++) {
            below = Math.max(below, v[i]);
        }
        return (below + v[k]) / 2;
    }

    /** Below this many values the sort is as quick. */
    static final int SELECT_FROM = 256;

    private static final long NEGATIVE_ZERO = Double.doubleToRawLongBits(-0.0);

    /**
     * Moves the k-th smallest of v[0..n) to v[k], none larger before it nor smaller after (Hoare's selection, the
     * pivot the median of three); false when it took too many rounds (an adversarial order): the caller sorts.
     */
    private static boolean selectKth(double[] v, int n, int k) {
        int lo = 0;
        int hi = n - 1;
        int rounds = 0;
        int limit = 4 * (32 - Integer.numberOfLeadingZeros(n));
        while (hi > lo) {
            if (++rounds > limit) {
                return false;
            }
            int mid = (lo + hi) >>> 1;
            double a = v[lo];
            double b = v[mid];
            double c = v[hi];
            double pivot = a < b ? (b < c ? b : Math.max(a, c)) : (a < c ? a : Math.max(b, c));
            int i = lo;
            int j = hi;
            while (i <= j) {
                while (v[i] < pivot) {
                    i++;
                }
                while (v[j] > pivot) {
                    j--;
                }
                if (i <= j) {
                    double t = v[i];
                    v[i] = v[j];
                    v[j] = t;
                    i++;
                    j--;
                }
            }
            // now v[lo..j] <= pivot <= v[i..hi], and v[j+1..i-1] == pivot
            if (k <= j) {
                hi = j;
            } else if (k >= i) {
                lo = i;
            } else {
                return true;
            }
        }
        return true;
    }

    /** Median of the first {@code n} values of {@code v}, left as they are; NaN when {@code n == 0}. */
    public static double ofCopy(double[] v, int n) {
        return ofFirst(Arrays.copyOf(v, n), n);
    }
}
