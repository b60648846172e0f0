package org.netconsole.sim.sensor;

import org.netconsole.sim.walker.Walk;

/**
 * Sets the per-step amplitudes of a walk's vertical waveform so that the 8-sample moving average of
 * the vertical acceleration, sampled at the NavMote rate, swings by exactly the target
 * {@code Amax - Amin} (m/s^2) in each step: maximum near the step's heel strike, then minimum near
 * mid-stance. The targets come from Weinberg's model with per-step scatter, so this makes the
 * physics obey the paper's equation 1 for the true step lengths. A few fixed-point iterations
 * suffice because each step's extrema depend almost only on its own amplitude.
 */
public final class WeinbergCalibration {
    private static final int WINDOW = 8;

    private WeinbergCalibration() {}

    /** Returns the achieved amplitudes (noise-free Amax - Amin per step, m/s^2). */
    public static double[] calibrate(Walk walk, double rateHz, double[] target) {
        double[] amp = walk.amplitudes();
        int nSteps = walk.steps().size();
        System.arraycopy(target, 0, amp, 0, nSteps);
        int n = (int) Math.floor(walk.duration() * rateHz) + 1;
        double[] ph = new double[n];
        double[] env = new double[n];
        double[] wave = new double[n];
        for (int k = 0; k < n; k++) {
            double t = k / rateHz;
            env[k] = walk.envelopeAt(t);
            ph[k] = walk.phaseAt(t);
            wave[k] = env[k] == 0 ? 0 : walk.waveform(ph[k]);
        }
        // Phase at the centre of each moving-average window, to assign extrema to steps.
        double[] centre = new double[n];
        for (int k = 0; k < n; k++) {
            centre[k] = walk.phaseAt((k - (WINDOW - 1) / 2.0) / rateHz);
        }
        double delay = walk.shape().peakDelay();
        double[] achieved = new double[nSteps];
        double[] v = new double[n];
        for (int iter = 0; iter < 4; iter++) {
            for (int k = 0; k < n; k++) {
                v[k] = env[k] == 0 ? 0 : env[k] * walk.amplitudeAtTime(k / rateHz) * wave[k];
            }
            double[] max = new double[nSteps];
            double[] min = new double[nSteps];
            java.util.Arrays.fill(max, Double.NEGATIVE_INFINITY);
            java.util.Arrays.fill(min, Double.POSITIVE_INFINITY);
            double sum = 0;
            for (int k = 0; k < n; k++) {
                sum += v[k];
                if (k >= WINDOW) {
                    sum -= v[k - WINDOW];
                }
                if (k < WINDOW - 1) {
                    continue;
                }
                double ma = sum / WINDOW;
                double x = centre[k] - delay + 0.25; // step j owns x in [j, j+1): max in first half, min in second
                int j = (int) Math.floor(x);
                if (j < 0 || j >= nSteps) {
                    continue;
                }
                if (x - j < 0.5) {
                    max[j] = Math.max(max[j], ma);
                } else {
                    min[j] = Math.min(min[j], ma);
                }
            }
            for (int j = 0; j < nSteps; j++) {
                double a = max[j] - min[j];
                achieved[j] = a;
                if (a > 1e-9 && Double.isFinite(a)) {
                    amp[j] *= target[j] / a;
                }
            }
        }
        return achieved;
    }
}
