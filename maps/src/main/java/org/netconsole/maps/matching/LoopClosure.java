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
        return new LoopClosure(
                Double.NEGATIVE_INFINITY, steps.get(steps.size() - 1).timeS());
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
        int n = steps.size();
        double[] ts = new double[n];
        double[] e = new double[n];
        double[] no = new double[n];
        for (int i = 0; i < n; i++) {
            TrackPoint p = steps.get(i);
            ts[i] = p.timeS();
            e[i] = p.east();
            no[i] = p.north();
        }
        double[] oe = new double[n];
        double[] on = new double[n];
        compassRule(ts, e, no, MatchWeights.of(steps), n, start.east(), start.north(), oe, on);
        List<TrackPoint> out = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            TrackPoint p = steps.get(i);
            out.add(new TrackPoint(ts[i], oe[i], on[i], p.interpolated(), p.disturbed(), p.bridged()));
        }
        return out;
    }

    /**
     * The compass rule on the first {@code n} positions {@code (e, no)} at times {@code ts} of a walk
     * starting at {@code (startE, startN)}: the closed positions into {@code (outE, outN)}; returns what was
     * removed. The one
     * implementation, for lists ({@link #apply}) and for a dr-core trajectory's arrays
     * ({@link LoopClosureBuffer}, after every knob move: no allocation). Each step's share of the misclosure is
     * its length times {@code factor[i]} ({@link MatchWeights}: more for a step whose magnetic field was
     * disturbed, whose heading is the likelier culprit); all 1 is Bowditch's rule.
     */
    Gap compassRule(
            double[] ts,
            double[] e,
            double[] no,
            double[] factor,
            int n,
            double startE,
            double startN,
            double[] outE,
            double[] outN) {
        double ae = at(ts, e, n, startE, fromTimeS), an = at(ts, no, n, startN, fromTimeS);
        double be = at(ts, e, n, startE, toTimeS), bn = at(ts, no, n, startN, toTimeS);
        double me = be - ae, mn = bn - an;
        // path length of the span
        double total = 0;
        double pe = ae, pn = an;
        double plain = 0;
        int last = -1; // the step after the span, whose share reaches its end
        for (int i = 0; i < n; i++) {
            if (ts[i] > fromTimeS && ts[i] <= toTimeS) {
                double d = dist(pe - e[i], pn - no[i]);
                total += factor[i] * d;
                plain += d;
                pe = e[i];
                pn = no[i];
            } else if (ts[i] > toTimeS && last < 0) {
                last = i;
            }
        }
        double tail = dist(pe - be, pn - bn);
        total += (last < 0 ? 1 : factor[last]) * tail;
        plain += tail;
        pe = ae;
        pn = an;
        double walked = 0;
        for (int i = 0; i < n; i++) {
            double f;
            if (ts[i] <= fromTimeS) {
                f = 0;
            } else if (ts[i] > toTimeS) {
                f = 1;
            } else {
                walked += factor[i] * dist(pe - e[i], pn - no[i]);
                pe = e[i];
                pn = no[i];
                f = total > 0 ? Math.min(1, walked / total) : 1;
            }
            outE[i] = e[i] - f * me;
            outN[i] = no[i] - f * mn;
        }
        return new Gap(new LocalPoint(be, bn), new LocalPoint(me, mn), plain);
    }

    /** What {@link #compassRule} removed: the open end of the span, the misclosure, the span's path length. */
    record Gap(LocalPoint openEnd, LocalPoint misclosure, double spanM) {}

    /**
     * Euclidean length. Not Math.hypot: its care against overflow costs about 20 ns a call, three calls
     * a step, which would be most of the closure's time on a 25 000-step walk; step vectors of metres
     * cannot overflow a square.
     */
    static double dist(double dx, double dy) {
        return Math.sqrt(dx * dx + dy * dy);
    }

    /** {@link Trajectories#positionAt} on one coordinate's array. */
    private static double at(double[] ts, double[] v, int n, double start, double time) {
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
