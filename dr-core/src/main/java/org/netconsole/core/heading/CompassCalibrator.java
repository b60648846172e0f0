package org.netconsole.core.heading;

import java.util.Arrays;

/**
 * Static calibration from the tilt-compensated (Hx, Hy) of a calibration walk (the subject
 * walks a small circle). Two methods here ({@link Method#CIRCLE}, the default, needs the walk's stride
 * means: {@code PreparedSession.calibrate}, which falls back to the percentile one):
 * <ul>
 * <li>{@link Method#PERCENTILE}, the paper's with ALGORITHM.md's corrected offset:
 * {@code Xsf = max(1, (Hy95-Hy05)/(Hx95-Hx05))}, {@code Xoff = 0.8*((Hx95-Hx05)/2 - Hx95)*Xsf}, and
 * the same for y;</li>
 * <li>{@link Method#ELLIPSE}: least-squares fit of an axis-aligned ellipse
 * {@code A x^2 + B y^2 + C x + D y = 1} (the model the calibration can undo: scale and offset
 * per axis), centre and semi-axes from it, the shorter axis scaled up as above, offsets
 * undamped (a least-squares centre is unbiased; the 0.8 of the percentile method guards against
 * percentiles that overshoot).</li>
 * </ul>
 * Both refuse a span whose headings, seen from the provisional centre, leave a gap wider than
 * {@link #MAX_HEADING_GAP_DEG}: a partial arc says nothing about the far side of the circle.
 */
public final class CompassCalibrator {
    /** Widest heading sector the calibration walk may leave out, degrees. */
    public static final double MAX_HEADING_GAP_DEG = 90.0;
    /** Fewest samples a calibration needs (a circle of about 10 steps). */
    public static final int MIN_SAMPLES = 16;
    /**
     * A single extremum this far off its ring, as a share of the radius, is no reading of the circle's field: the
     * gait's roll moves one by about a tenth, the uncorrected centripetal tilt of a circle walked both ways by a fifth
     * each way of one ring through both; a line corrupted on a magnetometer channel, or steel passed close by, by
     * several radii, and one such point drags a least-squares conic and with it every turn rate read through it.
     */
    public static final double OFF_RING = 0.5;

    /** The one stray test: a point whose distance from its ring's centre is {@code deviation} off the radius, relative. */
    public static boolean stray(double deviation) {
        return deviation > OFF_RING;
    }

    /**
     * Largest share of points allowed within half the radius of the provisional centre. On a ring
     * there are none (noise aside); a uniform blob has about 20%, a straight walk's arc over 30%.
     */
    static final double MAX_INSIDE_SHARE = 0.05;

    /**
     * PERCENTILE and ELLIPSE over the walk's single extrema; CIRCLE: a conic through its stride means, its pitch
     * levelled with the walk's ({@link CircleRefit}): the gait's attitude cancelled, which a circle at walking speed
     * needs (docs/ACCURACY.md "Issue 12 section 1"); here, without stride means, it is the percentile method.
     */
    public enum Method {
        PERCENTILE,
        ELLIPSE,
        CIRCLE
    }

    private CompassCalibrator() {}

    /** Calibration from (Hx, Hy) alone, with no tilt-bias correction. */
    public static CompassCalibration calibrate(double[] hx, double[] hy, int n, Method method) {
        return calibrate(hx, hy, null, n, method);
    }

