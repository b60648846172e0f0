package org.netconsole.core.dr;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.msg.Line;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectedSteps;
import org.netconsole.core.step.ExtremumColumns;

/**
 * Where a session's calibration walk lies: between its 'E' marks, or, when one mark was lost (each is one line), from
 * the lone mark to where the headings' turn ends (the circle's bout, a hole of lost lines beyond it). Taken out of
 * {@link PreparedSession}, which prepares a session around it.
 */
final class CalibrationSpan {
    private CalibrationSpan() {}

    /**
     * Longest a calibration circle may take, s: two turns of a 3 m circle at 0.8 m/s take 47 s. Walked once each way
     * each direction may take as long (two turns each way of that circle take 94 s): the lone-mark search restarts the
     * clock where a first direction of at least {@link #MIN_CIRCLE_TURN} reverses.
     */
    static final double MAX_CIRCLE_S = 90.0;

    /**
     * The calibration walk: the last span from an 'E' code 1 to the next code 2. When only one of the
     * two marks arrived (each is one line, and lines get lost), the other end is found from the
     * headings ({@link #turnSpan}). Hard iron smaller than the horizontal field leaves the origin inside
     * the ring, so the (uncalibrated) heading counts one revolution per circle.
     * Returns {@link TimeSpan#NONE} when there is no mark, or the turn is not found, or a lone mark and no headings
     * ({@code hx} null).
     */
    static TimeSpan findCalibrationSpan(
            SessionLines lines, double rate, DetectedSteps steps, double[] hx, double[] hy) {
        double start = Double.NaN;
        double loneStart = Double.NaN;
        double loneEnd = Double.NaN;
        List<TimeSpan> spans = new ArrayList<>();
        // events only: a scan over 64 lines a call (compiled by invocation), not a day's 262,000 interpreted
        for (int i = lines.nextEvent(0); i >= 0; i = lines.nextEvent(i + 1)) {
            int code = lines.eventCode(i);
            if (code == Line.Event.CALIBRATION_START) {
                if (!Double.isNaN(start)) {
                    loneStart = start; // a start whose end was lost
                }
                start = lines.tick(i) / rate;
            } else if (code == Line.Event.CALIBRATION_END) {
                if (!Double.isNaN(start)) {
                    spans.add(new TimeSpan(start, lines.tick(i) / rate));
                    start = Double.NaN;
                } else {
                    loneEnd = lines.tick(i) / rate; // an end whose start was lost
                }
            }
        }
        if (!Double.isNaN(start)) {
            loneStart = start;
        }
        if (!spans.isEmpty()) {
            return spans.get(spans.size() - 1); // a re-done calibration replaces a bad one
        }
        if (hx == null) {
            return TimeSpan.NONE; // the caller has no headings yet
        }
        int n = hx.length;
        double[] t = new double[n];
        long[] es = new long[n];
        ExtremumColumns max = ExtremumColumns.copyOf(steps.maxima());
        ExtremumColumns min = ExtremumColumns.copyOf(steps.minima());
        for (int i = 0; i < steps.count(); i++) {
            t[2 * i] = max.tick(i) / rate;
            t[2 * i + 1] = min.tick(i) / rate;
            es[2 * i] = max.seq(i);
            es[2 * i + 1] = min.seq(i);
        }
        Holes holes = new Holes(lines, lines.seq(), rate);
        if (!Double.isNaN(loneStart)) {
            TimeSpan span = turnSpan(t, es, hx, hy, loneStart, +1, holes, 0);
            if (span != null) {
                return span;
            }
        }
        if (!Double.isNaN(loneEnd)) {
            TimeSpan span = turnSpan(t, es, hx, hy, loneEnd, -1, holes, 0);
            if (span != null) {
                return span;
            }
        }
        return TimeSpan.NONE;
    }

