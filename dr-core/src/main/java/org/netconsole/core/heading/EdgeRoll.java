package org.netconsole.core.heading;

/**
 * The roll of a bout's closing steps where the stride mean they borrow their gravity from leans into a turn.
 *
 * <p>The extrema at a bout's end take the gravity of the last stride mean clear of it ({@link TiltCompensation}): their
 * own hold the slowing down, which is forward (pitch). A turn just before a stop (into a room, at a door) leaves that
 * stride mean leaning into the turn: walkers lean by about half the angle that balances v^2 * curvature, several
 * degrees on a tight corner, and the closing steps, slowing to a stand, no longer do (the lean goes with v^2). With
 * the field's dip a roll error is a heading error of about tan(I) times it: the building's last two steps of a bout
 * read -2.6 deg along the turn (docs/ACCURACY.md "Branch turn15"). Their own stride means have no stride after them
 * (the feet coming together sway sideways), so the roll is the walk's before the turn: the nearest stride mean that
 * does not turn, within {@link #REACH} extrema; the pitch stays the borrowed one's (the trunk's forward lean changes
 * with speed, not with turning). Bout starts keep theirs: a start often turns out of the room within its first steps,
 * where the walker is already leaning (turn15 measured the same rule there: first two steps' mean error +0.47 ->
 * +0.94 deg).
 */
final class EdgeRoll {
    /** How far into the bout, in extrema, a closing step looks for a stride mean not in a turn (three strides). */
    static final int REACH = 12;

    private EdgeRoll() {}

    /**
     * The extremum whose stride mean gives extremum k its roll where k, at a bout's end, borrows the gravity of the
     * turning stride mean {@code s}: the nearest before s that does not turn, nor does the one a step after it, within
     * {@link #REACH}; else -1 (s's own).
     */
    static int uprightSource(double[] psi, int boutStart, int boutEnd, int k, int s) {
        if (s >= k || !turning(psi, boutStart, boutEnd, s)) {
            return -1; // not a bout's end, or its source walks straight
        }
        // clear of the turn by a step: the stride mean a step further in does not turn either (one whose window
        // just touches the turn's first extrema holds a share of their lean and centripetal pull)
        for (int j = s - 1; s - j <= REACH && j - 2 >= boutStart; j--) {
            if (!turning(psi, boutStart, boutEnd, j) && !turning(psi, boutStart, boutEnd, j + 2)) {
                return j;
            }
        }
        return -1;
    }

    /**
     * Whether the stride mean of extremum j turns: its stride's ends (the same phase, so the pelvis' yaw swing
     * cancels) read headings over {@link TiltCompensation#STEADY_TURN_RAD} apart; NaN counts as turning.
     */
    static boolean turning(double[] psi, int boutStart, int boutEnd, int j) {
        if (j - 2 < boutStart || j + 2 > boutEnd) {
            return false;
        }
        return !(Math.abs(Angles.shortestArc(psi[j - 2], psi[j + 2])) <= TiltCompensation.STEADY_TURN_RAD);
    }

    /**
     * Gravity (unit) with the pitch of stride mean {@code s} and the roll of {@code r}: the sensor's forward component
     * s's, the sideways one r's, the vertical what is left (its sign s's).
     */
    static double[] compose(double[] gx, double[] gy, double[] gz, int s, int r) {
        double ns = Math.sqrt(gx[s] * gx[s] + gy[s] * gy[s] + gz[s] * gz[s]);
        double nr = Math.sqrt(gx[r] * gx[r] + gy[r] * gy[r] + gz[r] * gz[r]);
        double x = gx[s] / ns;
        double y = gy[r] / nr;
        double z = Math.copySign(Math.sqrt(Math.max(0, 1 - x * x - y * y)), gz[s]);
        return new double[] {x, y, z};
    }
}