    /**
     * Calibration from (Hx, Hy) and the vertical field Hz of the same samples (null: none). With Hz,
     * a tilt bias the calibration walk itself causes (walking a tight circle is not walking straight:
     * slower, leaning, turning) is removed first. Such a bias is constant in the body frame and shifts
     * (Hx, Hy) by {@code -Bv * tilt}, exactly like hard iron, so the ring alone cannot tell them apart;
     * but it also makes Hz swing with heading, {@code Hz = Bv + Bh * (dy cos psi + dx sin psi)}, which
     * hard iron does not. A least-squares fit of Hz against the provisional heading gives the bias and
     * (Hx, Hy) are corrected by {@code Bv/Bh} times the fitted swing before calibrating.
     */
    public static CompassCalibration calibrate(double[] hx, double[] hy, double[] hz, int n, Method method) {
        if (n < MIN_SAMPLES) {
            throw new CalibrationException("calibration span has " + n + " extrema, at least " + MIN_SAMPLES
                    + " needed (walk a full small circle between the calibration marks)");
        }
        double[] x = Arrays.copyOf(hx, n);
        double[] y = Arrays.copyOf(hy, n);
        double[] sx = x.clone();
        double[] sy = y.clone();
        Arrays.sort(sx);
        Arrays.sort(sy);
        double x95 = percentile(sx, 0.95);
        double x05 = percentile(sx, 0.05);
        double y95 = percentile(sy, 0.95);
        double y05 = percentile(sy, 0.05);
        if (!(x95 - x05 > 0) || !(y95 - y05 > 0)) {
            throw new CalibrationException("calibration span does not cover all headings (the field does not turn)");
        }
        checkCoverage(x, y, (x95 + x05) / 2, (y95 + y05) / 2, x95 - x05, y95 - y05);
        if (hz != null) {
            removeTiltBias(x, y, Arrays.copyOf(hz, n), (x95 + x05) / 2, (y95 + y05) / 2, (x95 - x05 + y95 - y05) / 4);
            sx = x.clone();
            sy = y.clone();
            Arrays.sort(sx);
            Arrays.sort(sy);
            x95 = percentile(sx, 0.95);
            x05 = percentile(sx, 0.05);
            y95 = percentile(sy, 0.95);
            y05 = percentile(sy, 0.05);
        }
        return switch (method) {
            case PERCENTILE, CIRCLE -> {
                double xsf = Math.max(1, (y95 - y05) / (x95 - x05));
                double ysf = Math.max(1, (x95 - x05) / (y95 - y05));
                double xoff = 0.8 * ((x95 - x05) / 2 - x95) * xsf;
                double yoff = 0.8 * ((y95 - y05) / 2 - y95) * ysf;
                yield new CompassCalibration(xsf, ysf, xoff, yoff, "percentile");
            }
            case ELLIPSE -> ellipse(x, y);
        };
    }

    /**
     * Fits Hz = c0 + c1 cos(psi) + c2 sin(psi) and moves (x, y) by (c0/R) (c1, c2); see {@link #calibrate}.
     * Least squares twice: the second time without the samples whose residual exceeds 3 median absolute
     * residuals (a line corrupted in EEPROM arrives with a good CRC and wild field values, and one such
     * sample would otherwise move the whole correction).
     */
    static void removeTiltBias(double[] x, double[] y, double[] z, double cx, double cy, double r) {
        int n = x.length;
        double[] cos = new double[n];
        double[] sin = new double[n];
        boolean[] use = new boolean[n];
        for (int i = 0; i < n; i++) {
            double psi = Math.atan2(y[i] - cy, x[i] - cx);
            cos[i] = Math.cos(psi);
            sin[i] = Math.sin(psi);
            use[i] = true;
        }
        double[] c = fitHz(z, cos, sin, use);
        if (c == null || !(r > 0)) {
            return;
        }
        double[] res = new double[n];
        for (int i = 0; i < n; i++) {
            res[i] = Math.abs(z[i] - c[0] - c[1] * cos[i] - c[2] * sin[i]);
        }
        double[] sorted = res.clone();
        Arrays.sort(sorted);
        double mad = sorted[n / 2];
        for (int i = 0; i < n; i++) {
            use[i] = res[i] <= 3 * mad;
        }
        c = fitHz(z, cos, sin, use);
        if (c == null) {
            return;
        }
        double f = c[0] / r;
        for (int i = 0; i < n; i++) {
            x[i] += f * c[1];
            y[i] += f * c[2];
        }
    }

    /** Least squares of {@code z = c0 + c1 cos + c2 sin} over the samples in {@code use}; null if singular. */
    static double[] fitHz(double[] z, double[] cos, double[] sin, boolean[] use) {
        double[][] m = new double[3][4];
        for (int i = 0; i < z.length; i++) {
            if (!use[i]) {
                continue;
            }
            double[] row = {1, cos[i], sin[i]};
            for (int p = 0; p < 3; p++) {
                for (int q = 0; q < 3; q++) {
                    m[p][q] += row[p] * row[q];
                }
                m[p][3] += row[p] * z[i];
            }
        }
        return LinearSolve.solve(m);
    }

    /**
     * The ring through the points {@code from..to-1} of (hx, hy) as a calibration that makes it a circle centred
     * on the origin: a conic of any orientation (the symmetric square root of its shape, as
     * {@link CalibrationRefiner} does for a walk), a circle when the points do not fit an ellipse; null if
     * neither fits. What it is for is reading turn rates off the ring (its centre matters, its shape a little).
     */
    public static CompassCalibration ring(double[] hx, double[] hy, int from, int to) {
        double[] x = Arrays.copyOfRange(hx, from, to);
        double[] y = Arrays.copyOfRange(hy, from, to);
        double[] w = new double[x.length];
        Arrays.fill(w, 1.0);
        EllipseFit.Ring[] r = EllipseFit.withoutStrays(x, y, w, x.length, v -> EllipseFit.oneRing(x, y, v));
        return r == null ? null : r[0].calibration("ring");
    }