    /** Least turn that counts as the calibration circle when the walk around it stops or pauses. */
    static final double MIN_CIRCLE_TURN = Math.toRadians(300);
    /** A pause between extrema longer than this ends the circle's walking bout, s. */
    static final double BOUT_GAP_S = 2.0;
    /** A hole whose far side lies this close to the next bout's first extremum ends in that bout's walking, s. */
    static final double WALKING_AFTER_HOLE_S = 1.0;
    /** Walking that turns less than this a step is no calibration circle (r = 1.5 m: about 27 deg a step). */
    static final double STRAIGHT_TURN = Math.toRadians(10);

    static final int STRAIGHT_STEPS = 4;

    /**
     * From the mark at {@code from}, forwards (dir +1) or backwards (-1) over the step extrema: the
     * calibration walk is the whole walking bout the mark ends, however many turns it took (one, or
     * two as a careful operator walks it), when that bout ends (a pause over {@link #BOUT_GAP_S}, or the
     * session's edge) within {@link #MAX_CIRCLE_S} while still turning ({@link #TURNING_MIN_DEG} in its
     * last {@link #TURNING_S}). The other mark was lost, so it lies in a hole of lost lines: when the
     * pause holds one, the span reaches across the largest hole in the pause (what was lost there is the
     * circle, or the stand next to it, and a step inferred in it belongs to the circle, not to the walk
     * beyond it), however little of the circle's turn arrived; without a hole the bout must have turned
     * at least {@link #MIN_CIRCLE_TURN}. When the subject walked on (no pause within the longest circle,
     * or no longer turning at the bout's end) the circle ends where the heading last completed a whole
     * turn: a circle walked twice is not cut at its first.
     */
    /**
     * The directions of a calibration walk's turn so far (a circle walked once each way reverses once, a turn back by
     * more than {@link #REVERSAL_TURN}): which direction (0, 1, then 2 for whatever follows), the turn it started at,
     * its farthest turn and when, when the last reversal was, and how far the first two directions turned, radians.
     */
    private record Directions(
            int index, double start, double far, double farS, double reversalS, double first, double second) {
        static Directions from(double s) {
            return new Directions(0, 0, 0, s, s, 0, 0);
        }

        /** With the heading's turn reaching {@code turn} at {@code s}. */
        Directions after(double turn, double s) {
            if (Math.abs(turn - start) > Math.abs(far - start)) {
                return extended(index, start, turn, s, reversalS);
            }
            if (Math.abs(far - turn) > REVERSAL_TURN && index < 2) {
                return extended(index + 1, far, turn, s, farS);
            }
            return this;
        }

        private Directions extended(int i, double st, double f, double fs, double rev) {
            double extent = Math.abs(f - st);
            return new Directions(i, st, f, fs, rev, i == 0 ? extent : first, i == 1 ? extent : second);
        }
    }

