package org.netconsole.maps.matching;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/**
 * "The subject was at the same place at {@code fromTimeS} and at {@code toTimeS}" (this walk ended
 * where it started): the misclosure, the gap between the two reconstructed positions, is removed by
 * the surveyor's compass rule (Bowditch): every position in the span moves back by the misclosure
 * times the fraction of the span's path length walked so far; positions after the span move by all
 * of it, positions before it not at all.
 *
 * <p>The knobs cannot express this: a similarity maps a loop that fails to close onto one that still
 * fails to close by the same fraction (rotation and scale about any point preserve the ratio), so
 * the closure is a correction applied after the knobs, recomputed after every knob change (O(n)).
 * The rule commutes with the knobs' similarity, so the order does not matter and control points can
 * be fitted on the closed trajectory. Distributing by distance fits dead-reckoning error, which
 * grows with the steps taken rather than with time (no distance accrues during a stop).
 */
public record LoopClosure(double fromTimeS, double toTimeS) {

    public LoopClosure {
        if (Double.isNaN(fromTimeS) || !Double.isFinite(toTimeS) || !(toTimeS > fromTimeS)) {
            throw new IllegalArgumentException("loop closure needs an end time after its start time");
        }
    }

    /**
     * The whole walk: from the start point (a {@code fromTimeS} of minus infinity means the start,
     * before the first step) to the last step.
     */
    public static LoopClosure wholeWalk(List<TrackPoint> steps) {
        if (steps.isEmpty()) {
            throw new IllegalArgumentException("loop closure needs a trajectory with steps");
        }
        return new LoopClosure(Double.NEGATIVE_INFINITY, steps.get(steps.size() - 1).timeS());
    }

    /** The reconstructed gap: position at the end minus position at the start of the span. */
    public LocalPoint misclosure(List<TrackPoint> steps, LocalPoint start) {
        LocalPoint a = Trajectories.positionAt(steps, start, fromTimeS);
        LocalPoint b = Trajectories.positionAt(steps, start, toTimeS);
        return new LocalPoint(b.east() - a.east(), b.north() - a.north());
    }

    /** Path length of the span, in metres. */
    public double spanLength(List<TrackPoint> steps, LocalPoint start) {
        double d = 0;
        LocalPoint prev = Trajectories.positionAt(steps, start, fromTimeS);
        for (TrackPoint p : steps) {
            if (p.timeS() > fromTimeS && p.timeS() <= toTimeS) {
                d += prev.distanceTo(p.position());
                prev = p.position();
            }
        }
        return d + prev.distanceTo(Trajectories.positionAt(steps, start, toTimeS));
    }

    /** The closed trajectory (same times and interpolated flags). */
    public List<TrackPoint> apply(List<TrackPoint> steps, LocalPoint start) {
        LocalPoint m = misclosure(steps, start);
        double total = spanLength(steps, start);
        List<TrackPoint> out = new ArrayList<>(steps.size());
        LocalPoint prev = Trajectories.positionAt(steps, start, fromTimeS);
        double walked = 0;
        for (TrackPoint p : steps) {
            double f;
            if (p.timeS() <= fromTimeS) {
                f = 0;
            } else if (p.timeS() > toTimeS) {
                f = 1;
            } else {
                walked += prev.distanceTo(p.position());
                prev = p.position();
                f = total > 0 ? Math.min(1, walked / total) : 1;
            }
            out.add(new TrackPoint(p.timeS(), p.east() - f * m.east(), p.north() - f * m.north(), p.interpolated()));
        }
        return out;
    }
}
