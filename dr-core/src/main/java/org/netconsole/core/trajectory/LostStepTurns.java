package org.netconsole.core.trajectory;

import org.netconsole.core.heading.Angles;

/**
 * Headings of lost steps that were walked turning (issue 12): across a hole on the calibration circle or in a
 * steady turn the lost steps keep turning instead of cutting the shorter arc. Arrays are per slot of a
 * {@link StepTable}; cos/sin the slots' heading vectors, valid on received slots.
 */
final class LostStepTurns {
    private LostStepTurns() {}

    /** Largest stride-frequency swing of a step's heading taken out beside a hole, rad (pelvic roll of 2-4 deg: 3-6). */
    static final double MAX_SWING = Math.toRadians(8);

    /** Least turn rate on both sides of a gap for its lost steps to keep turning, rad/s (a 3 m circle at 0.8 m/s: 0.27). */
    static final double MIN_TURN_RATE = 0.2;
    /** Received steps each side that give a gap's turn rates. */
    private static final int TURN_STEPS = 2;

    /**
     * The calibration circle's turn rate, rad/s (clockwise positive): its received consecutive steps' turn over their
     * time; NaN without a calibration walk or when it turns slower than {@link #MIN_TURN_RATE}.
     */
    static double circleRate(double[] cos, double[] sin, double[] timeS, boolean[] onCircle, boolean[] interpolated) {
        int n = timeS.length;
        double turn = 0;
        double time = 0;
        for (int i = 0; i + 1 < n; i++) {
            if (onCircle[i] && onCircle[i + 1] && !interpolated[i] && !interpolated[i + 1]) {
                turn += Angles.shortestArc(Angles.fastAtan2(sin[i], cos[i]), Angles.fastAtan2(sin[i + 1], cos[i + 1]));
                time += timeS[i + 1] - timeS[i];
            }
        }
        double w = time > 0 ? turn / time : Double.NaN;
        return Math.abs(w) >= MIN_TURN_RATE ? w : Double.NaN;
    }

    /**
     * The turn from received slot {@code from} to {@code to} across the lost steps between them: the shorter arc,
     * plus whole turns when both sides turn the same way steadily (a circle walked through a hole: the lost steps
     * kept turning, and the shorter arc would walk them straight across it).
     */
    static double continuedArc(
            double[] cos, double[] sin, double[] timeS, boolean[] interpolated, int from, int to, double circleRate) {
        int n = timeS.length;
        double h0 = Angles.fastAtan2(sin[from], cos[from]);
        double h1 = Angles.fastAtan2(sin[to], cos[to]);
        double arc = Angles.shortestArc(h0, h1);
        int a = from;
        while (a > 0 && from - a < TURN_STEPS && !interpolated[a - 1]) {
            a--;
        }
        int b = to;
        while (b < n - 1 && b - to < TURN_STEPS && !interpolated[b + 1]) {
            b++;
        }
        double w = Double.NaN;
        if (a != from && b != to) {
            double w0 = turn(cos, sin, a, from) / (timeS[from] - timeS[a]);
            double w1 = turn(cos, sin, to, b) / (timeS[b] - timeS[to]);
            if (w0 * w1 > 0
                    && Math.min(Math.abs(w0), Math.abs(w1)) >= MIN_TURN_RATE
                    && Math.abs(w0 - w1) <= 0.5 * Math.max(Math.abs(w0), Math.abs(w1))) {
                w = 0.5 * (w0 + w1);
            }
        }
        if (Double.isNaN(w) && !Double.isNaN(circleRate)) {
            // on the calibration circle, when the hole was walked through (no stand in it: its steps as far apart
            // as the received ones next to it)
            double period = a != from
                    ? (timeS[from] - timeS[a]) / (from - a)
                    : b != to ? (timeS[b] - timeS[to]) / (b - to) : Double.NaN;
            if ((timeS[to] - timeS[from]) / (to - from) <= 1.5 * period) {
                w = circleRate;
            }
        }
        if (Double.isNaN(w)) {
            return arc;
        }
        double expected = w * (timeS[to] - timeS[from]);
        return arc + 2 * Math.PI * Math.rint((expected - arc) / (2 * Math.PI));
    }

    /** Heading turned from received slot a to received slot b, step by step, rad. */
    private static double turn(double[] cos, double[] sin, int a, int b) {
        double t = 0;
        for (int k = a; k < b; k++) {
            t += Angles.shortestArc(Angles.fastAtan2(sin[k], cos[k]), Angles.fastAtan2(sin[k + 1], cos[k + 1]));
        }
        return t;
    }
}
