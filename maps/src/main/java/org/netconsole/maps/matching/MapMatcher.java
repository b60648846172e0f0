package org.netconsole.maps.matching;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.Similarity2D;
import org.netconsole.maps.TrackPoint;

/**
 * Automatic map matching: from control points (and optionally a loop closure) to knob values.
 * Pure, Swing-free and cheap (O(steps + points)); safe to call from any thread.
 *
 * <p>A control point placed before the first step (the start mark) fixes the start exactly; see
 * {@link #anchoredAtStartMark}. Points after magnetically disturbed steps weigh less in the fit
 * ({@link MatchWeights#pointWeight}); on a walk without disturbed steps every weight is 1.
 *
 * <p>Typical GUI use: take the trajectory as currently reconstructed (current knobs),
 * {@code Result r = MapMatcher.fit(trajectory, controlPoints, closureOrNull)}, then
 * {@code params = r.correction().applyTo(params)} (K, rotation and start set), re-run dead
 * reckoning, and, when loop closure is on, pass the re-run through {@link LoopClosure#apply}
 * (it commutes with the knobs, so applying it after every re-run is right). Undo = restore the
 * previous {@code TrajectoryParams}.
 */
public final class MapMatcher {

    /** Which knobs a fit may move. */
    public enum Mode {
        /** Translation only: the start moves (1 control point, or when K and heading are trusted). */
        START,
        /** Start and rotation, K kept (2+ points, for a calibrated K). */
        START_ROTATION,
        /** Start, rotation and K (2+ points). */
        START_ROTATION_K;

        /** One point moves the start only; two or more fit all three knobs. */
        public static Mode forPoints(int n) {
            return n <= 1 ? START : START_ROTATION_K;
        }
    }

    /** One control point after the fit: where the operator put it, where the fitted walk is then. */
    public record Residual(ControlPoint point, LocalPoint fitted) {
        public double errorM() {
            return point.position().distanceTo(fitted);
        }
    }

    /**
     * @param correction knob values to set
     * @param residuals per control point, on the corrected (and, with closure, closed) trajectory
     * @param rmsM RMS of the residuals; zero by construction with 1 point, or 2 points and 3 knobs
     * @param redundancy equations minus unknowns: residuals only test the fit when it is positive
     * @param closure the loop closure used, or null
     * @param misclosure the closure's gap after the correction (to be removed by the closure), or null
     */
    public record Result(
            KnobCorrection correction,
            Mode mode,
            List<Residual> residuals,
            double rmsM,
            int redundancy,
            LoopClosure closure,
            LocalPoint misclosure) {
        public Result {
            residuals = List.copyOf(residuals);
        }

        /** The corrected trajectory: knobs applied to the old one, then the loop closure if any. */
        public List<TrackPoint> apply(List<TrackPoint> steps, LocalPoint oldStart) {
            List<TrackPoint> moved = correction.apply(steps, oldStart);
            return closure == null ? moved : closure.apply(moved, correction.start());
        }
    }

    private MapMatcher() {}

    /** Fits a dr-core trajectory with {@link Mode#forPoints}; the start is the one it was computed from. */
    public static Result fit(Trajectory t, List<ControlPoint> points, LoopClosure closure) {
        return fit(Trajectories.steps(t), Trajectories.start(t), points, closure);
    }

    /** Fits with {@link Mode#forPoints}. */
    public static Result fit(List<TrackPoint> steps, LocalPoint start, List<ControlPoint> points, LoopClosure closure) {
        return fit(steps, start, points, closure, Mode.forPoints(points.size()));
    }

