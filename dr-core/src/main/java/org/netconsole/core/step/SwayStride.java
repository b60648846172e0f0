package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.TreeSet;
import org.netconsole.core.stats.Medians;

/**
 * Issue 12 section 3: a stride holds two steps, and the pelvis sways once over each stance foot, so the lateral
 * acceleration repeats once a stride. A very slow walker's lower back (the held-out Felius "average" walk after a stroke,
 * 3.0 s strides) shows three or four az bumps per stride (a braking heel strike, push-offs), each passing rules (a)-(c)
 * at a 0.8 s "cadence" that is no cadence: the sway then repeats over about 3.7 detected periods, not two, and two
 * detected steps apart it lies on the other side. In such a bout the steps are thinned to two a stride over its
 * span, the strongest kept (docs/DEAD_RECKONING.md section 2, "The sway's stride"). A walk read right (sway repeating every two steps) is left alone.
 */
final class SwayStride {
    /** Pairs a bout needs for its sway's period to be read. */
    static final int MIN_PAIRS = 8;
    /** The sway's stride is searched from this many detected step periods (two: the walk is read right). */
    static final double OVER = 2.6;
    /** Longest stride searched, s. */
    static final double MAX_STRIDE_S = 5.0;
    /** The sway's autocorrelation at that stride: at least this (Felius "average" 0.61-0.81). */
    static final double MIN_CORRELATION = 0.3;
    /** Strides the bout must span for its autocorrelation to mean a period. */
    static final int MIN_STRIDES = 4;

    private SwayStride() {}

    /** The pairs kept; those dropped get {@link RejectReason#MIN_PERIOD}, as rule (b) would have given them. */
    static List<StepPair> thin(Candidates s, List<StepPair> paired) {
        int n = paired.size();
        int[] bout = s.bouts(paired);
        boolean[] drop = new boolean[n];
        boolean any = false;
        for (int k = 0; k < n; ) {
            int e = k;
            while (e + 1 < n && bout[e + 1] == bout[k]) {
                e++;
            }
            if (e - k + 1 >= MIN_PAIRS) {
                any |= thinBout(s, paired, k, e, drop);
            }
            k = e + 1;
        }
        if (!any) {
            return paired;
        }
        List<StepPair> out = new ArrayList<>(n);
        for (int q = 0; q < n; q++) {
            if (drop[q]) {
                for (int x : new int[] {paired.get(q).max(), paired.get(q).min()}) {
                    s.reason[x] = RejectReason.MIN_PERIOD;
                    s.orphan[x] = false;
                }
            } else {
                out.add(paired.get(q));
            }
        }
        return out;
    }

