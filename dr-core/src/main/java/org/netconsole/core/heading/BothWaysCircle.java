package org.netconsole.core.heading;

import java.util.Arrays;

/**
 * The calibration circle walked once each way (clockwise, then counter-clockwise, or the other order), as a
 * ship's compass is swung both ways. Walking a tight circle the trunk leans into the turn and the centripetal
 * correction of the tilt is left with an error; both are sideways, so they move the ring's centre like hard iron,
 * and both flip sign with the turn direction: one way they cannot be told from hard iron, both ways they cancel.
 * The two parts share one ring shape (the soft iron is the sensor's, whichever way it turns) and have a centre
 * each; the calibration's centre is the mean of the two.
 */
public final class BothWaysCircle {
    /**
     * Least turn each way: each part needs a centre of its own, so it must go round all headings but the widest gap
     * the calibration allows ({@link CompassCalibrator#MAX_HEADING_GAP_DEG}). One turn each way measures about 290-330
     * deg between its first and last stride means (a stride mean lags its extremum by a stride).
     */
    public static final double MIN_TURN_EACH_WAY = Math.toRadians(360 - CompassCalibrator.MAX_HEADING_GAP_DEG);
    /**
     * Largest distance between the two parts' centres, as a share of the ring's radius: a lean of 6 deg in a
     * field dipping 65 deg moves each centre by about a fifth of the radius, the other way for the other part;
     * much more than twice that is no lean but a fit gone wrong.
     */
    static final double MAX_SPLIT_OF_RADIUS = 0.8;
    /** Stride means left out each side of the reversal: a stride mean's window spans about two strides. */
    static final int REVERSAL_GUARD = 4;

    /**
     * Where the turn reverses.
     *
     * @param at         the first point of the second part
     * @param firstDeg   the first part's turn, degrees
     * @param secondDeg  the second part's
     */
    public record Split(int at, double firstDeg, double secondDeg) {}

    /**
     * The shared-shape fit.
     *
     * @param calibration the calibration: the shared shape, centred on the mean of the two parts' centres
     * @param split       where the parts meet
     * @param apartUt     the distance between the two parts' centres, uT (twice the one-sided offset)
     */
    public record Fit(CompassCalibration calibration, Split split, double apartUt) {}

    private BothWaysCircle() {}

    /**
     * Where a circle walked once each way reverses, from the stride means' apparent roll {@code roll} (radians,
     * per extremum; NaN: none) over {@code from..to-1}: the centripetal acceleration points into the turn, so the
     * accelerometer reads gravity tilted out of it by what the trunk's lean does not take up, one way for a
     * clockwise turn and the other way back, a step in the roll. The step is the split that best fits the roll by
     * one level before it and one after (least squares); each side must hold {@code least} finite values. Returns
     * the first index of the second part and the two levels {at, before, after}, or null. Whether there is a
     * reversal at all the caller decides from the turns on either side: a circle walked one way has a best split
     * too.
     */
    public static double[] reversal(double[] roll, int from, int to, int least) {
        int n = 0;
        double total = 0;
        for (int k = from; k < to; k++) {
            if (!Double.isNaN(roll[k])) {
                n++;
                total += roll[k];
            }
        }
        double best = 0;
        double[] r = null;
        double sum = 0;
        int before = 0;
        for (int k = from; k < to; k++) {
            if (before >= least && n - before >= least) {
                double a = sum / before;
                double b = (total - sum) / (n - before);
                double gain = (a - b) * (a - b) * before * (n - before) / n; // the squares the step explains
                if (gain > best) {
                    best = gain;
                    r = new double[] {k, a, b};
                }
            }
            if (!Double.isNaN(roll[k])) {
                before++;
                sum += roll[k];
            }
        }
        return r;
    }

