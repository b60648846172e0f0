package org.netconsole.core.disturbance;

import java.util.List;
import org.netconsole.core.heading.TiltCompensation;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.ExtremumColumns;

/**
 * What the disturbance check needs of each step besides its calibrated horizontal field, none of it
 * depending on the knobs: the vertical field Hz of its maximum and minimum (tilt-compensated, the
 * stride-mean gravity's projection) and its lateral specific force over a stride, the accelerometer's
 * turn cue. Immutable.
 *
 * <p>Lateral: the stride mean (weights (1/2, 1, 1, 1, 1/2)/4, {@link TiltCompensation#strideMeans}) of
 * the extrema's ay, averaged over the step's maximum and minimum, m/s^2. Walking sways the pelvis
 * sideways at the stride frequency and a stride mean cancels it; what is left is gravity on the
 * mounting's roll (constant) and, in a turn, the centripetal acceleration v*omega towards its centre
 * (less whatever the pelvis leans into the turn). NaN where the step has no whole stride of gap-free
 * walking around it, or its accelerometer is not a reading ({@link Extremum#accelerationPlausible}).
 *
 * @param hzMax   per step, Hz of its maximum, microtesla
 * @param hzMin   per step, Hz of its minimum
 * @param lateral per step, stride-mean lateral specific force, m/s^2 (NaN: none)
 */
public record FieldTrack(double[] hzMax, double[] hzMin, double[] lateral) {

    /**
     * @param ext        the steps' extrema, 2i the maximum and 2i+1 the minimum of step i
     * @param hz         their tilt-compensated vertical field
     * @param maxGapTicks extrema further apart belong to different walking bouts
     * @param lostBefore lines were lost between extremum k-1 and k
     */
    public static FieldTrack of(List<Extremum> ext, double[] hz, double maxGapTicks, boolean[] lostBefore) {
        int m = ext.size() / 2;
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        double[] ay = new double[ext.size()];
        // each loop is a method over CHUNK extrema (steps) at a time: compiled by invocation rather than interpreted
        // until the loop's OSR compile after ~60,000 iterations; the same order as one loop
        for (int k = 0; k < ay.length; k += CHUNK) {
            lateral(cols, ay, k, Math.min(ay.length, k + CHUNK));
        }
        double[] sm = strideMeans(ext, maxGapTicks, lostBefore, ay);
        double[] zMax = new double[m];
        double[] zMin = new double[m];
        double[] lat = new double[m];
        for (int i = 0; i < m; i += CHUNK) {
            steps(hz, sm, zMax, zMin, lat, i, Math.min(m, i + CHUNK));
        }
        return new FieldTrack(zMax, zMin, lat);
    }

    /** Extrema or steps a method takes at a time. */
    private static final int CHUNK = 64;

    /** Extrema from..to-1: their lateral acceleration, NaN where it is not plausible. */
    private static void lateral(ExtremumColumns cols, double[] ay, int from, int to) {
        for (int k = from; k < to; k++) {
            ay[k] = cols.accelerationPlausible(k) ? cols.ay(k) : Double.NaN;
        }
    }

    /** Steps from..to-1: the vertical field at their two extrema and their lateral stride mean. */
    private static void steps(double[] hz, double[] sm, double[] zMax, double[] zMin, double[] lat, int from, int to) {
        for (int i = from; i < to; i++) {
            zMax[i] = hz[2 * i];
            zMin[i] = hz[2 * i + 1];
            double a = sm[2 * i];
            double b = sm[2 * i + 1];
            lat[i] = Double.isNaN(a) ? b : Double.isNaN(b) ? a : (a + b) / 2;
        }
    }

    /**
     * Per extremum, the stride mean of {@code v}: the five-extremum window of
     * {@link TiltCompensation#strideMeans} where it is one gap-free stretch of walking, else the plain mean
     * of four consecutive gap-free extrema holding this one (one stride too: both sway directions, both
     * steps), else NaN. Next to a lost line the five-extremum window breaks for two steps each side, and a
     * disturbance with a few lines lost in it would have no turn cue at all.
     */
    static double[] strideMeans(List<Extremum> ext, double maxGapTicks, boolean[] lostBefore, double[] v) {
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        double[] five = TiltCompensation.strideMeans(cols, maxGapTicks, lostBefore, v);
        FourMeans four = new FourMeans(cols, maxGapTicks, lostBefore, v, five); // each entry read before replaced
        for (int k = 0; k < n; k += CHUNK) {
            four.fill(k, Math.min(n, k + CHUNK));
        }
        return five;
    }

    /**
     * {@link #strideMeans}' second pass: where extremum k has no five-extremum mean in {@code out}, the mean of the
     * first four gap-free consecutive extrema of {@code v} holding it.
     */
    private record FourMeans(ExtremumColumns cols, double maxGapTicks, boolean[] lostBefore, double[] v, double[] out) {
        /** Extrema from..to-1. */
        void fill(int from, int to) {
            for (int k = from; k < to; k++) {
                at(k);
            }
        }

        private void at(int k) {
            int n = cols.size();
            for (int from = k - 3; from <= k && Double.isNaN(out[k]); from++) {
                if (from >= 0 && from + 3 < n && contiguous(from, from + 3)) {
                    double sum = v[from] + v[from + 1] + v[from + 2] + v[from + 3];
                    out[k] = sum / 4; // NaN if one of them is not a reading
                }
            }
        }

        private boolean contiguous(int from, int to) {
            for (int i = from + 1; i <= to; i++) {
                if (lostBefore[i] || cols.tick(i) - cols.tick(i - 1) > maxGapTicks) {
                    return false;
                }
            }
            return true;
        }
    }

    /** Number of steps. */
    public int steps() {
        return hzMax.length;
    }

    /**
     * The same per step slot of a step table: slot s takes the next step where {@code interpolated[s]} is
     * false (received slots are the steps in order), NaN where it is true.
     */
    public FieldTrack bySlot(boolean[] interpolated, int slots) {
        double[] zMax = new double[slots];
        double[] zMin = new double[slots];
        double[] lat = new double[slots];
        FieldTrack out = new FieldTrack(zMax, zMin, lat);
        int g = 0;
        for (int s = 0; s < slots; s += CHUNK) {
            g = bySlot(interpolated, out, g, s, Math.min(slots, s + CHUNK));
        }
        return out;
    }

    /** Slots from..to-1 of {@link #bySlot} into {@code out}, {@code g} the step of the first received one; the next. */
    private int bySlot(boolean[] interpolated, FieldTrack out, int g, int from, int to) {
        for (int s = from; s < to; s++) {
            if (interpolated[s] || g >= steps()) {
                out.hzMax[s] = out.hzMin[s] = out.lateral[s] = Double.NaN;
            } else {
                out.hzMax[s] = hzMax[g];
                out.hzMin[s] = hzMin[g];
                out.lateral[s] = lateral[g];
                g++;
            }
        }
        return g;
    }
}
