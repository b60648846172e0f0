package org.netconsole.maps.accuracy;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.MapLibrary;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.MapMatcher;
import org.netconsole.maps.matching.Trajectories;
import org.netconsole.maps.matching.WalkableMask;
import org.netconsole.maps.matching.WallParticleFilter;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.site.Vec2;

/**
 * The map-matching figures of docs/ACCURACY.md on simulator output (not a unit test: run with
 * {@code -Dnetconsole.accuracy=true}; the table goes to stdout and maps/target/matching-accuracy.md).
 */
class MatchingAccuracyReport {

    static final long[] SEEDS = {1, 2, 3, 4, 5};
    static final LossProfile PROFILE = LossProfile.FIELD;
    /** An outdoor free walk of about 480 m inside the test area. */
    static final List<Vec2> ROUTE = List.of(new Vec2(10, 20), new Vec2(120, 20), new Vec2(120, 35), new Vec2(20, 35),
            new Vec2(20, 5), new Vec2(110, 5));

    final StringBuilder out = new StringBuilder();

    void row(String fmt, Object... args) {
        out.append(String.format(Locale.ROOT, fmt, args)).append('\n');
    }

    @Test
    void report() throws Exception {
        assumeTrue(Boolean.getBoolean("netconsole.accuracy"), "set -Dnetconsole.accuracy=true to run");
        double[] spread = {1 / 3.0, 2 / 3.0, 1.0};
        double[] fromStart = {0.0, 0.5, 1.0};
        knobFit("test-area free walk, control points at 1/3, 2/3 and the end", ScenarioSpec.polyline(ROUTE), spread);
        knobFit("stadium 1 lap, control points at 1/3, 2/3 and the end", ScenarioSpec.track(1), spread);
        knobFit("test-area free walk, control points at the start, half-way and the end", ScenarioSpec.polyline(ROUTE), fromStart);
        knobFit("stadium 1 lap, control points at the start, half-way and the end", ScenarioSpec.track(1), fromStart);
        loopClosure();
        walls();
        Path file = Path.of("target/matching-accuracy.md");
        Files.writeString(file, out);
        System.out.println(out);
    }

    /**
     * 5 m start error, K +10 %, +8 deg; 3 control points at the given fractions of the walk after the
     * calibration circle (0 = where the walk proper starts, 1 = its end).
     */
    void knobFit(String name, ScenarioSpec spec, double[] fractions) {
        row("\n### Control-point fit: %s (profile %s)\n", name, PROFILE.name());
        row("| seed | start error m | K error %% | rotation error deg | residual RMS m | path RMS spoilt m | fitted m | true knobs m | undo: start m, K %%, rot deg |");
        row("|---|---|---|---|---|---|---|---|---|");
        for (long seed : SEEDS) {
            SimulatedWalk w = new SimulatedWalk(spec, seed, PROFILE);
            DrParameters truthKnobs = w.trueKnobs();
            SessionResult spoilt = w.reconstruct(w.spoiltKnobs(3, 4, 1.10, 8));
            List<TrackPoint> truth = w.truePath();
            double t0 = w.calibrationEndS(), t1 = w.truth.durationS() - w.truth.stops().stream()
                    .filter(s -> s.tEndS() >= w.truth.durationS() - 1e-6).mapToDouble(s -> s.tEndS() - s.tStartS()).sum();
            List<ControlPoint> cps = new ArrayList<>();
            for (double f : fractions) {
                double t = t0 + f * (t1 - t0);
                cps.add(new ControlPoint(String.format(Locale.ROOT, "%.0f s", t), t,
                        Trajectories.positionAt(truth, w.trueStart(), t)));
            }
            MapMatcher.Result r = MapMatcher.fit(spoilt.trajectory(), cps, null);
            TrajectoryParams fitted = r.correction().applyTo(spoilt.params());
            SessionResult refit = w.reconstruct(new DrParameters(fitted.k(), fitted.declinationDeg(), fitted.rotationDeg(),
                    fitted.startEast(), fitted.startNorth(), truthKnobs.calibration(), truthKnobs.detector()));
            SessionResult ref = w.reconstruct(truthKnobs);
            double startErr = r.correction().start().distanceTo(w.trueStart());
            double kErr = 100 * (fitted.k() / truthKnobs.k() - 1);
            double rotErr = fitted.rotationDeg() - truthKnobs.rotationDeg();
            // the same control points on the unspoilt reconstruction: the fit must land on the same knobs
            TrajectoryParams fromRef = MapMatcher.fit(ref.trajectory(), cps, null).correction().applyTo(ref.params());
            double undoStart = Math.hypot(fitted.startEast() - fromRef.startEast(), fitted.startNorth() - fromRef.startNorth());
            double undoK = 100 * Math.abs(fitted.k() / fromRef.k() - 1);
            double undoRot = Math.abs(fitted.rotationDeg() - fromRef.rotationDeg());
            row("| %d | %.2f | %+.2f | %+.2f | %.2f | %.2f | %.2f | %.2f | %.1e, %.1e, %.1e |", seed, startErr, kErr, rotErr,
                    r.rmsM(), rms(spoilt, w), rms(refit, w), rms(ref, w), undoStart, undoK, undoRot);
        }
    }

