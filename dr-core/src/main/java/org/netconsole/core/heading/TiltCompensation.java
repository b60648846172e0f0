package org.netconsole.core.heading;

import java.util.List;
import org.netconsole.core.step.Extremum;

/**
 * Tilt compensation of ALGORITHM.md section 4, with gravity taken over a stride instead of the
 * extremum's own 8-sample mean. At an extremum of the vertical acceleration the body also
 * accelerates forwards and sideways by 1-2 m/s^2; inside an 8-sample mean that tilts w by
 * several degrees, and with a magnetic inclination near 60 degrees each degree of tilt costs
 * about two of heading (paper eq. 4). The walking accelerations are periodic at the step
 * frequency and, sideways, at the stride (two-step) frequency; consecutive extrema are half a
 * step apart, so the weighted mean of the five accepted extrema centred on this one, weights
 * (1/2, 1, 1, 1, 1/2)/4, spans exactly one stride and cancels both fundamentals, leaving
 * gravity (and the true, slow, centripetal part). The field vector stays the extremum's own.
 */
public final class TiltCompensation {
    private TiltCompensation() {
    }

    /**
     * Tilt-compensated horizontal field (Hx, Hy) in microtesla for the extrema, which are in time
     * order (a step's maximum, then its minimum, ...). {@code maxGapTicks}: extrema further apart
     * than this belong to different walking bouts, and no stride window spans two bouts.
     */
    public static void compensate(List<Extremum> ext, double maxGapTicks, double[] hx, double[] hy) {
        int n = ext.size();
        int boutStart = 0;
        for (int k = 0; k < n; k++) {
            if (k > 0 && ext.get(k).tick() - ext.get(k - 1).tick() > maxGapTicks) {
                boutStart = k;
            }
            int boutEnd = k; // last index of this bout
            while (boutEnd + 1 < n && ext.get(boutEnd + 1).tick() - ext.get(boutEnd).tick() <= maxGapTicks) {
                boutEnd++;
                if (boutEnd - k >= 3) {
                    break; // no window needs more than three after k
                }
            }
            double gx = 0;
            double gy = 0;
            double gz = 0;
            if (k - 2 >= boutStart && k + 2 <= boutEnd) {
                for (int i = -2; i <= 2; i++) {
                    double w = (i == -2 || i == 2) ? 0.5 : 1.0;
                    Extremum e = ext.get(k + i);
                    gx += w * e.ax();
                    gy += w * e.ay();
                    gz += w * e.az();
                }
            } else {
                // bout edge: four consecutive extrema (one stride) holding k, else whatever the bout has
                int from = Math.max(boutStart, Math.min(k - 1, boutEnd - 3));
                int to = Math.min(boutEnd, from + 3);
                for (int i = from; i <= to; i++) {
                    Extremum e = ext.get(i);
                    gx += e.ax();
                    gy += e.ay();
                    gz += e.az();
                }
            }
            Extremum e = ext.get(k);
            double norm = Math.sqrt(gx * gx + gy * gy + gz * gz);
            double wx = gx / norm;
            double wy = gy / norm;
            double wz = gz / norm;
            double hz = wx * e.mx() + wy * e.my() + wz * e.mz();
            hy[k] = wy * e.mz() - wz * e.my();
            hx[k] = e.mx() - wx * hz;
        }
    }

    /** Azimuth (radians, clockwise from the sensor's magnetic north) of a calibrated field. */
    public static double azimuth(double hx, double hy) {
        return Math.atan2(hy, hx);
    }
}
