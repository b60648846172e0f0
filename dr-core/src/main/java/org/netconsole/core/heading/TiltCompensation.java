package org.netconsole.core.heading;

import java.util.List;
import org.netconsole.core.step.Extremum;

/**
 * Tilt compensation of ALGORITHM.md section 4, with gravity taken over a stride instead of the
 * extremum's own 8-sample mean, and with the turn's centripetal acceleration taken out.
 *
 * <p>At an extremum of the vertical acceleration the body also accelerates forwards and sideways
 * by 1-2 m/s^2; inside an 8-sample mean that tilts w by several degrees, and with a magnetic
 * inclination near 60 degrees each degree of tilt costs about two of heading (paper eq. 4). The
 * walking accelerations are periodic at the step frequency and, sideways, at the stride (two-step)
 * frequency; consecutive extrema are half a step apart, so the weighted mean of the five accepted
 * extrema centred on this one, weights (1/2, 1, 1, 1, 1/2)/4, spans exactly one stride and cancels
 * both fundamentals.
 *
 * <p>What a stride mean cannot cancel is the steady centripetal acceleration of a turn, v*omega
 * towards the centre: the accelerometer then reads gravity tilted inwards by atan(v*omega/g), about
 * 5 degrees on a 1.5 m calibration circle, and that error looks like a hard-iron offset to the
 * calibration. So a first pass estimates the turn rate omega from the (uncalibrated) headings of
 * the neighbouring extrema and the speed v from the step lengths (K at its typical
 * {@link #TYPICAL_K}: the correction is small, 10% off in K is 10% of it), and a second pass
 * removes v*omega along the horizontal right axis before compensating.
 */
public final class TiltCompensation {
    /** K used only to size the centripetal correction (paper Table II: 0.50..0.57). */
    public static final double TYPICAL_K = 0.55;

    private TiltCompensation() {
    }

    /**
     * Tilt-compensated horizontal field (Hx, Hy) and vertical field Hz in microtesla for the extrema of consecutive steps
     * (index 2i a step's maximum, 2i+1 its minimum), in time order. {@code maxGapTicks}: extrema
     * further apart than this belong to different walking bouts; no window spans two bouts.
     */
    public static void compensate(List<Extremum> ext, double maxGapTicks, double sampleRateHz, double[] hx, double[] hy,
                                  double[] hz) {
        int n = ext.size();
        double[] gx = new double[n];
        double[] gy = new double[n];
        double[] gz = new double[n];
        int[] boutStart = new int[n];
        int[] boutEnd = new int[n];
        for (int k = 0, start = 0; k < n; k++) {
            if (k > 0 && ext.get(k).tick() - ext.get(k - 1).tick() > maxGapTicks) {
                start = k;
            }
            boutStart[k] = start;
        }
        for (int k = n - 1, end = n - 1; k >= 0; k--) {
            if (k < n - 1 && ext.get(k + 1).tick() - ext.get(k).tick() > maxGapTicks) {
                end = k;
            }
            boutEnd[k] = end;
        }
        for (int k = 0; k < n; k++) {
            strideMean(ext, k, boutStart[k], boutEnd[k], gx, gy, gz);
        }
        double[] psi = new double[n];
        for (int k = 0; k < n; k++) {
            project(ext.get(k), gx[k], gy[k], gz[k], hx, hy, hz, k);
            psi[k] = Math.atan2(hy[k], hx[k]);
        }
        for (int k = 0; k < n; k++) {
            int a = Math.max(boutStart[k], k - 2);
            int b = Math.min(boutEnd[k], k + 2);
            if (b - a < 2) {
                continue; // no turn rate from fewer than three extrema
            }
            double turn = 0;
            for (int i = a; i < b; i++) {
                turn += Angles.shortestArc(psi[i], psi[i + 1]);
            }
            double dt = (ext.get(b).tick() - ext.get(a).tick()) / sampleRateHz;
            double omega = turn / dt; // rad/s, clockwise positive
            double stepLength = TYPICAL_K * Math.pow(Math.max(0, ext.get(k & ~1).az()
                    - ext.get(Math.min(n - 1, k | 1)).az()), 0.25);
            double v = stepLength / (2 * dt / (b - a)); // b - a half steps in dt
            double ac = v * omega;
            // horizontal right axis in the sensor frame: w x (X projected on the horizontal plane)
            double norm = Math.sqrt(gx[k] * gx[k] + gy[k] * gy[k] + gz[k] * gz[k]);
            double wx = gx[k] / norm;
            double wy = gy[k] / norm;
            double wz = gz[k] / norm;
            double fx = 1 - wx * wx;
            double fy = -wx * wy;
            double fz = -wx * wz;
            double rx = wy * fz - wz * fy;
            double ry = wz * fx - wx * fz;
            double rz = wx * fy - wy * fx;
            double rn = Math.sqrt(rx * rx + ry * ry + rz * rz);
            if (rn < 1e-9) {
                continue; // X axis vertical: no forward direction
            }
            // reading = gravity - acceleration; the centripetal part points right when turning clockwise
            project(ext.get(k), gx[k] + ac * rx / rn, gy[k] + ac * ry / rn, gz[k] + ac * rz / rn, hx, hy, hz, k);
        }
    }

    private static void strideMean(List<Extremum> ext, int k, int boutStart, int boutEnd, double[] gx, double[] gy,
                                   double[] gz) {
        double x = 0;
        double y = 0;
        double z = 0;
        if (k - 2 >= boutStart && k + 2 <= boutEnd) {
            for (int i = -2; i <= 2; i++) {
                double w = (i == -2 || i == 2) ? 0.5 : 1.0;
                Extremum e = ext.get(k + i);
                x += w * e.ax();
                y += w * e.ay();
                z += w * e.az();
            }
            x /= 4;
            y /= 4;
            z /= 4;
        } else {
            // bout edge: four consecutive extrema (one stride) holding k, else whatever the bout has
            int from = Math.max(boutStart, Math.min(k - 1, boutEnd - 3));
            int to = Math.min(boutEnd, from + 3);
            for (int i = from; i <= to; i++) {
                Extremum e = ext.get(i);
                x += e.ax();
                y += e.ay();
                z += e.az();
            }
            x /= (to - from + 1);
            y /= (to - from + 1);
            z /= (to - from + 1);
        }
        gx[k] = x;
        gy[k] = y;
        gz[k] = z;
    }

    /** ALGORITHM.md section 4 steps 1-2 with gravity (gx, gy, gz). */
    private static void project(Extremum e, double gx, double gy, double gz, double[] hx, double[] hy, double[] hzOut,
                                int k) {
        double norm = Math.sqrt(gx * gx + gy * gy + gz * gz);
        double wx = gx / norm;
        double wy = gy / norm;
        double wz = gz / norm;
        double hz = wx * e.mx() + wy * e.my() + wz * e.mz();
        hy[k] = wy * e.mz() - wz * e.my();
        hx[k] = e.mx() - wx * hz;
        hzOut[k] = hz;
    }
}