    /**
     * Where the turn of the points (in time order), seen through {@code provisional}, reverses: the point farthest
     * (in unwrapped heading) from the first; null unless both parts turn at least {@link #MIN_TURN_EACH_WAY}.
     */
    static Split split(double[] x, double[] y, EllipseFit.Ring provisional) {
        CompassCalibration cal = provisional.calibration("ring");
        int n = x.length;
        double turn = 0;
        double prev = Math.atan2(cal.y(x[0], y[0]), cal.x(x[0], y[0]));
        double[] at = new double[n];
        int far = 0;
        for (int i = 1; i < n; i++) {
            double psi = Math.atan2(cal.y(x[i], y[i]), cal.x(x[i], y[i]));
            turn += Angles.shortestArc(prev, psi);
            prev = psi;
            at[i] = turn;
            if (Math.abs(turn) > Math.abs(at[far])) {
                far = i;
            }
        }
        double first = Math.abs(at[far]);
        double second = Math.abs(at[n - 1] - at[far]);
        if (first < MIN_TURN_EACH_WAY || second < MIN_TURN_EACH_WAY) {
            return null;
        }
        return new Split(far + 1, Math.toDegrees(first), Math.toDegrees(second));
    }

    /**
     * The circle's ring with one shape and a centre per direction, or null when it was walked one way, or the fit is
     * not well conditioned (then the one-way conic stands): {@code provisional} is the one-way conic through the
     * same points, for their headings.
     */
    static Fit fit(double[] x, double[] y, EllipseFit.Ring provisional) {
        if (provisional == null || x.length < 2 * CircleRefit.MIN_POINTS) {
            return null;
        }
        Split s = split(x, y, provisional);
        if (s == null || s.at() < CircleRefit.MIN_POINTS || x.length - s.at() < CircleRefit.MIN_POINTS) {
            return null;
        }
        double[] w = new double[x.length];
        Arrays.fill(w, 1.0);
        EllipseFit.dropStrays(x, y, w); // a corrupted line's stride means
        // the stride means whose window straddles the reversal mix the two directions' offsets
        for (int i = Math.max(0, s.at() - REVERSAL_GUARD); i < Math.min(x.length, s.at() + REVERSAL_GUARD); i++) {
            w[i] = 0;
        }
        EllipseFit.Ring[] parts = EllipseFit.sharedShape(x, y, w, s.at());
        if (parts == null) {
            return null;
        }
        // again without the points beyond OUTLIER_MADS median deviations off their part's ring
        double[] dev = new double[x.length];
        for (int i = 0; i < x.length; i++) {
            dev[i] = parts[i < s.at() ? 0 : 1].deviation(x[i], y[i]);
        }
        double limit = CalibrationRefiner.outlierLimit(dev, dev.length);
        int keptFirst = 0;
        int keptSecond = 0;
        for (int i = 0; i < x.length; i++) {
            w[i] = w[i] > 0 && dev[i] <= limit ? 1 : 0;
            if (w[i] > 0) {
                keptFirst += i < s.at() ? 1 : 0;
                keptSecond += i < s.at() ? 0 : 1;
            }
        }
        if (keptFirst >= CircleRefit.MIN_POINTS && keptSecond >= CircleRefit.MIN_POINTS) {
            EllipseFit.Ring[] again = EllipseFit.sharedShape(x, y, w, s.at());
            parts = again != null ? again : parts;
        }
        EllipseFit.Ring a = parts[0];
        EllipseFit.Ring b = parts[1];
        Sym2 q = a.q().scale(0.5).plus(b.q().scale(0.5));
        EllipseFit.Ring ring = new EllipseFit.Ring((a.cx() + b.cx()) / 2, (a.cy() + b.cy()) / 2, q);
        double apart = Math.hypot(a.cx() - b.cx(), a.cy() - b.cy());
        if (!(ring.axisRatio() < CircleRefit.MAX_AXIS_RATIO) || !(apart <= MAX_SPLIT_OF_RADIUS * ring.radius())) {
            return null;
        }
        return new Fit(ring.calibration("circle"), s, apart);
    }
}
