package org.netconsole.maps.matching;

import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.LocalPoint;

/**
 * {@link LoopClosure#apply} on a dr-core {@link Trajectory}, into arrays this buffer keeps and reuses:
 * the GUI closes the walk again after every knob move (steps 3-6, then this: O(n), no allocation per
 * step once the arrays have grown), and {@code process --close-loop} writes the same closed walk. The
 * positions are those of {@code lc.apply(Trajectories.steps(t), Trajectories.start(t))} to rounding (the
 * same rule in the same order; distances by a plain square root instead of {@code Math.hypot}; tested).
 * Not thread-safe: one buffer per thread (the EDT, typically).
 */
public final class LoopClosureBuffer {
    private double[] east = new double[0];
    private double[] north = new double[0];
    private double[] heading = new double[0];
    private double[] length = new double[0];

    /**
     * "This walk ended where it started" for {@code t}: {@link LoopClosure#wholeWalk} without building
     * the list of track points.
     *
     * @throws IllegalArgumentException when {@code t} has no steps
     */
    public static LoopClosure wholeWalk(Trajectory t) {
        if (t.count() == 0) {
            throw new IllegalArgumentException("loop closure needs a trajectory with steps");
        }
        return new LoopClosure(Double.NEGATIVE_INFINITY, t.timeS()[t.count() - 1]);
    }

    /**
     * The closed walk. Its time and interpolated arrays are {@code t}'s own; its position, heading and
     * length arrays this buffer's, overwritten by the next call.
     */
    public ClosedWalk close(Trajectory t, LoopClosure lc) {
        int n = t.count();
        if (east.length < n) {
            east = new double[n];
            north = new double[n];
            heading = new double[n];
            length = new double[n];
        }
        double[] ts = t.timeS();
        double[] e = t.east();
        double[] no = t.north();
        double from = lc.fromTimeS();
        double to = lc.toTimeS();
        double ae = eastAt(t, from), an = northAt(t, from);
        double be = eastAt(t, to), bn = northAt(t, to);
        double me = be - ae, mn = bn - an;
        // path length of the span, as LoopClosure.spanLength
        double total = 0;
        double pe = ae, pn = an;
        for (int i = 0; i < n; i++) {
            if (ts[i] > from && ts[i] <= to) {
                total += dist(pe - e[i], pn - no[i]);
                pe = e[i];
                pn = no[i];
            }
        }
        total += dist(pe - be, pn - bn);
        // the compass rule, as LoopClosure.apply
        pe = ae;
        pn = an;
        double walked = 0;
        for (int i = 0; i < n; i++) {
            double f;
            if (ts[i] <= from) {
                f = 0;
            } else if (ts[i] > to) {
                f = 1;
            } else {
                walked += dist(pe - e[i], pn - no[i]);
                pe = e[i];
                pn = no[i];
                f = total > 0 ? Math.min(1, walked / total) : 1;
            }
            east[i] = e[i] - f * me;
            north[i] = no[i] - f * mn;
        }
        // step vectors of the closed walk
        double qe = t.startEast(), qn = t.startNorth();
        double dist = 0;
        for (int i = 0; i < n; i++) {
            double de = east[i] - qe, dn = north[i] - qn;
            length[i] = dist(de, dn);
            // a zero-length step keeps its dead-reckoning direction (atan2(0, 0) would say north)
            heading[i] = length[i] > 0 ? (Math.toDegrees(Math.atan2(de, dn)) + 360) % 360 : t.headingDeg()[i];
            dist += length[i];
            qe = east[i];
            qn = north[i];
        }
        Trajectory closed = new Trajectory(n, ts, east, north, heading, length, t.interpolated(), t.startEast(),
                t.startNorth(), dist);
        return new ClosedWalk(closed, new LocalPoint(be, bn), new LocalPoint(me, mn), total);
    }

    /**
     * Euclidean length. Not Math.hypot: its care against overflow costs about 20 ns a call, three calls
     * a step, which would be most of the closure's time on a 25 000-step walk; step vectors of metres
     * cannot overflow a square.
     */
    private static double dist(double dx, double dy) {
        return Math.sqrt(dx * dx + dy * dy);
    }

    // Trajectories.positionAt on the arrays: the start before the first step, linear between steps,
    // the last position after the last step
    private static double eastAt(Trajectory t, double time) {
        return at(t, time, t.east(), t.startEast());
    }

    private static double northAt(Trajectory t, double time) {
        return at(t, time, t.north(), t.startNorth());
    }

    private static double at(Trajectory t, double time, double[] v, double start) {
        int n = t.count();
        double[] ts = t.timeS();
        if (n == 0 || time <= ts[0]) {
            return n == 0 || time < ts[0] ? start : v[0];
        }
        int lo = 0, hi = n - 1;
        if (time >= ts[hi]) {
            return v[hi];
        }
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (ts[mid] <= time) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        double span = ts[hi] - ts[lo];
        double f = span <= 0 ? 1 : (time - ts[lo]) / span;
        return v[lo] + f * (v[hi] - v[lo]);
    }
}
