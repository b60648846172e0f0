package org.netconsole.core.disturbance;

import org.netconsole.core.stats.Medians;

/** The session's reference field (or dip) and its noise, from its own steps, robust to a walk mostly in steel. */
final class RobustReference {
    private RobustReference() {}

    /** Inliers for the noise: within this many robust standard deviations of the reference. */
    static final double CLIP_SIGMA = 3.0;
    /** Share of the samples in the densest window the reference starts from. */
    static final double DENSEST_SHARE = 0.25;
    /** Most passes of the clipped median and MAD. */
    static final int CLIP_PASSES = 8;

    /**
     * The reference {centre, robust standard deviation} of the first m samples {@code x} (reordered): the
     * centre started from the densest quarter of them (the middle of the narrowest window holding
     * {@value #DENSEST_SHARE} of the samples), the deviation from 1.4826 x the median absolute deviation of all
     * about it; then, until it settles, the median and that deviation of the samples within {@link #CLIP_SIGMA} of
     * it. Disturbed steps are not noise, and in a building they can be most of the walk (the independent
     * generator's steel loop: two thirds of its steps): a median over all of them lands between the clean steps
     * and the disturbed ones, and their spread would be taken for noise; the clean steps are the one tight
     * cluster. On a clean walk this ends where the plain median and MAD do. {@code scratch} (m long) is
     * overwritten; the result goes into {@code out}.
     */
    static void of(double[] x, int m, double[] scratch, double[] out) {
        java.util.Arrays.sort(x, 0, m);
        int k = Math.max(2, (int) Math.ceil(DENSEST_SHARE * m));
        int best = 0;
        for (int i = 1; i + k - 1 < m; i++) {
            if (x[i + k - 1] - x[i] < x[best + k - 1] - x[best]) {
                best = i;
            }
        }
        double centre = (x[best] + x[best + k - 1]) / 2;
        for (int j = 0; j < m; j++) {
            scratch[j] = Math.abs(x[j] - centre);
        }
        double sigma = 1.4826 * median(scratch, m);
        for (int iter = 0; iter < CLIP_PASSES && sigma > 0; iter++) {
            int c = 0;
            for (int j = 0; j < m; j++) {
                if (Math.abs(x[j] - centre) <= CLIP_SIGMA * sigma) {
                    scratch[c++] = x[j];
                }
            }
            if (c < DisturbanceCheck.MIN_STEPS) {
                break;
            }
            centre = median(scratch, c);
            for (int j = 0; j < c; j++) {
                scratch[j] = Math.abs(scratch[j] - centre);
            }
            double next = 1.4826 * median(scratch, c);
            boolean settled = Math.abs(next - sigma) <= 0.01 * sigma;
            sigma = next;
            if (settled) {
                break;
            }
        }
        out[0] = centre;
        out[1] = sigma;
    }

    /** Median of the first m values (reorders them). */
    static double median(double[] v, int m) {
        return Medians.ofFirst(v, m);
    }
}
