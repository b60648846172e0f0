package org.netconsole.app.accuracy;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.sim.output.GroundTruth;

/**
 * The paper's figures for one reconstruction against the simulator's ground truth.
 *
 * @param trueSteps        heel strikes in the truth
 * @param steps            steps reconstructed (received + interpolated)
 * @param trueDistanceM    walked distance, calibration walk included (the trajectory includes it too)
 * @param distanceM        reconstructed distance
 * @param distanceErrPct   (distance - true) / true, %
 * @param headingMedianDeg median |heading - true direction of travel| over received steps outside the
 *                         calibration walk
 * @param endErrPct        |end - true end| / true distance, %
 * @param pathRmsPct       RMS over steps of |position(t) - true position(t)| / true distance, %
 * @param lossPct          share of lines lost, %
 * @param chordHeadingMedianDeg median |heading - direction of the true displacement since the previous step's time|
 *                         over received steps outside the calibration walk (the heading that, with the step's
 *                         length, moves the reconstruction from one step's time to the next: in a tight turn the
 *                         true step spanning the step's time points half a step further round)
 */
public record AccuracyMetrics(
        int trueSteps,
        int steps,
        double trueDistanceM,
        double distanceM,
        double distanceErrPct,
        double headingMedianDeg,
        double endErrPct,
        double pathRmsPct,
        double lossPct,
        double chordHeadingMedianDeg) {

    public static AccuracyMetrics of(Trajectory t, GroundTruth truth, double lossShare) {
        return of(t, truth, lossShare, Double.POSITIVE_INFINITY);
    }

    /**
     * As {@link #of(Trajectory, GroundTruth, double)} for the walk up to {@code untilS} only: when the NetMotes'
     * EEPROMs fill up (a long session), the lines written after that never reach the relay, and what is
     * measured is the reconstruction of what did. Distance, steps and the end point are the truth's at
     * {@code untilS}.
     */
    public static AccuracyMetrics of(Trajectory t, GroundTruth truth, double lossShare, double untilS) {
        List<GroundTruth.StepTruth> ts = truth.steps();
        double trueDist = truth.totalDistanceM();
        int trueSteps = truth.stepCount();
        if (untilS < ts.get(ts.size() - 1).tEndS()) {
            trueDist = 0;
            trueSteps = 0;
            for (GroundTruth.StepTruth st : ts) {
                if (st.tEndS() <= untilS) {
                    trueDist += st.lengthM();
                    trueSteps++;
                }
            }
        }
        double calFrom =
                truth.calibration().present() ? truth.calibration().startTick() / truth.sampleRateHz() : Double.NaN;
        double calTo =
                truth.calibration().present() ? truth.calibration().endTick() / truth.sampleRateHz() : Double.NaN;
        double[] herr = new double[t.count()];
        int nh = 0;
        double sq = 0;
        int j = 0;
        for (int i = 0; i < t.count(); i++) {
            double time = t.timeS()[i];
            double[] p = positionAt(truth.path(), time);
            double de = t.east()[i] - p[0];
            double dn = t.north()[i] - p[1];
            sq += de * de + dn * dn;
            if (t.interpolated()[i] || (time >= calFrom && time <= calTo)) {
                continue;
            }
            while (j < ts.size() - 1 && ts.get(j).tEndS() < time) {
                j++;
            }
            GroundTruth.StepTruth st = ts.get(j);
            if (time >= st.tStartS() && time <= st.tEndS() && !st.calibration()) {
                herr[nh++] = Math.abs(Math.toDegrees(
                        Angles.shortestArc(Math.toRadians(st.headingDeg()), Math.toRadians(t.headingDeg()[i]))));
            }
        }
        double median = median(herr, nh);
        List<ChordStep> chordSteps = chordSteps(t, truth);
        double[] cerr = new double[chordSteps.size()];
        int nc = 0;
        for (ChordStep c : chordSteps) {
            cerr[nc++] = Math.abs(c.errorDeg());
        }
        double chord = median(cerr, nc);
        double[] end = positionAt(truth.path(), untilS);
        double endErr = Math.hypot(t.endEast() - end[0], t.endNorth() - end[1]);
        double rms = t.count() == 0 ? Double.NaN : Math.sqrt(sq / t.count());
        return new AccuracyMetrics(
                trueSteps,
                t.count(),
                trueDist,
                t.distanceM(),
                100 * (t.distanceM() - trueDist) / trueDist,
                median,
                100 * endErr / trueDist,
                100 * rms / trueDist,
                100 * lossShare,
                chord);
    }

    /**
     * A received step outside the calibration walk whose true displacement since the previous step's time is long
     * enough to have a direction: its slot, that direction (radians) and the step's heading less it (degrees).
     */
    record ChordStep(int index, double dirRad, double errorDeg) {}

    /** The steps the chord heading is measured on (standing and too-short steps left out), in order. */
    static List<ChordStep> chordSteps(Trajectory t, GroundTruth truth) {
        double calFrom =
                truth.calibration().present() ? truth.calibration().startTick() / truth.sampleRateHz() : Double.NaN;
        double calTo =
                truth.calibration().present() ? truth.calibration().endTick() / truth.sampleRateHz() : Double.NaN;
        List<ChordStep> out = new ArrayList<>();
        for (int i = 1; i < t.count(); i++) {
            double t0 = t.timeS()[i - 1];
            double t1 = t.timeS()[i];
            if (t.interpolated()[i] || (t1 >= calFrom && t0 <= calTo)) {
                continue;
            }
            double[] a = positionAt(truth.path(), t0);
            double[] b = positionAt(truth.path(), t1);
            if (Math.hypot(b[0] - a[0], b[1] - a[1]) < 0.2) {
                continue; // standing, or a step too short to have a direction
            }
            double dir = Math.atan2(b[0] - a[0], b[1] - a[1]);
            out.add(new ChordStep(i, dir, Math.toDegrees(Angles.shortestArc(dir, Math.toRadians(t.headingDeg()[i])))));
        }
        return out;
    }

    private static double median(double[] v, int n) {
        return Medians.ofFirst(v, n);
    }

    /** The true {east, north} of a simulated walk at time t. */
    public static double[] truePosition(GroundTruth truth, double t) {
        return positionAt(truth.path(), t);
    }

    /** The true position at time t, linear between the truth path's samples. */
    static double[] positionAt(List<GroundTruth.PathPoint> path, double t) {
        int lo = 0;
        int hi = path.size() - 1;
        if (t <= path.get(0).t()) {
            return new double[] {path.get(0).east(), path.get(0).north()};
        }
        if (t >= path.get(hi).t()) {
            return new double[] {path.get(hi).east(), path.get(hi).north()};
        }
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (path.get(mid).t() <= t) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        GroundTruth.PathPoint a = path.get(lo);
        GroundTruth.PathPoint b = path.get(hi);
        double f = (t - a.t()) / (b.t() - a.t());
        return new double[] {a.east() + f * (b.east() - a.east()), a.north() + f * (b.north() - a.north())};
    }
}
