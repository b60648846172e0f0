package org.netconsole.maps.accuracy;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.dr.CalibrationChoice;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.MapMatcher;
import org.netconsole.maps.matching.Trajectories;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;

/** The map-matching API against the real dead-reckoning code on simulator output (one seed each). */
class SimulatorMatchingTest {

    @Test
    void fittedKnobsReRunToThePreviewAndUndoTheSpoil() {
        SimulatedWalk w = new SimulatedWalk(ScenarioSpec.track(1), 11, LossProfile.FIELD);
        SessionResult spoilt = w.reconstruct(w.spoiltKnobs(3, 4, 1.10, 8));
        SessionResult ref = w.reconstruct(w.trueKnobs());
        List<TrackPoint> truth = w.truePath();
        List<ControlPoint> cps = new ArrayList<>();
        double t0 = w.calibrationEndS(), t1 = w.truth.durationS();
        for (double f : new double[] {0.3, 0.6, 0.9}) {
            double t = t0 + f * (t1 - t0);
            cps.add(new ControlPoint("", t, Trajectories.positionAt(truth, w.trueStart(), t)));
        }
        MapMatcher.Result r = MapMatcher.fit(spoilt.trajectory(), cps, null);
        TrajectoryParams p = r.correction().applyTo(spoilt.params());
        DrParameters t = w.trueKnobs();
        SessionResult rerun = w.reconstruct(new DrParameters(
                p.k(),
                p.declinationDeg(),
                p.rotationDeg(),
                p.startEast(),
                p.startNorth(),
                t.calibration(),
                t.detector()));
        // the GUI's preview (correction applied to the old positions) is what dead reckoning gives
        List<TrackPoint> preview =
                r.apply(Trajectories.steps(spoilt.trajectory()), Trajectories.start(spoilt.trajectory()));
        List<TrackPoint> again = Trajectories.steps(rerun.trajectory());
        assertThat(again).hasSameSizeAs(preview);
        for (int i = 0; i < again.size(); i++) {
            // interpolated headings go through dr-core's fast atan2: agree to well below a millimetre
            assertThat(again.get(i).position().distanceTo(preview.get(i).position()))
                    .isLessThan(1e-3);
        }
        // and the spoil (5 m, K +10 %, +8 deg) is undone: same knobs as fitting the unspoilt walk
        TrajectoryParams fromRef =
                MapMatcher.fit(ref.trajectory(), cps, null).correction().applyTo(ref.params());
        assertThat(Math.hypot(p.startEast() - fromRef.startEast(), p.startNorth() - fromRef.startNorth()))
                .isLessThan(1e-6);
        assertThat(p.k() / fromRef.k()).isBetween(1 - 1e-9, 1 + 1e-9);
        assertThat(Math.abs(p.rotationDeg() - fromRef.rotationDeg())).isLessThan(1e-6);
        // and it is closer to the truth than the spoilt walk was
        assertThat(Trajectories.pathRms(again, truth, w.trueStart()))
                .isLessThan(Trajectories.pathRms(Trajectories.steps(spoilt.trajectory()), truth, w.trueStart()) / 2);
    }

    @Test
    void loopClosureOnThreeStadiumLapsAtLeastHalvesThePathError() {
        SimulatedWalk w = new SimulatedWalk(ScenarioSpec.track(3), 12, LossProfile.FIELD);
        // the paper's reconstruction (calibration walk alone), whose compass residual drifts every lap: what
        // loop closure is for; refined over the laps, little drift is left to close
        SessionResult ref = w.reconstruct(w.trueKnobs().withCalibration(CalibrationChoice.AUTO.withRefine(false)));
        List<TrackPoint> steps = Trajectories.steps(ref.trajectory());
        LocalPoint start = Trajectories.start(ref.trajectory());
        List<TrackPoint> closed = LoopClosure.wholeWalk(steps).apply(steps, start);
        double before = Trajectories.pathRms(steps, w.truePath(), w.trueStart());
        double after = Trajectories.pathRms(closed, w.truePath(), w.trueStart());
        assertThat(after).as("%.2f m -> %.2f m", before, after).isLessThan(before / 2);
    }
}