    /**
     * @param steps the trajectory as reconstructed with the current knobs, in time order
     * @param start the current start knob (position before the first step)
     * @param points control points (may be empty when {@code closure} is given)
     * @param closure loop closure to respect, or null
     * @throws IllegalArgumentException with nothing to fit, or when the control points fall on one
     *         reconstructed position so rotation and scale are undetermined
     */
    public static Result fit(
            List<TrackPoint> steps, LocalPoint start, List<ControlPoint> points, LoopClosure closure, Mode mode) {
        if (points.isEmpty() && closure == null) {
            throw new IllegalArgumentException("nothing to fit: add a control point or a loop closure");
        }
        if (mode != Mode.START && points.size() < 2) {
            throw new IllegalArgumentException("fitting rotation" + (mode == Mode.START_ROTATION_K ? " and K" : "")
                    + " needs at least 2 control points, got " + points.size());
        }
        // closure first: it commutes with the knobs' similarity, and control points should be
        // matched against the trajectory the operator will finally see
        List<TrackPoint> base = closure == null ? steps : closure.apply(steps, start);
        List<LocalPoint> from = new ArrayList<>();
        List<LocalPoint> to = new ArrayList<>();
        double[] factor = MatchWeights.of(base);
        double[] weight = new double[points.size()];
        for (int i = 0; i < points.size(); i++) {
            ControlPoint cp = points.get(i);
            from.add(Trajectories.positionAt(base, start, cp.timeS()));
            to.add(cp.position());
            weight[i] = MatchWeights.pointWeight(base, start, factor, cp.timeS());
        }
        KnobCorrection corr;
        int unknowns;
        if (points.isEmpty()) {
            corr = KnobCorrection.none(start);
            unknowns = 0;
        } else if (mode == Mode.START) {
            double de = 0, dn = 0, ws = 0;
            for (int i = 0; i < from.size(); i++) {
                de += weight[i] * (to.get(i).east() - from.get(i).east());
                dn += weight[i] * (to.get(i).north() - from.get(i).north());
                ws += weight[i];
            }
            corr = new KnobCorrection(start.east() + de / ws, start.north() + dn / ws, 1, 0);
            unknowns = 2;
        } else {
            boolean withK = mode == Mode.START_ROTATION_K;
            corr = anchoredAtStartMark(base, start, points, to, from, weight, withK);
            if (corr == null) {
                Similarity2D s;
                try {
                    s = Similarity2D.fit(from, to, weight, withK);
                } catch (IllegalArgumentException e) {
                    throw undetermined();
                }
                LocalPoint newStart = s.apply(start);
                corr = new KnobCorrection(newStart.east(), newStart.north(), s.scale(), -Math.toDegrees(s.angleRad()));
            }
            unknowns = withK ? 4 : 3;
        }
        List<Residual> res = new ArrayList<>();
        double ss = 0;
        for (int i = 0; i < points.size(); i++) {
            LocalPoint fitted = corr.apply(from.get(i), start);
            Residual r = new Residual(points.get(i), fitted);
            ss += r.errorM() * r.errorM();
            res.add(r);
        }
        LocalPoint mis = closure == null ? null : closure.misclosure(corr.apply(steps, start), corr.start());
        double rms = points.isEmpty() ? 0 : Math.sqrt(ss / points.size());
        return new Result(corr, mode, res, rms, 2 * points.size() - unknowns, closure, mis);
    }

    private static IllegalArgumentException undetermined() {
        return new IllegalArgumentException("the control points fall on one place of the reconstructed walk:"
                + " rotation and K are undetermined; use points at different places or fit the start only");
    }

    /**
     * Control points placed before the first step (the start mark, where the subject stood when the
     * session began) are where the reconstruction has no dead-reckoning error at all: it is the start
     * knob itself. They fix the start exactly (their mean), and rotation and K about it come from the
     * other points by least squares ({@link Similarity2D#fitAbout}: the scale is K's multiplier, its angle
     * the turn). A plain fit would instead move the start by a share of the later points' dead-reckoning error.
     * Returns null when no point lies before the first step (the plain Umeyama fit applies).
     */
    private static KnobCorrection anchoredAtStartMark(
            List<TrackPoint> steps,
            LocalPoint start,
            List<ControlPoint> points,
            List<LocalPoint> to,
            List<LocalPoint> from,
            double[] weight,
            boolean withK) {
        double firstStep =
                steps.isEmpty() ? Double.POSITIVE_INFINITY : steps.get(0).timeS();
        double se = 0, sn = 0;
        int anchors = 0;
        for (int i = 0; i < points.size(); i++) {
            if (points.get(i).timeS() < firstStep) {
                se += to.get(i).east();
                sn += to.get(i).north();
                anchors++;
            }
        }
        if (anchors == 0) {
            return null;
        }
        LocalPoint newStart = new LocalPoint(se / anchors, sn / anchors);
        List<LocalPoint> others = new ArrayList<>();
        List<LocalPoint> targets = new ArrayList<>();
        double[] w = new double[points.size()];
        for (int i = 0; i < points.size(); i++) {
            if (points.get(i).timeS() >= firstStep) {
                w[others.size()] = weight[i];
                others.add(from.get(i));
                targets.add(to.get(i));
            }
        }
        Similarity2D s;
        try {
            s = Similarity2D.fitAbout(start, newStart, others, targets, w, withK);
        } catch (IllegalArgumentException e) {
            throw undetermined();
        }
        return new KnobCorrection(newStart.east(), newStart.north(), s.scale(), -Math.toDegrees(s.angleRad()));
    }
}