    private static TimeSpan turnSpan(
            double[] t, long[] es, double[] hx, double[] hy, double from, int dir, Holes holes, double carried) {
        int n = t.length;
        double[] turnAt = new double[n];
        double[] timeAt = new double[n];
        int m = 0;
        double turn = 0;
        int prev = -1;
        double most = 0;
        boolean walkedOn = false;
        // the turn's reversals, for a circle walked once each way: each extremum's direction and turn within it
        int[] segAt = new int[n];
        double[] segTurn = new double[n];
        Directions d = Directions.from(from);
        double[] mostAt = new double[n];
        for (int i = 0; i < n; i++) {
            int k = dir > 0 ? i : n - 1 - i;
            if (dir > 0 ? t[k] < from : t[k] > from) {
                continue;
            }
            // each direction of a circle walked once each way is a circle of its own, and gets as long
            double since = d.index() == 1 && d.first() >= MIN_CIRCLE_TURN ? d.reversalS() : from;
            if (Math.abs(t[k] - since) > MAX_CIRCLE_S) {
                walkedOn = true; // no pause within the longest circle
                break;
            }
            if (prev >= 0) {
                if (Math.abs(t[k] - t[prev]) > BOUT_GAP_S) {
                    break;
                }
                turn += Angles.shortestArc(Math.atan2(hy[prev], hx[prev]), Math.atan2(hy[k], hx[k]));
                most = Math.max(most, Math.abs(turn));
                d = d.after(turn, t[k]);
            }
            segAt[m] = d.index();
            segTurn[m] = Math.abs(turn - d.start());
            turnAt[m] = turn;
            mostAt[m] = most;
            timeAt[m++] = t[k];
            prev = k;
        }
        if (prev < 0) {
            return null;
        }
        boolean bothWays = d.first() >= MIN_CIRCLE_TURN && d.second() >= MIN_CIRCLE_TURN;
        if (!bothWays && Math.abs(timeAt[m - 1] - from) > MAX_CIRCLE_S) {
            // the second direction did not make a circle: walking on past the longest one-way circle
            while (m > 1 && Math.abs(timeAt[m - 1] - from) > MAX_CIRCLE_S) {
                m--;
            }
            most = mostAt[m - 1];
            walkedOn = true;
        }
        int back = m - 1;
        while (back > 0 && Math.abs(timeAt[m - 1] - timeAt[back - 1]) <= TURNING_S) {
            back--;
        }
        boolean turning = Math.abs(turnAt[m - 1] - turnAt[back]) >= Math.toRadians(TURNING_MIN_DEG);
        // walked once each way, the net turn comes back to nought: its whole turns are the second direction's
        if (!walkedOn && turning) {
            int next = dir > 0 ? prev + 1 : prev - 1; // the first extremum after the pause, if any
            long farSeq = next >= 0 && next < n ? es[next] : dir > 0 ? Long.MAX_VALUE : Long.MIN_VALUE;
            Hole hole = holes.largest(es[prev], farSeq, dir);
            double edge = hole == null ? Double.NaN : hole.beyondS();
            int ahead = next + dir * 2 * STRAIGHT_STEPS; // the same kind of extremum, STRAIGHT_STEPS steps on
            int behind = prev - dir * 2 * STRAIGHT_STEPS;
            boolean inRange = ahead >= 0 && ahead < n && behind >= 0 && behind < n;
            if (hole != null
                    && inRange
                    && noPause(t, next, ahead)
                    && Math.abs(t[next] - hole.beyondS()) < WALKING_AFTER_HOLE_S
                    && turnsOn(hx, hy, behind, prev, next, ahead)) {
                // the walk after the hole turns on as the circle did before it: the hole was inside the circle (an
                // EEPROM gap), and the lost mark lies at the pause after the rest of it (its turn so far carried on)
                TimeSpan rest = turnSpan(t, es, hx, hy, t[next], dir, holes, carried + Math.abs(turn));
                if (rest != null) {
                    return dir > 0 ? new TimeSpan(from, rest.toS()) : new TimeSpan(rest.fromS(), from);
                }
            }
            if (hole != null
                    && next >= 0
                    && next < n
                    && ahead >= 0
                    && ahead < n
                    && Math.abs(t[next] - hole.beyondS()) < WALKING_AFTER_HOLE_S
                    && noPause(t, next, ahead)
                    && Math.abs(Angles.shortestArc(Math.atan2(hy[next], hx[next]), Math.atan2(hy[ahead], hx[ahead])))
                            < STRAIGHT_STEPS * STRAIGHT_TURN) {
                // the hole runs into walking that goes straight, not round the circle: the next walk's start; the hole
                // holds the circle's end, the stand and that start, so the lost mark lies inside it and its middle is
                // the stand (the steps inferred there are placed at each bout's own side of it)
                edge = (hole.nearS() + hole.beyondS()) / 2;
            }
            // a bout that ends in a hole ends where the lost mark is, however little of its turn arrived
            if (!Double.isNaN(edge) || Math.abs(turn) + carried >= MIN_CIRCLE_TURN || bothWays) {
                edge = Double.isNaN(edge) ? t[prev] : edge;
                return dir > 0 ? new TimeSpan(from, edge) : new TimeSpan(edge, from);
            }
        }
        // whole turns walked: a turn of n circles shows a little less than n * 360 deg between its extrema
        double whole = Math.floor(((bothWays ? d.second() : most) + 2 * Math.PI - MIN_CIRCLE_TURN) / (2 * Math.PI));
        if (whole < 1) {
            return null;
        }
        // where the last of them was complete (less a little: the heading's per-extremum scatter)
        double target =
                Math.min(whole * 2 * Math.PI, bothWays ? d.second() : most) - Math.toRadians(WHOLE_TURN_SLACK_DEG);
        for (int j = 0; j < m; j++) {
            if (bothWays ? segAt[j] == 1 && segTurn[j] >= target : Math.abs(turnAt[j]) >= target) {
                return dir > 0 ? new TimeSpan(from, timeAt[j]) : new TimeSpan(timeAt[j], from);
            }
        }
        return null;
    }