    /**
     * The rings of a circle walked once each way, the points {@code from..at-1} one way and {@code at..to-1} back:
     * one shape (the sensor's soft iron, whichever way it turns), a centre each ({@link BothWaysCircle}). Returns
     * {first, second, their mean centre} as calibrations, or null when the fit is singular or no ellipse.
     */
    public static CompassCalibration[] ringsEachWay(double[] hx, double[] hy, int from, int at, int to) {
        double[] x = Arrays.copyOfRange(hx, from, to);
        double[] y = Arrays.copyOfRange(hy, from, to);
        double[] w = new double[x.length];
        Arrays.fill(w, 1.0);
        EllipseFit.dropStrays(x, y, w); // one stray can keep the pair from fitting at all
        // the extrema whose stride means straddle the reversal mix the two directions' tilts
        int lo = Math.max(0, at - from - BothWaysCircle.REVERSAL_GUARD);
        Arrays.fill(w, lo, Math.max(lo, Math.min(x.length, at - from + BothWaysCircle.REVERSAL_GUARD)), 0.0);
        EllipseFit.Ring[] r =
                EllipseFit.withoutStrays(x, y, w, at - from, v -> EllipseFit.sharedShape(x, y, v, at - from));
        if (r == null || !(r[0].axisRatio() < 2)) {
            return null;
        }
        EllipseFit.Ring mean = new EllipseFit.Ring(
                (r[0].cx() + r[1].cx()) / 2,
                (r[0].cy() + r[1].cy()) / 2,
                r[0].q().scale(0.5).plus(r[1].q().scale(0.5)));
        return new CompassCalibration[] {r[0].calibration("ring"), r[1].calibration("ring"), mean.calibration("ring")};
    }

    /** Distance between the ring centres of two calibrations (where each maps to the origin), uT. */
    public static double centreDistance(CompassCalibration a, CompassCalibration b) {
        double[] ca = new Sym2(a.xsf(), a.xy(), a.ysf()).solve(-a.xoff(), -a.yoff());
        double[] cb = new Sym2(b.xsf(), b.xy(), b.ysf()).solve(-b.xoff(), -b.yoff());
        return Math.hypot(ca[0] - cb[0], ca[1] - cb[1]);
    }

    /** Linear interpolation between order statistics of sorted data. */
    static double percentile(double[] sorted, double p) {
        double pos = p * (sorted.length - 1);
        int i = (int) Math.floor(pos);
        int j = Math.min(i + 1, sorted.length - 1);
        return sorted[i] + (pos - i) * (sorted[j] - sorted[i]);
    }

    private static void checkCoverage(double[] x, double[] y, double cx, double cy, double rx, double ry) {
        double[] a = new double[x.length];
        int inside = 0;
        for (int i = 0; i < x.length; i++) {
            double u = (x[i] - cx) / (rx / 2);
            double v = (y[i] - cy) / (ry / 2);
            a[i] = Math.atan2(v, u);
            if (u * u + v * v < 0.25) {
                inside++;
            }
        }
        // Turning through all headings puts the points on a ring; walking one way (with its yaw sway)
        // gives a blob or a short arc, whose angles seen from its own middle go all round too.
        if (inside > MAX_INSIDE_SHARE * x.length) {
            throw new CalibrationException(String.format(
                    java.util.Locale.ROOT,
                    "calibration span does not cover all headings: the field does not trace a circle "
                            + "(%.0f%% of the points near its centre); walk a full small circle",
                    100.0 * inside / x.length));
        }
        Arrays.sort(a);
        double gap = a[0] + 2 * Math.PI - a[a.length - 1];
        for (int i = 1; i < a.length; i++) {
            gap = Math.max(gap, a[i] - a[i - 1]);
        }
        double gapDeg = Math.toDegrees(gap);
        if (gapDeg > MAX_HEADING_GAP_DEG) {
            throw new CalibrationException(String.format(
                    java.util.Locale.ROOT,
                    "calibration span does not cover all headings: %.0f degrees of the circle are missing "
                            + "(at most %.0f allowed); walk a full small circle",
                    gapDeg,
                    MAX_HEADING_GAP_DEG));
        }
    }

    private static CompassCalibration ellipse(double[] x, double[] y) {
        double[] w = new double[x.length];
        java.util.Arrays.fill(w, 1.0);
        double[] e = EllipseFit.fit(x, y, w);
        if (e == null) {
            throw new CalibrationException(
                    "calibration span does not fit an ellipse (field disturbed during the walk?)");
        }
        double xsf = Math.max(1, e[3] / e[2]);
        double ysf = Math.max(1, e[2] / e[3]);
        return new CompassCalibration(xsf, ysf, -e[0] * xsf, -e[1] * ysf, "ellipse");
    }
}
