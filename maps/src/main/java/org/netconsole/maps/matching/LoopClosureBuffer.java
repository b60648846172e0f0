package org.netconsole.maps.matching;

import org.netconsole.core.trajectory.Trajectory;

/**
 * {@link LoopClosure#apply} on a dr-core {@link Trajectory}, into arrays this buffer keeps and reuses:
 * the GUI closes the walk again after every knob move (steps 3-6, then this: O(n), no allocation per
 * step once the arrays have grown), and {@code process --close-loop} writes the same closed walk. The
 * positions are those of {@code lc.apply(Trajectories.steps(t), Trajectories.start(t))}: both run
 * {@link LoopClosure#compassRule}.
 * Not thread-safe: one buffer per thread (the EDT, typically).
 */
public final class LoopClosureBuffer {
    private double[] east = new double[0];
    private double[] north = new double[0];
    private double[] heading = new double[0];
    private double[] length = new double[0];
    private double[] factor = new double[0];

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
        factor = MatchWeights.of(t, factor);
        LoopClosure.Gap gap =
                lc.compassRule(t.timeS(), t.east(), t.north(), factor, n, t.startEast(), t.startNorth(), east, north);
        // step vectors of the closed walk
        double qe = t.startEast(), qn = t.startNorth();
        double dist = 0;
        for (int i = 0; i < n; i++) {
            double de = east[i] - qe, dn = north[i] - qn;
            length[i] = LoopClosure.dist(de, dn);
            // a zero-length step keeps its dead-reckoning direction (atan2(0, 0) would say north)
            heading[i] = length[i] > 0 ? (Math.toDegrees(Math.atan2(de, dn)) + 360) % 360 : t.headingDeg()[i];
            dist += length[i];
            qe = east[i];
            qn = north[i];
        }
        Trajectory closed = new Trajectory(
                n,
                t.timeS(),
                east,
                north,
                heading,
                length,
                t.interpolated(),
                t.startEast(),
                t.startNorth(),
                dist,
                t.disturbed(),
                t.bridged());
        return new ClosedWalk(closed, gap.openEnd(), gap.misclosure(), gap.spanM());
    }
}
