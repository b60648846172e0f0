package org.netconsole.core.step;

/**
 * Weinberg's step length (ALGORITHM.md section 3): {@code L = K (Amax - Amin)^(1/4)}, Amax and Amin the filtered
 * vertical acceleration (m/s^2) at the step's maximum and minimum. The trajectory keeps the factor
 * {@code (Amax - Amin)^(1/4)} per step, so that a change of K rescales every step without re-detection.
 */
public final class Weinberg {
    /** K of a typical walker (paper Table II: 0.50-0.57 for the subjects of the published tests). */
    public static final double DEFAULT_K = 0.55;

    private Weinberg() {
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
