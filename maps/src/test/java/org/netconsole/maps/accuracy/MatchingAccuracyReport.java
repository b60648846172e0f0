package org.netconsole.maps.accuracy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.dr.CalibrationChoice;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.testing.Measurements.Measurement;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.MapLibrary;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.LoopClosureTest;
import org.netconsole.maps.matching.MapMatcher;
import org.netconsole.maps.matching.MapMatcherTest;
import org.netconsole.maps.matching.SyntheticWalk;
import org.netconsole.maps.matching.Trajectories;
import org.netconsole.maps.matching.WalkableMask;
import org.netconsole.maps.matching.WallParticleFilter;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.site.Vec2;

/**
 * The map-matching figures of docs/ACCURACY.md on simulator output, a measurement command (not a test: the
 * targets are asserted by the matching tests): {@code mvn -B -q -pl maps -am test -DskipTests
 * -Dmeasure=MatchingAccuracyReport}; the table goes to stdout and maps/target/matching-accuracy.md.
 */
class MatchingAccuracyReport {
    static final long[] SEEDS = java.util.stream.LongStream.rangeClosed(1, 20).toArray();
    static final LossProfile PROFILE = LossProfile.FIELD;
    /** An outdoor free walk of about 480 m inside the test area. */
    static final List<Vec2> ROUTE = List.of(
            new Vec2(10, 20),
            new Vec2(120, 20),
            new Vec2(120, 35),
            new Vec2(20, 35),
            new Vec2(20, 5),
            new Vec2(110, 5));

    final StringBuilder out = new StringBuilder();

    void row(String fmt, Object... args) {
        out.append(String.format(Locale.ROOT, fmt, args)).append('\n');
    }

    @Measurement
    void report() throws Exception {
        synthetic();
        double[] spread = {1 / 3.0, 2 / 3.0, 1.0};
        double[] fromStart = {0.0, 0.5, 1.0};
        knobFit("test-area free walk, control points at 1/3, 2/3 and the end", ScenarioSpec.polyline(ROUTE), spread);
        knobFit("stadium 1 lap, control points at 1/3, 2/3 and the end", ScenarioSpec.track(1), spread);
        knobFit(
                "test-area free walk, control points at the start, half-way and the end",
                ScenarioSpec.polyline(ROUTE),
                fromStart);
        knobFit("stadium 1 lap, control points at the start, half-way and the end", ScenarioSpec.track(1), fromStart);
        // the session's own start (where the subject stood before the calibration circle) is a control point an
        // operator always has: the start mark
        knobFit(
                "test-area free walk, control points at the session start, half-way and the end",
                ScenarioSpec.polyline(ROUTE),
                fromStart,
                true);
        knobFit(
                "stadium 1 lap, control points at the session start, half-way and the end",
                ScenarioSpec.track(1),
                fromStart,
                true);
        loopClosure();
        walls();
        Path file = Path.of(System.getProperty("measure.dir", "target"), "matching-accuracy.md");
        Files.writeString(file, out);
        System.out.println(out);
    }

    /** The unit tests' synthetic walks (MapMatcherTest, LoopClosureTest), 20 seeds, as numbers. */
    void synthetic() {
        SyntheticWalk w = SyntheticWalk.along(MapMatcherTest.ROUTE, 0.7, 0.55);
        List<TrackPoint> truth = w.truth();
        List<Double> se = new ArrayList<>(), ke = new ArrayList<>(), re = new ArrayList<>();
        for (int seed = 0; seed < 20; seed++) {
            List<TrackPoint> rec =
                    w.reconstruct(new LocalPoint(3, 4), 1.10, 8.0, 0.04, 2.0, 0, 0, new java.util.Random(seed));
            List<ControlPoint> cps = new ArrayList<>();
            for (double f : new double[] {0.25, 0.6, 1.0}) {
                double t = f * w.durationS();
                cps.add(new ControlPoint("", t, Trajectories.positionAt(truth, w.start, t)));
            }
            MapMatcher.Result r = MapMatcher.fit(rec, new LocalPoint(3, 4), cps, null);
            se.add(r.correction().start().distanceTo(w.start));
            ke.add(Math.abs(100 * (r.correction().applyToK(1.10) - 1)));
            re.add(Math.abs(r.correction().applyToRotation(8.0)));
        }
        row(
                "\n### Synthetic walk (%.0f m, 2 deg / 4 %% per-step noise), 5 m + K +10 %% + 8 deg, 3 control points, 20 seeds\n",
                truth.size() * 0.7);
        row("| | median | max |");
        row("|---|---|---|");
        row("| start error m | %.2f | %.2f |", median(se), max(se));
        row("| K error %% | %.2f | %.2f |", median(ke), max(ke));
        row("| rotation error deg | %.2f | %.2f |", median(re), max(re));

        SyntheticWalk laps = SyntheticWalk.along(LoopClosureTest.stadiumLaps(3), 0.75, 0.55);
        List<TrackPoint> lt = laps.truth();
        List<Double> ratio = new ArrayList<>();
        for (int seed = 0; seed < 20; seed++) {
            List<TrackPoint> rec =
                    laps.reconstruct(laps.start, 1.0, 0, 0.03, 1, 2, 30 * seed, new java.util.Random(seed));
            List<TrackPoint> closed = LoopClosure.wholeWalk(rec).apply(rec, laps.start);
            ratio.add(Trajectories.pathRms(closed, lt, laps.start) / Trajectories.pathRms(rec, lt, laps.start));
        }
        row(
                "\nSynthetic 3 laps (2 deg heading-dependent compass residual, 1 deg / 3 %% noise), 20 seeds: "
                        + "closed / plain path RMS median %.2f, max %.2f\n",
                median(ratio), max(ratio));
    }