    /** Whether the walk from extremum c to d turns the way it did from a to b, at least half as fast (a steady circle). */
    private static boolean turnsOn(double[] hx, double[] hy, int a, int b, int c, int d) {
        double before = Angles.shortestArc(Math.atan2(hy[a], hx[a]), Math.atan2(hy[b], hx[b]));
        double after = Angles.shortestArc(Math.atan2(hy[c], hx[c]), Math.atan2(hy[d], hx[d]));
        return Math.abs(before) >= STRAIGHT_STEPS * STRAIGHT_TURN && after / before >= 0.5;
    }

    /** Whether the extrema from index a to b (either order) follow each other within {@link #BOUT_GAP_S}. */
    private static boolean noPause(double[] t, int a, int b) {
        for (int i = Math.min(a, b); i < Math.max(a, b); i++) {
            if (t[i + 1] - t[i] > BOUT_GAP_S) {
                return false;
            }
        }
        return true;
    }

    /**
     * A turn back by this much is walking the other way round (a circle walked once each way), not the heading's
     * scatter (a few degrees) or the gait's yaw sway: a quarter turn.
     */
    static final double REVERSAL_TURN = Math.toRadians(90);

    /** The per-extremum heading scatter a whole turn's end allows for, deg. */
    static final double WHOLE_TURN_SLACK_DEG = 10.0;

    /** The end of a bout is the circle's when the heading turned at least {@link #TURNING_MIN_DEG} in its last this, s. */
    static final double TURNING_S = 3.0;

    static final double TURNING_MIN_DEG = 30.0;

    /** A hole of lost lines: the time of its near side and of the received line beyond it, s. */
    private record Hole(double nearS, double beyondS) {}

    /** Holes of lost lines in the received lineSeq, for the calibration walk's edges. */
    private record Holes(SessionLines lines, long[] seq, double rate) {
        /**
         * The largest hole (most lines lost) between the bout edge at lineSeq {@code edgeSeq} and
         * {@code farSeq}, in direction dir. The lost mark is most likely there; smaller holes in the pause are
         * the circle's or the stand's random losses. Null when no line was lost there.
         */
        Hole largest(long edgeSeq, long farSeq, int dir) {
            int i = java.util.Arrays.binarySearch(seq, edgeSeq);
            if (i < 0) {
                return null;
            }
            long most = 0;
            Hole at = null;
            for (int j = i; j + dir >= 0 && j + dir < seq.length; j += dir) {
                if (dir > 0 ? seq[j] >= farSeq : seq[j] <= farSeq) {
                    break;
                }
                long lost = Math.abs(seq[j + dir] - seq[j]) - 1;
                if (lost > most) {
                    most = lost;
                    at = new Hole(lines.tick(j) / rate, lines.tick(j + dir) / rate);
                }
            }
            return at;
        }
    }
}
