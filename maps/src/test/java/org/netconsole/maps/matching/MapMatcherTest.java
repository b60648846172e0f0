package org.netconsole.maps.matching;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

public class MapMatcherTest {

    /** An outdoor walk of about 700 m with six turns. */
    public static final List<LocalPoint> ROUTE = List.of(
            new LocalPoint(0, 0),
            new LocalPoint(0, 120),
            new LocalPoint(80, 120),
            new LocalPoint(80, 40),
            new LocalPoint(160, 40),
            new LocalPoint(160, 160),
            new LocalPoint(20, 200));

    static final double STEP_M = 0.7;
    static final double PERIOD_S = 0.55;
    static final LocalPoint WRONG_START = new LocalPoint(3, 4); // 5 m off

    static List<ControlPoint> controlPoints(SyntheticWalk w, double... fractions) {
        List<TrackPoint> truth = w.truth();
        List<ControlPoint> out = new ArrayList<>();
        for (double f : fractions) {
            double t = f * w.durationS();
            out.add(new ControlPoint("at " + f, t, Trajectories.positionAt(truth, w.start, t)));
        }
        return out;
    }

    @Test
    void threePointsRecoverStartKAndRotationExactlyWithoutStepNoise() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        List<TrackPoint> rec = w.reconstruct(WRONG_START, 1.10, 8.0, 0, 0, 0, 0, new Random(1));
        MapMatcher.Result r = MapMatcher.fit(rec, WRONG_START, controlPoints(w, 0.25, 0.6, 1.0), null);
        assertThat(r.mode()).isEqualTo(MapMatcher.Mode.START_ROTATION_K);
        assertThat(r.correction().start().distanceTo(w.start)).isLessThan(1e-6);
        assertThat(r.correction().applyToK(1.10)).isCloseTo(1.0, within(1e-9));
        assertThat(r.correction().applyToRotation(8.0)).isCloseTo(0.0, within(1e-9));
        assertThat(r.rmsM()).isLessThan(1e-6);
        assertThat(r.redundancy()).isEqualTo(2);
        assertThat(Trajectories.pathRms(r.apply(rec, WRONG_START), w.truth(), w.start))
                .isLessThan(1e-6);
    }

    @Test
    void theCorrectionEqualsReRunningDeadReckoningWithTheNewKnobs() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        double k = 1.07, rot = -5.0;
        List<TrackPoint> rec = w.reconstruct(WRONG_START, k, rot, 0.03, 2, 1, 40, new Random(3));
        MapMatcher.Result r = MapMatcher.fit(rec, WRONG_START, controlPoints(w, 0.3, 0.7, 0.9), null);
        KnobCorrection c = r.correction();
        // same random draws, new knob values: positions must equal the predicted correction
        List<TrackPoint> rerun =
                w.reconstruct(c.start(), c.applyToK(k), c.applyToRotation(rot), 0.03, 2, 1, 40, new Random(3));
        List<TrackPoint> predicted = c.apply(rec, WRONG_START);
        for (int i = 0; i < rerun.size(); i++) {
            assertThat(rerun.get(i).position().distanceTo(predicted.get(i).position()))
                    .isLessThan(1e-6);
        }
    }

    /**
     * The figure with per-step noise of a calibrated system (2 deg heading, 4% length per
     * step, independent): K within 1% and rotation within 0.5 deg on every seed. The start is
     * extrapolated from the control points, so its error is bounded by the dead-reckoning random
     * walk between the start and the first control point: asserted against 3 sigma of that walk.
     */
    @Test
    void threePointsWithStepNoiseMeetTheFigure() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        double headingSigma = 2.0, lengthSigma = 0.04;
        double first = 0.25;
        int n = (int) Math.round(first * w.steps.size());
        double sigmaRw = STEP_M * Math.sqrt(n) * Math.hypot(lengthSigma, Math.toRadians(headingSigma));
        List<Double> startErrors = new ArrayList<>();
        for (int seed = 0; seed < 20; seed++) {
            List<TrackPoint> rec =
                    w.reconstruct(WRONG_START, 1.10, 8.0, lengthSigma, headingSigma, 0, 0, new Random(seed));
            MapMatcher.Result r = MapMatcher.fit(rec, WRONG_START, controlPoints(w, first, 0.6, 1.0), null);
            assertThat(r.correction().applyToK(1.10)).as("K, seed %d", seed).isCloseTo(1.0, within(0.01));
            assertThat(r.correction().applyToRotation(8.0))
                    .as("rotation, seed %d", seed)
                    .isCloseTo(0.0, within(0.5));
            double startError = r.correction().start().distanceTo(w.start);
            assertThat(startError).as("start, seed %d", seed).isLessThan(3 * sigmaRw);
            startErrors.add(startError);
        }
        startErrors.sort(null);
        // the random walk is about 0.5 m here, so the median start error must be below it
        assertThat(startErrors.get(10)).isLessThan(sigmaRw);
    }

    @Test
    void oneControlPointMovesTheStartOnly() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        List<TrackPoint> rec = w.reconstruct(WRONG_START, 1.0, 0, 0, 0, 0, 0, new Random(1));
        MapMatcher.Result r = MapMatcher.fit(rec, WRONG_START, controlPoints(w, 0.5), null);
        assertThat(r.mode()).isEqualTo(MapMatcher.Mode.START);
        assertThat(r.correction().kMultiplier()).isEqualTo(1.0);
        assertThat(r.correction().rotationDeg()).isEqualTo(0.0);
        assertThat(r.correction().start().distanceTo(w.start)).isLessThan(1e-9);
        assertThat(r.residuals().get(0).errorM()).isLessThan(1e-9);
    }

    @Test
    void twoControlPointsFitAllThreeKnobsExactly() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        List<TrackPoint> rec = w.reconstruct(WRONG_START, 0.93, -12, 0, 0, 0, 0, new Random(1));
        MapMatcher.Result r = MapMatcher.fit(rec, WRONG_START, controlPoints(w, 0.2, 0.8), null);
        assertThat(r.redundancy()).isZero();
        assertThat(r.correction().applyToK(0.93)).isCloseTo(1, within(1e-9));
        assertThat(r.correction().applyToRotation(-12)).isCloseTo(0, within(1e-9));
    }

    @Test
    void rigidModeKeepsK() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        List<TrackPoint> rec = w.reconstruct(WRONG_START, 1.0, 6, 0, 0, 0, 0, new Random(1));
        MapMatcher.Result r =
                MapMatcher.fit(rec, WRONG_START, controlPoints(w, 0.3, 0.9), null, MapMatcher.Mode.START_ROTATION);
        assertThat(r.correction().kMultiplier()).isEqualTo(1.0);
        assertThat(r.correction().rotationDeg()).isCloseTo(-6, within(1e-9));
        assertThat(r.correction().start().distanceTo(w.start)).isLessThan(1e-6);
    }

    @Test
    void badRequestsAreExplained() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        List<TrackPoint> rec = w.truth();
        assertThatThrownBy(() -> MapMatcher.fit(rec, w.start, List.of(), null)).hasMessageContaining("nothing to fit");
        List<ControlPoint> same = List.of(ControlPoint.at(10, 1, 1), ControlPoint.at(10, 2, 2));
        assertThatThrownBy(() -> MapMatcher.fit(rec, w.start, same, null)).hasMessageContaining("one place");
        assertThatThrownBy(() -> MapMatcher.fit(
                        rec, w.start, List.of(ControlPoint.at(10, 1, 1)), null, MapMatcher.Mode.START_ROTATION_K))
                .hasMessageContaining("at least 2");
    }

    @Test
    void positionAtInterpolatesBetweenSteps() {
        List<TrackPoint> steps = List.of(new TrackPoint(1, 0, 1, false), new TrackPoint(2, 0, 3, false));
        LocalPoint start = new LocalPoint(0, 0);
        assertThat(Trajectories.positionAt(steps, start, 0.5)).isEqualTo(start);
        assertThat(Trajectories.positionAt(steps, start, 1.5)).isEqualTo(new LocalPoint(0, 2));
        assertThat(Trajectories.positionAt(steps, start, 9)).isEqualTo(new LocalPoint(0, 3));
    }

    @Test
    void aControlPointAtTheStartMarkFixesTheStartExactly() {
        // before the first step the reconstruction is the start knob itself, with no dead-reckoning error:
        // the start mark pins it, and rotation and K come from the later points
        SyntheticWalk w = SyntheticWalk.along(ROUTE, STEP_M, PERIOD_S);
        List<ControlPoint> cps = controlPoints(w, 0.0, 0.6, 1.0);
        // rotation and K now rest on the later points alone: bounded by 3 sigma of the random walk there,
        // as an angle and a ratio seen from the start
        int n = (int) Math.round(0.6 * w.steps.size());
        double sigmaRw = STEP_M * Math.sqrt(n) * Math.hypot(0.04, Math.toRadians(2.0));
        double lever = cps.get(1).position().distanceTo(w.start);
        double angleBoundDeg = Math.toDegrees(3 * sigmaRw / lever);
        double kBound = 3 * sigmaRw / lever;
        for (int seed = 0; seed < 20; seed++) {
            List<TrackPoint> rec = w.reconstruct(WRONG_START, 1.10, 8.0, 0.04, 2.0, 0, 0, new Random(seed));
            assertThat(cps.get(0).timeS()).isLessThan(rec.get(0).timeS());
            MapMatcher.Result r = MapMatcher.fit(rec, WRONG_START, cps, null);
            assertThat(r.correction().start().distanceTo(w.start))
                    .as("start, seed %d", seed)
                    .isLessThan(1e-9);
            assertThat(r.correction().applyToK(1.10)).as("K, seed %d", seed).isCloseTo(1.0, within(kBound));
            assertThat(r.correction().applyToRotation(8.0))
                    .as("rotation, seed %d", seed)
                    .isCloseTo(0.0, within(angleBoundDeg));
            // the knobs it lands on do not depend on the knobs it started from
            List<TrackPoint> right = w.reconstruct(w.start, 1.0, 0.0, 0.04, 2.0, 0, 0, new Random(seed));
            MapMatcher.Result r2 = MapMatcher.fit(right, w.start, cps, null);
            assertThat(r2.correction().applyToK(1.0)).isCloseTo(r.correction().applyToK(1.10), within(1e-9));
            assertThat(r2.correction().applyToRotation(0.0))
                    .isCloseTo(r.correction().applyToRotation(8.0), within(1e-9));
        }
    }
}
