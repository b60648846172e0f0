package org.netconsole.app.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.testing.Measurements.Measurement;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.MapMatcher;
import org.netconsole.maps.matching.Trajectories;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.output.GroundTruth;

/**
 * The measurements behind docs/ACCURACY.md "Issue 12 section 4" on our simulator, a measurement command
 * (prints MEASURE lines, asserts nothing): {@code mvn -B -q -pl netconsole -am test -DskipTests
 * -Dmeasure=MagneticDisturbanceMeasure [-Dmeasure.args=<measurement>] [-Dmagdist.seeds=N] | grep MEASURE}.
 */
class MagneticDisturbanceMeasure {
    static final int SEEDS = Integer.getInteger("magdist.seeds", 10);

    final Path dir;

    MagneticDisturbanceMeasure(Path dir) {
        this.dir = dir;
    }

    @Measurement
    void detectionAndBridging() throws Exception {
        for (String name : new String[] {"building", "straight150"}) {
            ScenarioSpec spec = name.equals("building") ? ScenarioSpec.building() : ScenarioSpec.straight(150);
            int[] sum = new int[4];
            double[] tot = new double[4];
            for (long seed = 1; seed <= SEEDS; seed++) {
                SimulatedSteel s = SimulatedSteel.run(dir, spec, seed, LossProfile.FIELD, MagneticDisturbances.STRONG);
                Trajectory b = s.with(true);
                int[] d = s.detection(b);
                double hb = s.headingRms(b);
                double pb = s.pathRms(b);
                int bridged = b.bridgedCount();
                Trajectory k = s.with(false);
                double hk = s.headingRms(k);
                double pk = s.pathRms(k);
                for (int i = 0; i < 4; i++) {
                    sum[i] += d[i];
                }
                tot[0] += hk;
                tot[1] += hb;
                tot[2] += pk;
                tot[3] += pb;
                System.out.println(String.format(
                        Locale.ROOT,
                        "MEASURE sim %s seed %d: truly %d hits %d false %d missed %d;"
                                + " bridged %d; heading RMS %.2f -> %.2f deg; path RMS %.2f -> %.2f m",
                        name,
                        seed,
                        d[3],
                        d[0],
                        d[1],
                        d[2],
                        bridged,
                        hk,
                        hb,
                        pk,
                        pb));
            }
            System.out.println(String.format(
                    Locale.ROOT,
                    "MEASURE sim %s all %d seeds: truly %d hits %d false %d missed %d;"
                            + " mean heading RMS %.2f -> %.2f deg; mean path RMS %.2f -> %.2f m",
                    name,
                    SEEDS,
                    sum[3],
                    sum[0],
                    sum[1],
                    sum[2],
                    tot[0] / SEEDS,
                    tot[1] / SEEDS,
                    tot[2] / SEEDS,
                    tot[3] / SEEDS));
        }
    }

    @Measurement
    void falseAlarmsOnCleanWalks() throws Exception {
        record W(String name, ScenarioSpec spec, MagneticDisturbances m) {}
        for (W w : List.of(
                new W("track3", ScenarioSpec.track(3), MagneticDisturbances.NONE),
                new W("straight75", ScenarioSpec.straight(75), MagneticDisturbances.NONE),
                new W("lowerback", ScenarioSpec.lowerBack(), MagneticDisturbances.NONE),
                new W("building-none", ScenarioSpec.building(), MagneticDisturbances.NONE),
                new W("building-site-steel", ScenarioSpec.building(), MagneticDisturbances.SITE))) {
            for (LossProfile p : List.of(LossProfile.FIELD, LossProfile.HARSH)) {
                int steps = 0;
                int flagged = 0;
                int truly = 0;
                int bridged = 0;
                for (long seed = 1; seed <= SEEDS; seed++) {
                    SimulatedSteel s = SimulatedSteel.run(dir, w.spec(), seed, p, w.m());
                    Trajectory t = s.trajectory();
                    int[] d = s.detection(t);
                    steps += t.count();
                    flagged += t.disturbedCount();
                    bridged += t.bridgedCount();
                    truly += d[0];
                }
                System.out.println(String.format(
                        Locale.ROOT,
                        "MEASURE sim clean %s %s %d seeds: %d steps, %d flagged"
                                + " (%d of them truly disturbed), %d bridged",
                        w.name(),
                        p.name(),
                        SEEDS,
                        steps,
                        flagged,
                        truly,
                        bridged));
            }
        }
    }

    /** Track points of {@code t}, with its disturbance flags or (plain) without them. */
    static List<TrackPoint> points(Trajectory t, boolean flags) {
        List<TrackPoint> out = new ArrayList<>();
        for (TrackPoint p : Trajectories.steps(t)) {
            out.add(flags ? p : new TrackPoint(p.timeS(), p.east(), p.north(), p.interpolated()));
        }
        return out;
    }