    void loopClosure() {
        row("\n### Loop closure: stadium, 3 laps (profile %s), true knobs\n", PROFILE.name());
        row("| seed | misclosure m | path RMS m | closed m | ratio |");
        row("|---|---|---|---|---|");
        for (long seed : SEEDS) {
            SimulatedWalk w = new SimulatedWalk(ScenarioSpec.track(3), seed, PROFILE);
            SessionResult ref = w.reconstruct(w.trueKnobs());
            List<TrackPoint> steps = Trajectories.steps(ref.trajectory());
            LocalPoint start = Trajectories.start(ref.trajectory());
            LoopClosure lc = LoopClosure.wholeWalk(steps);
            List<TrackPoint> closed = lc.apply(steps, start);
            double before = Trajectories.pathRms(steps, w.truePath(), w.trueStart());
            double after = Trajectories.pathRms(closed, w.truePath(), w.trueStart());
            row("| %d | %.2f | %.2f | %.2f | %.2f |", seed, lc.misclosure(steps, start).distanceTo(new LocalPoint(0, 0)),
                    before, after, after / before);
        }
    }

    void walls() throws Exception {
        GeoMap m = new MapLibrary(null).load("building");
        WalkableMask mask = WalkableMask.fromImage(m.image(), m.transform());
        row("\n### Walls: building scenario (profile %s), true knobs, after the calibration walk\n", PROFILE.name());
        row("| seed | steps | path RMS plain m | particle filter m | blocked steps | mean ESS |");
        row("|---|---|---|---|---|---|");
        for (long seed : SEEDS) {
            SimulatedWalk w = new SimulatedWalk(ScenarioSpec.building(), seed, PROFILE);
            SessionResult ref = w.reconstruct(w.trueKnobs());
            List<TrackPoint> all = Trajectories.steps(ref.trajectory());
            double tc = w.calibrationEndS();
            List<TrackPoint> truth = w.truePath();
            LocalPoint trueAtTc = Trajectories.positionAt(truth, w.trueStart(), tc);
            LocalPoint recAtTc = Trajectories.positionAt(all, Trajectories.start(ref.trajectory()), tc);
            // both start from the true position at the end of the calibration walk
            List<TrackPoint> plain = new ArrayList<>();
            for (TrackPoint p : all) {
                if (p.timeS() > tc) {
                    plain.add(new TrackPoint(p.timeS(), p.east() - recAtTc.east() + trueAtTc.east(),
                            p.north() - recAtTc.north() + trueAtTc.north(), p.interpolated()));
                }
            }
            WallParticleFilter.Result pf = WallParticleFilter.run(plain, trueAtTc, mask, WallParticleFilter.Config.defaults(seed));
            row("| %d | %d | %.2f | %.2f | %d | %.2f |", seed, plain.size(), Trajectories.pathRms(plain, truth, w.trueStart()),
                    Trajectories.pathRms(pf.path(), truth, w.trueStart()), pf.blockedSteps(), pf.meanEss());
        }
    }

    static double rms(SessionResult r, SimulatedWalk w) {
        return Trajectories.pathRms(Trajectories.steps(r.trajectory()), w.truePath(), w.trueStart());
    }
}
