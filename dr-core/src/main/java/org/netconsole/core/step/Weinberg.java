package org.netconsole.core.step;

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
        double[] swing = new double[n];
        double[] psi = new double[n];
        int[] tick = new int[n];
        ExtremumColumns maxima = ExtremumColumns.copyOf(steps.maxima()); // read in place, no record per step
        ExtremumColumns minima = ExtremumColumns.copyOf(steps.minima());
        for (int i = 0; i < n; i++) {
            double amax = maxima.az(i);
            double amin = minima.az(i);
            f[i] = factor(amax, amin);
            swing[i] = Math.max(0, amax - amin);
            double a = Math.atan2(hy[2 * i], hx[2 * i]);
            psi[i] = a + arc(a, Math.atan2(hy[2 * i + 1], hx[2 * i + 1])) / 2;
            tick[i] = maxima.tick(i);
        }
        double[] turn = new double[n]; // deg per step; NaN at bout ends
        double[] period = new double[n];
        double[] straightSwing = new double[n]; // primitive: a day's walk has 150,000 steps
        double[] straightPeriod = new double[n];
        int straight = 0;
        for (int i = 0; i < n; i++) {
            boolean before = i > 0 && tick[i] - tick[i - 1] <= stopTicks;
            boolean after = i + 1 < n && tick[i + 1] - tick[i] <= stopTicks;
            turn[i] = before && after ? Math.toDegrees(Math.abs(arc(psi[i - 1], psi[i + 1]))) / 2 : Double.NaN;
            period[i] = before && after
                    ? (tick[i + 1] - tick[i - 1]) / 2.0
                    : before ? tick[i] - tick[i - 1] : after ? tick[i + 1] - tick[i] : Double.NaN;
            if (turn[i] < STRAIGHT_DEG) {
                straightSwing[straight] = swing[i];
                straightPeriod[straight++] = period[i];
            }
        }
        if (straight < MIN_STRAIGHT) {
            return f;
        }
        double a0 = median(straightSwing, straight);
        double t0 = median(straightPeriod, straight);
        double f0 = factor(a0, 0);
        for (int i = 0; i < n; i++) {
            if (turn[i] >= PIVOT_DEG && a0 > 0) {
                f[i] = Math.min(f[i], f0 * (period[i] / t0) * Math.sqrt(swing[i] / a0));
            }
        }
        return f;
    }

    /** The signed difference b - a along the shorter arc, rad (as {@code heading.Angles}; step does not depend on heading). */
    private static double arc(double a, double b) {
        double d = Math.IEEEremainder(b - a, 2 * Math.PI);
        return d == -Math.PI ? Math.PI : d;
    }

    /** The median of {@code v[0..n)}. */
    private static double median(double[] v, int n) {
        return Medians.ofCopy(v, n);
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