    static double median(List<Double> v) {
        List<Double> s = new ArrayList<>(v);
        s.sort(null);
        return s.get(s.size() / 2);
    }

    static double max(List<Double> v) {
        return v.stream().mapToDouble(Double::doubleValue).max().orElse(0);
    }

    /**
     * 5 m start error, K +10 %, +8 deg; 3 control points at the given fractions of the walk after the
     * calibration circle (0 = where the walk proper starts, 1 = its end).
     */
    void knobFit(String name, ScenarioSpec spec, double[] fractions) {
        knobFit(name, spec, fractions, false);
    }

    /** With {@code fromSessionStart} the fractions run from the session's start rather than the calibration's end. */
    void knobFit(String name, ScenarioSpec spec, double[] fractions, boolean fromSessionStart) {
        row("\n### Control-point fit: %s (profile %s)\n", name, PROFILE.name());
        row(
                "| seed | start error m | K error %% | rotation error deg | residual RMS m | path RMS spoilt m | fitted m | true knobs m | undo: start m, K %%, rot deg |");
        row("|---|---|---|---|---|---|---|---|---|");
        for (long seed : SEEDS) {
            SimulatedWalk w = new SimulatedWalk(spec, seed, PROFILE);
            DrParameters truthKnobs = w.trueKnobs();
            SessionResult spoilt = w.reconstruct(w.spoiltKnobs(3, 4, 1.10, 8));
            List<TrackPoint> truth = w.truePath();
            double t0 = fromSessionStart ? 0 : w.calibrationEndS(),
                    t1 =
                            w.truth.durationS()
                                    - w.truth.stops().stream()
                                            .filter(s -> s.tEndS() >= w.truth.durationS() - 1e-6)
                                            .mapToDouble(s -> s.tEndS() - s.tStartS())
                                            .sum();
            List<ControlPoint> cps = new ArrayList<>();
            for (double f : fractions) {
                double t = t0 + f * (t1 - t0);
                cps.add(new ControlPoint(
                        String.format(Locale.ROOT, "%.0f s", t), t, Trajectories.positionAt(truth, w.trueStart(), t)));
            }
            MapMatcher.Result r = MapMatcher.fit(spoilt.trajectory(), cps, null);
            TrajectoryParams fitted = r.correction().applyTo(spoilt.params());
            SessionResult refit = w.reconstruct(new DrParameters(
                    fitted.k(),
                    fitted.declinationDeg(),
                    fitted.rotationDeg(),
                    fitted.startEast(),
                    fitted.startNorth(),
                    truthKnobs.calibration(),
                    truthKnobs.detector()));
            SessionResult ref = w.reconstruct(truthKnobs);
            double startErr = r.correction().start().distanceTo(w.trueStart());
            double kErr = 100 * (fitted.k() / truthKnobs.k() - 1);
            double rotErr = fitted.rotationDeg() - truthKnobs.rotationDeg();
            // the same control points on the unspoilt reconstruction: the fit must land on the same knobs
            TrajectoryParams fromRef =
                    MapMatcher.fit(ref.trajectory(), cps, null).correction().applyTo(ref.params());
            double undoStart =
                    Math.hypot(fitted.startEast() - fromRef.startEast(), fitted.startNorth() - fromRef.startNorth());
            double undoK = 100 * Math.abs(fitted.k() / fromRef.k() - 1);
            double undoRot = Math.abs(fitted.rotationDeg() - fromRef.rotationDeg());
            row(
                    "| %d | %.2f | %+.2f | %+.2f | %.2f | %.2f | %.2f | %.2f | %.1e, %.1e, %.1e |",
                    seed,
                    startErr,
                    kErr,
                    rotErr,
                    r.rmsM(),
                    rms(spoilt, w),
                    rms(refit, w),
                    rms(ref, w),
                    undoStart,
                    undoK,
                    undoRot);
        }
    }

