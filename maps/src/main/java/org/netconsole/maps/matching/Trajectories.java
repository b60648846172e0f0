package org.netconsole.maps.matching;

import java.util.List;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/** Position lookups on a reconstructed trajectory (step positions in time order after a start). */
public final class Trajectories {

    private Trajectories() {
    }

    /**
     * Where the trajectory puts the subject at time {@code t}: the start before the first step,
     * linear between steps, the last position after the last step.
     */
    public static LocalPoint positionAt(List<TrackPoint> steps, LocalPoint start, double t) {
        if (steps.isEmpty() || t <= steps.get(0).timeS()) {
            return steps.isEmpty() || t < steps.get(0).timeS() ? start : steps.get(0).position();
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