    /** Thins bout [k, e] when its sway repeats over {@link #OVER} detected periods or more; whether it did. */
    private static boolean thinBout(Candidates s, List<StepPair> paired, int k, int e, boolean[] drop) {
        double[] gaps = new double[e - k];
        for (int q = k + 1; q <= e; q++) {
            gaps[q - k - 1] =
                    s.tick(paired.get(q).max()) - s.tick(paired.get(q - 1).max());
        }
        double period = Medians.ofFirst(gaps, gaps.length);
        int grid = Math.max(1, (int) Math.round(s.rate / 10)); // ay every 0.1 s
        double[] y = lateral(s, paired.get(k).max(), paired.get(e).min(), grid);
        int maxLag = (int) Math.min(MAX_STRIDE_S * s.rate / grid, y.length / (double) MIN_STRIDES);
        int minLag = (int) Math.ceil(OVER * period / grid);
        double zero = correlation(y, 0);
        if (minLag > maxLag || !(zero > 0)) {
            return false;
        }
        double atTwoSteps = correlation(y, (int) Math.round(2 * period / grid)) / zero;
        // no lag's correlation exceeds zero x n / (n - lag) (Cauchy-Schwarz; the margin covers the sums' rounding): a
        // sway that repeats every two detected steps this well leaves no stride to find (a day's healthy walk)
        if (atTwoSteps >= 0.5 * y.length / (y.length - maxLag) * (1 + 1e-6)) {
            return false;
        }
        int stride = minLag;
        double best = correlation(y, minLag);
        for (int lag = minLag + 1; lag <= maxLag; lag++) {
            double r = correlation(y, lag);
            if (r > best) {
                stride = lag;
                best = r;
            }
        }
        double atStride = best / zero;
        double atHalf = correlation(y, (int) Math.round(stride / 2.0)) / zero;
        // the sway repeats at that stride, lies on the other side half a stride later, and does not repeat every
        // two detected steps
        if (!(atStride >= MIN_CORRELATION && atHalf < 0 && atTwoSteps < 0.5 * atStride)) {
            return false;
        }
        // two steps to a stride over the bout, the strongest kept, no two closer than the widest spacing that still
        // keeps that many (a step-to walker brings the other foot alongside 0.3-0.6 s after the step, then stands)
        double span = s.tick(paired.get(e).max()) - s.tick(paired.get(k).max());
        int steps = Math.min(e - k + 1, (int) Math.round(2 * span / (stride * grid)) + 1);
        Integer[] order = new Integer[e - k + 1];
        for (int q = k; q <= e; q++) {
            order[q - k] = q;
        }
        Arrays.sort(order, Comparator.comparingDouble(q -> -s.swing(paired.get(q))));
        double lo = 0;
        double hi = stride * grid / 2.0;
        for (int i = 0; i < 20; i++) {
            double mid = (lo + hi) / 2;
            if (suppress(s, paired, order, mid, null) >= steps) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        suppress(s, paired, order, lo, drop);
        return true;
    }

    /**
     * Keeps the pairs in {@code order} (strongest first) whose heel strikes lie {@code spacing} ticks or more from
     * every one kept before; marks the others in {@code drop} when given. Returns how many are kept.
     */
    private static int suppress(Candidates s, List<StepPair> paired, Integer[] order, double spacing, boolean[] drop) {
        TreeSet<Integer> kept = new TreeSet<>(); // ticks of the kept heel strikes
        for (int q : order) {
            int t = s.tick(paired.get(q).max());
            Integer before = kept.floor(t);
            Integer after = kept.ceiling(t);
            if ((before == null || t - before >= spacing) && (after == null || after - t >= spacing)) {
                kept.add(t);
            } else if (drop != null) {
                drop[q] = true;
            }
        }
        return kept.size();
    }

    /** ay of the candidates from..to, linearly interpolated every {@code grid} ticks, its mean removed. */
    private static double[] lateral(Candidates s, int from, int to, int grid) {
        int t0 = s.tick(from);
        int len = (s.tick(to) - t0) / grid + 1;
        double[] y = new double[len];
        // a bout's grid in methods over CHUNK points a call: compiled by invocation after a hundred calls, where one
        // loop over a day's long bouts ran interpreted until its OSR compile (and was compiled again bout after bout)
        int i = from;
        for (int g = 0; g < len; g += CHUNK) {
            i = interpolate(s, i, to, t0, grid, y, g, Math.min(len, g + CHUNK));
        }
        double sum = 0;
        for (int g = 0; g < len; g += CHUNK) {
            sum = sum(y, g, Math.min(len, g + CHUNK), sum); // the same additions in the same order
        }
        double mean = sum / len;
        for (int g = 0; g < len; g += CHUNK) {
            subtract(y, g, Math.min(len, g + CHUNK), mean);
        }
        return y;
    }

    private static final int CHUNK = 64;

    /**
     * Grid points {@code from} to {@code to} (exclusive) of {@link #lateral}, {@code i} the candidate at or before the
     * first: ay interpolated between candidates i and j = min(i + 1, last), read again only when i moves (a few grid
     * points each). Returns the candidate at or before the last point.
     */
    private static int interpolate(Candidates s, int i, int last, int t0, int grid, double[] y, int from, int to) {
        int j = Math.min(i + 1, last);
        int ti = s.tick(i);
        int tj = s.tick(j);
        double ayi = s.ay(i);
        double ayj = s.ay(j);
        for (int g = from; g < to; g++) {
            int t = t0 + g * grid;
            if (i + 1 < last && tj <= t) {
                while (i + 1 < last && s.tick(i + 1) <= t) {
                    i++;
                }
                j = Math.min(i + 1, last);
                ti = s.tick(i);
                tj = s.tick(j);
                ayi = s.ay(i);
                ayj = s.ay(j);
            }
            double f = tj > ti ? Math.min(1, Math.max(0, (t - ti) / (double) (tj - ti))) : 0;
            y[g] = ayi + f * (ayj - ayi);
        }
        return i;
    }

    private static void subtract(double[] y, int from, int to, double mean) {
        for (int g = from; g < to; g++) {
            y[g] -= mean;
        }
    }

    private static double sum(double[] y, int from, int to, double sum) {
        for (int g = from; g < to; g++) {
            sum += y[g];
        }
        return sum;
    }

    /** Mean product of y with itself {@code lag} samples later. */
    private static double correlation(double[] y, int lag) {
        if (lag >= y.length) {
            return 0;
        }
        double sum = 0;
        int n = y.length - lag;
        for (int g = 0; g < n; g += CHUNK) {
            sum = products(y, lag, g, Math.min(n, g + CHUNK), sum); // the same additions in the same order
        }
        return sum / (y.length - lag);
    }

    private static double products(double[] y, int lag, int from, int to, double sum) {
        for (int g = from; g < to; g++) {
            sum += y[g] * y[g + lag];
        }
        return sum;
    }
}
