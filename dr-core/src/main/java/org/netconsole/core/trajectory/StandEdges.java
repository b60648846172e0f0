package org.netconsole.core.trajectory;

import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.step.Extremum;

/**
 * The stands beside holes of lost lines ({@link Gaps}): the evidence that a subject stood at a hole's edge (small
 * swings in a row), where a stand began, and how much fewer noise extrema a stand writes next to a bout's edge.
 */
final class StandEdges {
    /** The window next to a bout's edge where a stand's lines thin out (the body settling, the weight shift): 1.5 s. */
    static final int EDGE_TICKS = 45;

    private final SessionLines session;
    private final double standingWander;

    StandEdges(SessionLines session, double standingWander) {
        this.session = session;
        this.standingWander = standingWander;
    }

    /**
     * Lines a stand of s ticks in a hole writes: rs a tick less the bout edges' deficit {@code d} ({@link
     * #edgeDeficit}) for the share of each edge's window (after an end, before a start) inside the stand.
     */
    static double standLines(int side, double s, double tb, double ta, double e0, double e1, double rs, double d) {
        double endShare;
        double startShare;
        if (side > 0) { // the stand [tb, tb + s], the walk after it
            startShare = Math.min(1, s / EDGE_TICKS);
            endShare = Double.isNaN(e0) ? 0 : overlap(e0, e0 + EDGE_TICKS, tb, tb + s) / EDGE_TICKS;
        } else if (side < 0) { // the walk, then the stand [ta - s, ta]
            endShare = Math.min(1, s / EDGE_TICKS);
            startShare = Double.isNaN(e1) ? 0 : overlap(e1 - EDGE_TICKS, e1, ta - s, ta) / EDGE_TICKS;
        } else { // walking on both sides: a stop inside holds an end and a start
            endShare = Math.min(1, s / (2.0 * EDGE_TICKS));
            startShare = endShare;
        }
        return Math.max(0, rs * s - d * endShare - d * startShare);
    }

    private static double overlap(double a0, double a1, double b0, double b1) {
        return Math.max(0, Math.min(a1, b1) - Math.max(a0, b0));
    }

    private double deficit = Double.NaN;

    /**
     * Lines a stand writes fewer than the standing rate says over the {@link #EDGE_TICKS} after a bout's last walking
     * extremum (the body settles: a slow swing of 10-20 mg, few sign changes) and before a bout's first (the weight
     * shift before gait starts), as the median over the session's received bout edges with at least twice that
     * window of stand beside them; 0 where none was received. Measured, not assumed: how much the edges thin
     * the noise extrema depends on the sensor's noise and the subject. lineSeq counts lost lines too, so a window
     * needs only its two ends received.
     */
    double edgeDeficit(WalkingTest walking, double rs) {
        if (Double.isNaN(deficit)) {
            int[] t = walking.ticks();
            int n = session.size();
            double[] ends = new double[2 * t.length];
            double[] starts = new double[t.length];
            int ne = 0;
            int ns = 0;
            for (int k = 0; k < t.length && n > 0 && rs > 0; k++) {
                double prevT = k > 0 ? t[k - 1] : session.tick(0);
                double nextT = k + 1 < t.length ? t[k + 1] : session.tick(n - 1);
                if (t[k] - prevT > 2 * EDGE_TICKS) {
                    double c = linesWritten(t[k] - EDGE_TICKS, t[k], rs);
                    if (!Double.isNaN(c)) {
                        starts[ns++] = c;
                    }
                }
                double settled = nextT - t[k] > 2 * EDGE_TICKS ? settleAfter(t[k]) : Double.NaN;
                if (!Double.isNaN(settled)) {
                    double c = linesWritten(settled, settled + EDGE_TICKS, rs);
                    if (!Double.isNaN(c)) {
                        ends[ne++] = c;
                    }
                }
            }
            // both kinds of edge pooled: a K walk has one or two of each received, and they thin alike
            System.arraycopy(starts, 0, ends, ne, ns);
            double most = Double.isNaN(rs) ? 0 : rs * EDGE_TICKS;
            deficit = ne + ns > 0 ? Math.max(0, Math.min(most, Medians.ofFirst(ends, ne + ns))) : 0;
        }
        return deficit;
    }

