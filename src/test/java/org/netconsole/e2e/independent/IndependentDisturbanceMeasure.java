package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.testing.Measurements.Measurement;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.MapMatcher;

/**
 * The measurements behind docs/ACCURACY.md "Issue 12 section 4" on the independent generator's building loop
 * (prints MEASURE lines; a measurement command, asserts nothing): {@code mvn -B -q -pl e2e -am test -DskipTests
 * -Dmeasure=IndependentDisturbanceMeasure}. The fit and closure run the maps
 * module's matcher on process's CSV, with its disturbance flags (weighted) and without them (plain).
 */
class IndependentDisturbanceMeasure {
    static final int SEEDS = Integer.getInteger("magdist.seeds", 10);

    final Path dir;

    IndependentDisturbanceMeasure(Path dir) {
        this.dir = dir;
    }

    static List<TrackPoint> points(List<Operator.Row> rows, boolean flags) {
        List<TrackPoint> out = new ArrayList<>();
        for (Operator.Row r : rows) {
            out.add(new TrackPoint(
                    r.t(), r.east(), r.north(), r.interpolated(), flags && r.disturbed(), flags && r.bridged()));
        }
        return out;
    }

    static double rms(FieldWalk w, List<TrackPoint> pts) {
        double ss = 0;
        for (TrackPoint p : pts) {
            double[] q = w.positionAt(p.timeS());
            ss += Math.pow(p.east() - q[0], 2) + Math.pow(p.north() - q[1], 2);
        }
        return Math.sqrt(ss / pts.size());
    }

    @Measurement
    void buildingLoopWithSteel() throws Exception {
        double[] kr = new double[2];
        double[] sum = new double[10];
        int[] det = new int[4];
        LocalPoint start = new LocalPoint(Trials.START_E, Trials.START_N);
        for (long seed = 1; seed <= SEEDS; seed++) {
            Trials.Trial t = Trials.buildingTrial(Subject.waistNormal(), Network.Config.field(), seed, true);
            FieldWalk w = t.sessions().get(0).walk();
            List<Operator.Row> bridged = IndependentDisturbanceTest.process(t, dir, kr);
            List<Operator.Row> kept = IndependentDisturbanceTest.process(t, dir, kr, "--no-bridge");
            int[] d = IndependentDisturbanceTest.detection(w, bridged);
            for (int i = 0; i < 4; i++) {
                det[i] += d[i];
            }
            double hk = IndependentDisturbanceTest.headingRms(w, kept);
            double hb = IndependentDisturbanceTest.headingRms(w, bridged);
            double pk = rms(w, points(kept, false));
            double pb = rms(w, points(bridged, false));
            long nb = bridged.stream().filter(Operator.Row::bridged).count();
            // loop closure (the loop ends on its start) and a fit to three corners, plain and weighted
            LoopClosure lc = LoopClosure.wholeWalk(points(bridged, true));
            double cPlain = rms(w, lc.apply(points(bridged, false), start));
            double cWeighted = rms(w, lc.apply(points(bridged, true), start));
            List<ControlPoint> cps = new ArrayList<>();
            double circle = 2 * Math.PI * Trials.CIRCLE_R;
            cps.add(new ControlPoint("start", 0, start));
            for (double s :
                    new double[] {circle + 29 + 2 * Math.PI + 12 + Math.PI, circle + Trials.BUILDING_DOOR_S + 6}) {
                double time = Trials.timeAt(w, s);
                double[] q = w.positionAt(time);
                cps.add(new ControlPoint("corner", time, new LocalPoint(q[0], q[1])));
            }
            MapMatcher.Result fPlain = MapMatcher.fit(points(bridged, false), start, cps, null);
            MapMatcher.Result fWeighted = MapMatcher.fit(points(bridged, true), start, cps, null);
            double fpRms = rms(w, fPlain.apply(points(bridged, false), start));
            double fwRms = rms(w, fWeighted.apply(points(bridged, true), start));
            double[] v = {
                hk,
                hb,
                pk,
                pb,
                cPlain,
                cWeighted,
                fpRms,
                fwRms,
                Math.abs(fPlain.correction().rotationDeg()),
                Math.abs(fWeighted.correction().rotationDeg())
            };
            for (int i = 0; i < v.length; i++) {
                sum[i] += v[i];
            }
            System.out.println(String.format(
                    Locale.ROOT,
                    "MEASURE independent building-steel seed %d: truly %d hits %d"
                            + " false %d missed %d; bridged %d; heading RMS %.2f -> %.2f deg; path RMS %.2f -> %.2f m;"
                            + " closed plain %.2f weighted %.2f m; fit plain %.2f (rot %+.2f) weighted %.2f m (rot %+.2f)",
                    seed,
                    d[3],
                    d[0],
                    d[1],
                    d[2],
                    nb,
                    hk,
                    hb,
                    pk,
                    pb,
                    cPlain,
                    cWeighted,
                    fpRms,
                    fPlain.correction().rotationDeg(),
                    fwRms,
                    fWeighted.correction().rotationDeg()));
        }
        System.out.println(String.format(
                Locale.ROOT,
                "MEASURE independent building-steel %d seeds: truly %d hits %d false %d"
                        + " missed %d; mean heading RMS %.2f -> %.2f deg; mean path RMS %.2f -> %.2f m; closed plain %.2f"
                        + " weighted %.2f m; fit plain %.2f weighted %.2f m (mean |rotation| %.2f / %.2f deg)",
                SEEDS,
                det[3],
                det[0],
                det[1],
                det[2],
                sum[0] / SEEDS,
                sum[1] / SEEDS,
                sum[2] / SEEDS,
                sum[3] / SEEDS,
                sum[4] / SEEDS,
                sum[5] / SEEDS,
                sum[6] / SEEDS,
                sum[7] / SEEDS,
                sum[8] / SEEDS,
                sum[9] / SEEDS));
    }

    @Measurement
    void cleanBuildingLoop() throws Exception {
        double[] kr = new double[2];
        int flagged = 0;
        int steps = 0;
        int explained = 0;
        for (long seed = 1; seed <= SEEDS; seed++) {
            Trials.Trial t = Trials.buildingTrial(Subject.waistNormal(), Network.Config.field(), seed, false);
            List<Operator.Row> rows = IndependentDisturbanceTest.process(t, dir, kr);
            List<Double> corrupted = IndependentDisturbanceTest.corruptedLineTimes(t);
            steps += rows.size();
            for (Operator.Row r : rows) {
                if (r.disturbed()) {
                    flagged++;
                    explained += corrupted.stream().anyMatch(c -> Math.abs(c - r.t()) < 1.5) ? 1 : 0;
                }
            }
        }
        System.out.println(String.format(
                Locale.ROOT,
                "MEASURE independent building-clean %d seeds: %d steps, %d flagged,"
                        + " %d of them next to a line corrupted in EEPROM",
                SEEDS,
                steps,
                flagged,
                explained));
    }
}
