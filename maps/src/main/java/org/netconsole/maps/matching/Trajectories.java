package org.netconsole.maps.matching;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/** Position lookups on a reconstructed trajectory (step positions in time order after a start). */
public final class Trajectories {

    private Trajectories() {}

    /** The steps of a dead-reckoning trajectory (dr-core) as track points, one per step. */
    public static List<TrackPoint> steps(Trajectory t) {
        List<TrackPoint> out = new ArrayList<>(t.count());
        for (int i = 0; i < t.count(); i++) {
            out.add(new TrackPoint(
                    t.timeS()[i], t.east()[i], t.north()[i], t.interpolated()[i], t.disturbed()[i], t.bridged()[i]));
        }
        return out;
    }

    /** The start knob a dead-reckoning trajectory was computed with. */
    public static LocalPoint start(Trajectory t) {
        return new LocalPoint(t.startEast(), t.startNorth());
    }

    /**
     * The trajectory as exports want it: the start at t = 0 (the subject stood there until the first
     * step), then every step. No start point is added if the first step is at t = 0.
     */
    public static List<TrackPoint> withStart(Trajectory t) {
        List<TrackPoint> out = new ArrayList<>(t.count() + 1);
        if (t.count() == 0 || t.timeS()[0] > 0) {
            out.add(new TrackPoint(0, t.startEast(), t.startNorth(), false));
        }
        out.addAll(steps(t));
        return out;
    }

    /**
     * Where the trajectory puts the subject at time {@code t}: the start before the first step,
     * linear between steps, the last position after the last step.
     */
    public static LocalPoint positionAt(List<TrackPoint> steps, LocalPoint start, double t) {
        if (steps.isEmpty() || t <= steps.get(0).timeS()) {
            return steps.isEmpty() || t < steps.get(0).timeS()
                    ? start
                    : steps.get(0).position();
        }
        int lo = 0, hi = steps.size() - 1;
        if (t >= steps.get(hi).timeS()) {
            return steps.get(hi).position();
        }
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (steps.get(mid).timeS() <= t) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        TrackPoint a = steps.get(lo), b = steps.get(hi);
        double span = b.timeS() - a.timeS();
        double f = span <= 0 ? 1 : (t - a.timeS()) / span;
        return new LocalPoint(a.east() + f * (b.east() - a.east()), a.north() + f * (b.north() - a.north()));
    }

    /** Path RMS error: at every step's time, distance to the truth's position at that time. */
    public static double pathRms(List<TrackPoint> estimate, List<TrackPoint> truth, LocalPoint truthStart) {
        if (estimate.isEmpty()) {
            return 0;
        }
        double ss = 0;
        for (TrackPoint p : estimate) {
            ss += Math.pow(p.position().distanceTo(positionAt(truth, truthStart, p.timeS())), 2);
        }
        return Math.sqrt(ss / estimate.size());
    }
}