    void loopClosure() {
        loopClosure("calibration walk alone (the paper's)", CalibrationChoice.AUTO.withRefine(false));
        loopClosure("calibration refined over the laps (default)", CalibrationChoice.AUTO);
    }

    void loopClosure(String calibration, CalibrationChoice choice) {
        row("\n### Loop closure: stadium, 3 laps (profile %s), true knobs, compass: %s\n", PROFILE.name(), calibration);
        row("| seed | misclosure m | path RMS m | closed m | ratio |");
        row("|---|---|---|---|---|");
        for (long seed : SEEDS) {
            SimulatedWalk w = new SimulatedWalk(ScenarioSpec.track(3), seed, PROFILE);
            SessionResult ref = w.reconstruct(w.trueKnobs().withCalibration(choice));
            List<TrackPoint> steps = Trajectories.steps(ref.trajectory());
            LocalPoint start = Trajectories.start(ref.trajectory());
            LoopClosure lc = LoopClosure.wholeWalk(steps);
            List<TrackPoint> closed = lc.apply(steps, start);
            double before = Trajectories.pathRms(steps, w.truePath(), w.trueStart());
            double after = Trajectories.pathRms(closed, w.truePath(), w.trueStart());
            row(
                    "| %d | %.2f | %.2f | %.2f | %.2f |",
                    seed, lc.misclosure(steps, start).distanceTo(new LocalPoint(0, 0)), before, after, after / before);
        }
    }

    void walls() throws Exception {
        GeoMap m = new MapLibrary(null).load("building");
        WalkableMask mask = WalkableMask.fromImage(m.image(), m.transform());
        row(
                "\n### Walls: building scenario (profile %s), true knobs, after the calibration walk and its stand\n",
                PROFILE.name());
        row("| seed | steps | path RMS plain m | particle filter m | blocked steps | mean ESS | filter time ms |");
        row("|---|---|---|---|---|---|---|");
        for (long seed : SEEDS) {
            SimulatedWalk w = new SimulatedWalk(ScenarioSpec.building(), seed, PROFILE);
            SessionResult ref = w.reconstruct(w.trueKnobs());
            List<TrackPoint> all = Trajectories.steps(ref.trajectory());
            double tc = w.walkStartS();
            List<TrackPoint> truth = w.truePath();
            LocalPoint trueAtTc = Trajectories.positionAt(truth, w.trueStart(), tc);
            LocalPoint recAtTc = Trajectories.positionAt(all, Trajectories.start(ref.trajectory()), tc);
            // both start from the true position at the end of the calibration walk
            List<TrackPoint> plain = new ArrayList<>();
            for (TrackPoint p : all) {
                if (p.timeS() > tc) {
                    plain.add(new TrackPoint(
                            p.timeS(),
                            p.east() - recAtTc.east() + trueAtTc.east(),
                            p.north() - recAtTc.north() + trueAtTc.north(),
                            p.interpolated()));
                }
            }
            long t0 = System.nanoTime();
            WallParticleFilter.Result pf =
                    WallParticleFilter.run(plain, trueAtTc, mask, WallParticleFilter.Config.defaults(seed));
            long ms = (System.nanoTime() - t0) / 1_000_000;
            row(
                    "| %d | %d | %.2f | %.2f | %d | %.2f | %d |",
                    seed,
                    plain.size(),
                    Trajectories.pathRms(plain, truth, w.trueStart()),
                    Trajectories.pathRms(pf.path(), truth, w.trueStart()),
                    pf.blockedSteps(),
                    pf.meanEss(),
                    ms);
        }
    }

    static double rms(SessionResult r, SimulatedWalk w) {
        return Trajectories.pathRms(Trajectories.steps(r.trajectory()), w.truePath(), w.trueStart());
    }
}
