package org.netconsole.core.step;

import java.util.Arrays;
import org.netconsole.core.stats.Medians;

/**
 * Weinberg's step length (ALGORITHM.md section 3): {@code L = K (Amax - Amin)^(1/4)}, Amax and Amin the filtered
 * vertical acceleration (m/s^2) at the step's maximum and minimum. The trajectory keeps the factor
 * {@code (Amax - Amin)^(1/4)} per step, so that a change of K rescales every step without re-detection.
 *
 * <p>Pivot steps ({@link #factors}): inside a U-turn the walker turns on the spot in short steps and the pelvis barely
 * moves, but their swing, a third to a half of walking's, still gives 0.8-0.9 of a walking step by the fourth root.
 * Weinberg's root is fitted to walking at different speeds, where the pelvis vaults over the stance leg; a pivot
 * step is a smaller vault, and the inverted pendulum (Zijlstra and Hof 2003) makes a step's length grow with the
 * square root of the pelvis' vertical excursion, itself the swing times the step period squared. So a step turning
 * by {@link #PIVOT_DEG} or more gets the typical straight step's length scaled by {@code (T / T0) sqrt(A / A0)} (T
 * its period, A its swing; T0 and A0 the session's straight steps' medians), never more than its Weinberg length.
 * Corners and the calibration circle turn less per step (a 1 m circle at walking speed: under 30 deg) and keep
 * Weinberg's length.
 */
public final class Weinberg {
    /** K of a typical walker (paper Table II: 0.50-0.57 for the subjects of the published tests). */
    public static final double DEFAULT_K = 0.55;

    /** A step turning by this much, deg (half the heading change from the step before to the step after), pivots. */
    public static final double PIVOT_DEG = 40;
    /** Steps turning under this much, deg, are straight walking: the reference of the pendulum scaling. */
    static final double STRAIGHT_DEG = 15;
    /** Least straight steps for the reference; with fewer every step keeps Weinberg's factor. */
    static final int MIN_STRAIGHT = 6;

    private Weinberg() {}

    /**
     * Each step's factor, pivot steps scaled as the class comment says. {@code hx}, {@code hy}: the tilt-compensated
     * horizontal field at each step's maximum (index 2i) and minimum (2i + 1), uncalibrated (the turn per step is far
     * larger than what hard iron bends); {@code stopTicks}: steps further apart (maximum to maximum) are different
     * bouts, and no turn is measured across them.
     */
    public static double[] factors(DetectedSteps steps, double[] hx, double[] hy, double stopTicks) {
        int n = steps.count();
        double[] f = new double[n];
        double[] psi = new double[n];
        ExtremumColumns maxima = ExtremumColumns.copyOf(steps.maxima()); // read in place, no record per step
        ExtremumColumns minima = ExtremumColumns.copyOf(steps.minima());
        // each day-long loop's body a method of its own, called once a step: compiled by invocation rather than
        // interpreted until the loop's OSR compile after ~60,000 steps
        for (int i = 0; i < n; i++) {
            factorAt(maxima, minima, hx, hy, f, psi, i);
        }
        // swing, turn and period are recomputed where they are needed, not kept: a day's walk has 150,000 steps
        double[] straightSwing = new double[n];
        double[] straightPeriod = new double[n];
        int straight = 0;
        for (int i = 0; i < n; i++) {
            straight = straightAt(maxima, minima, psi, stopTicks, straightSwing, straightPeriod, straight, i);
        }
        if (straight < MIN_STRAIGHT) {
            return f;
        }
        double a0 = median(straightSwing, straight);
        double t0 = median(straightPeriod, straight);
        double f0 = factor(a0, 0);
        for (int i = 0; i < n; i++) {
            pivotAt(maxima, minima, psi, stopTicks, a0, t0, f0, f, i);
        }
        return f;
    }