    /** rs times the window [t0, t1] less the lines written in it; NaN unless received lines lie within 3 ticks of both ends. */
    private double linesWritten(double t0, double t1, double rs) {
        int i = firstAtOrAfter(t0);
        int j = firstAtOrAfter(t1 + 1) - 1;
        if (i >= session.size() || j < i || session.tick(i) - t0 > 3 || t1 - session.tick(j) > 3) {
            return Double.NaN;
        }
        long[] seq = session.seq();
        return rs * (session.tick(j) - session.tick(i)) - (seq[j] - seq[i]);
    }

    /** Index of the first received line at or after tick t (size() if none). */
    private int firstAtOrAfter(double t) {
        int lo = 0;
        int hi = session.size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (session.tick(mid) < t) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** Sample lines in a row that show a subject standing: two swings of the noise, not a wiggle inside a step. */
    private static final int STANDING_RUN = 3;

    /**
     * Evidence of standing at received line i, looking away from a hole (dir): its {@link #STANDING_RUN} nearest
     * sample lines that way swing less than the standing wander from one to the next. Walking lines swing by a step's
     * size; a double peak inside a step is one or two small swings, then the step's extremum. The run's far line, or
     * -1 without that evidence.
     */
    int standsAt(int i, int dir) {
        int c = 0;
        double prev = 0;
        for (int q = i; q >= 0 && q < session.size(); q += dir) {
            char k = session.kind(q);
            if (k == 'R') {
                return -1;
            }
            if (k != 'M' && k != 'm') {
                continue;
            }
            double az = session.channel(q, 2);
            if (c > 0 && Math.abs(az - prev) * Extremum.MS2_PER_MG >= standingWander) {
                return -1;
            }
            prev = az;
            if (++c == STANDING_RUN) {
                return q;
            }
        }
        return -1;
    }

    /**
     * Where a stand began, from its received line i looking back (earlier): the first line of its run of small swings
     * ({@link #standsAt}), NaN without that evidence. A bout's last extremum is no sure mark of it: the closing step's
     * small pair is often read as an orphan.
     */
    double settleStart(int i) {
        return i < 0 || standsAt(i, -1) < 0 ? Double.NaN : runBack(i);
    }

    /** The tick of the earliest line of the run of small swings that ends at line i. */
    private double runBack(int i) {
        int start = i;
        double prev = Double.NaN;
        for (int q = i; q >= 0; q--) {
            char k = session.kind(q);
            if (k == 'R') {
                break;
            }
            if (k != 'M' && k != 'm') {
                continue;
            }
            double az = session.channel(q, 2);
            if (!Double.isNaN(prev) && Math.abs(az - prev) * Extremum.MS2_PER_MG >= standingWander) {
                break;
            }
            prev = az;
            start = q;
        }
        return session.tick(start);
    }

    /** Where the stand after a bout's last walking extremum at tick t begins: its first standing run within the window. */
    private double settleAfter(int t) {
        for (int q = firstAtOrAfter(t); q < session.size() && session.tick(q) <= t + EDGE_TICKS; q++) {
            char k = session.kind(q);
            if ((k == 'M' || k == 'm') && standsAt(q, +1) >= 0) {
                return runBack(q); // an orphan of the closing step's small pair lies inside the run
            }
        }
        return Double.NaN;
    }

    /** The bout edge beside the stand a hole cuts into: the walking extremum beyond its run of standing lines (NaN: none). */
    double standEdge(int i, int dir, WalkingTest walking) {
        int far = i < 0 ? -1 : standsAt(i, dir);
        return far < 0 ? Double.NaN : walking.nearest(session.tick(far) + dir, dir);
    }
}