    static double rms(List<TrackPoint> pts, GroundTruth truth) {
        double ss = 0;
        for (TrackPoint p : pts) {
            double[] q = truePos(truth, p.timeS());
            ss += Math.pow(p.east() - q[0], 2) + Math.pow(p.north() - q[1], 2);
        }
        return Math.sqrt(ss / pts.size());
    }

    static double[] truePos(GroundTruth truth, double t) {
        List<GroundTruth.PathPoint> path = truth.path();
        int i = (int) Math.round(t / truth.summary().pathIntervalS());
        GroundTruth.PathPoint p = path.get(Math.max(0, Math.min(path.size() - 1, i)));
        return new double[] {p.east(), p.north()};
    }

    @Measurement
    void fitAndClosureWithAndWithoutWeights() throws Exception {
        // the control-point fit on the building walk: start mark, half-way and end (true positions)
        double[] acc = new double[4];
        for (long seed = 1; seed <= SEEDS; seed++) {
            SimulatedSteel s = SimulatedSteel.run(
                    dir, ScenarioSpec.building(), seed, LossProfile.FIELD, MagneticDisturbances.STRONG);
            Trajectory t = s.trajectory();
            GroundTruth truth = s.sim().truth();
            double end = t.timeS()[t.count() - 1];
            List<ControlPoint> cps = new ArrayList<>();
            for (double at : new double[] {0, end / 2, end}) {
                double[] q = truePos(truth, at);
                cps.add(new ControlPoint("t" + at, at, new LocalPoint(q[0], q[1])));
            }
            LocalPoint start = Trajectories.start(t);
            String line = "";
            int j = 0;
            for (boolean flags : new boolean[] {false, true}) {
                List<TrackPoint> pts = points(t, flags);
                MapMatcher.Result r = MapMatcher.fit(pts, start, cps, null);
                double after = rms(r.apply(pts, start), truth);
                acc[j++] += after;
                acc[j++] += Math.abs(r.correction().rotationDeg());
                line += String.format(
                        Locale.ROOT,
                        " %s: K x%.4f rotation %+.2f deg residual %.2f m path RMS %.2f m;",
                        flags ? "weighted" : "plain",
                        r.correction().kMultiplier(),
                        r.correction().rotationDeg(),
                        r.rmsM(),
                        after);
            }
            System.out.println(String.format(
                    Locale.ROOT,
                    "MEASURE sim fit building seed %d (open walk %.2f m):%s",
                    seed,
                    rms(points(t, true), truth),
                    line));
        }
        System.out.println(String.format(
                Locale.ROOT,
                "MEASURE sim fit building %d seeds: mean path RMS after the fit"
                        + " plain %.2f m weighted %.2f m; mean |rotation| plain %.2f weighted %.2f deg",
                SEEDS,
                acc[0] / SEEDS,
                acc[2] / SEEDS,
                acc[1] / SEEDS,
                acc[3] / SEEDS));
        // loop closure on a rectangle walked back to its start with steel along it
        ScenarioSpec loop = SimulatedSteel.polyline(10, 20, 90, 20, 90, 35, 10, 35, 10, 20);
        double[] c = new double[3];
        for (long seed = 1; seed <= SEEDS; seed++) {
            SimulatedSteel s = SimulatedSteel.run(dir, loop, seed, LossProfile.FIELD, MagneticDisturbances.STRONG);
            Trajectory t = s.with(!Boolean.getBoolean("magdist.nobridge"));
            GroundTruth truth = s.sim().truth();
            LocalPoint start = Trajectories.start(t);
            double open = rms(points(t, true), truth);
            LoopClosure lc = LoopClosure.wholeWalk(points(t, true));
            double plain = rms(lc.apply(points(t, false), start), truth);
            double weighted = rms(lc.apply(points(t, true), start), truth);
            c[0] += open;
            c[1] += plain;
            c[2] += weighted;
            System.out.println(String.format(
                    Locale.ROOT,
                    "MEASURE sim closure rectangle seed %d: %d disturbed (%d bridged);"
                            + " path RMS open %.2f m, closed plain %.2f m, closed weighted %.2f m",
                    seed,
                    t.disturbedCount(),
                    t.bridgedCount(),
                    open,
                    plain,
                    weighted));
        }
        System.out.println(String.format(
                Locale.ROOT,
                "MEASURE sim closure rectangle %d seeds: mean path RMS open %.2f m,"
                        + " closed plain %.2f m, closed weighted %.2f m",
                SEEDS,
                c[0] / SEEDS,
                c[1] / SEEDS,
                c[2] / SEEDS));
    }
}