    /** Step i's Weinberg factor and heading. */
    private static void factorAt(
            ExtremumColumns maxima, ExtremumColumns minima, double[] hx, double[] hy, double[] f, double[] psi, int i) {
        f[i] = factor(maxima.az(i), minima.az(i));
        double a = Math.atan2(hy[2 * i], hx[2 * i]);
        psi[i] = a + arc(a, Math.atan2(hy[2 * i + 1], hx[2 * i + 1])) / 2;
    }

    /** The straight steps counted after step i (its swing and period kept from index straight on when straight). */
    private static int straightAt(
            ExtremumColumns maxima,
            ExtremumColumns minima,
            double[] psi,
            double stopTicks,
            double[] straightSwing,
            double[] straightPeriod,
            int straight,
            int i) {
        if (turn(maxima, psi, i, stopTicks) < STRAIGHT_DEG) {
            straightSwing[straight] = swing(maxima, minima, i);
            straightPeriod[straight++] = period(maxima, i, stopTicks);
        }
        return straight;
    }

    /** Step i's factor no longer than the walk's straight steps make it at its period and swing, in a pivot. */
    private static void pivotAt(
            ExtremumColumns maxima,
            ExtremumColumns minima,
            double[] psi,
            double stopTicks,
            double a0,
            double t0,
            double f0,
            double[] f,
            int i) {
        if (turn(maxima, psi, i, stopTicks) >= PIVOT_DEG && a0 > 0) {
            f[i] = Math.min(f[i], f0 * (period(maxima, i, stopTicks) / t0) * Math.sqrt(swing(maxima, minima, i) / a0));
        }
    }

    private static double swing(ExtremumColumns maxima, ExtremumColumns minima, int i) {
        return Math.max(0, maxima.az(i) - minima.az(i));
    }

    private static boolean before(ExtremumColumns maxima, int i, double stopTicks) {
        return i > 0 && maxima.tick(i) - maxima.tick(i - 1) <= stopTicks;
    }

    private static boolean after(ExtremumColumns maxima, int i, double stopTicks) {
        return i + 1 < maxima.size() && maxima.tick(i + 1) - maxima.tick(i) <= stopTicks;
    }

    /** Step i's turn, deg per step, from its neighbours' headings; NaN at a bout's ends. */
    private static double turn(ExtremumColumns maxima, double[] psi, int i, double stopTicks) {
        return before(maxima, i, stopTicks) && after(maxima, i, stopTicks)
                ? Math.toDegrees(Math.abs(arc(psi[i - 1], psi[i + 1]))) / 2
                : Double.NaN;
    }

    /** Step i's period, ticks, from its neighbours within the bout; NaN for a lone step. */
    private static double period(ExtremumColumns maxima, int i, double stopTicks) {
        boolean before = before(maxima, i, stopTicks);
        boolean after = after(maxima, i, stopTicks);
        return before && after
                ? (maxima.tick(i + 1) - maxima.tick(i - 1)) / 2.0
                : before
                        ? maxima.tick(i) - maxima.tick(i - 1)
                        : after ? maxima.tick(i + 1) - maxima.tick(i) : Double.NaN;
    }

    /** The signed difference b - a along the shorter arc, rad (as {@code heading.Angles}; step does not depend on heading). */
    static double arc(double a, double b) {
        double d = b - a;
        // within half a turn the remainder is d itself (the nearest multiple of 2 pi is 0; at pi exactly the tie
        // goes to the even 0): IEEEremainder is a native call where process's JIT (C1) has no intrinsic
        if (!(Math.abs(d) <= Math.PI)) {
            d = Math.IEEEremainder(d, 2 * Math.PI);
        }
        return d == -Math.PI ? Math.PI : d;
    }

    /** The median of {@code v[0..n)}. */
    private static double median(double[] v, int n) {
        return Medians.select(Arrays.copyOf(v, n), n);
    }

    /** {@code (Amax - Amin)^(1/4)}, 0 when the minimum is not below the maximum. */
    public static double factor(double amax, double amin) {
        return Math.pow(Math.max(0, amax - amin), 0.25);
    }

    /** The step's length, m, for the subject's {@code k}. */
    public static double length(double k, double amax, double amin) {
        return k * factor(amax, amin);
    }
}
