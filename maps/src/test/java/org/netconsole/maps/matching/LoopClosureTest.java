package org.netconsole.maps.matching;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

public class LoopClosureTest {

    /**
     * Lane 1 of a standard 400 m track (World Athletics: 84.39 m straights, 36.80 m measuring-line
     * radius), anticlockwise from the start of the home straight on x = +r, as polylines.
     */
    public static List<LocalPoint> stadiumLaps(int laps) {
        double s = 84.39, r = 36.8;
        List<LocalPoint> pts = new ArrayList<>();
        pts.add(new LocalPoint(r, 0));
        for (int lap = 0; lap < laps; lap++) {
            pts.add(new LocalPoint(r, s));
            for (int i = 1; i <= 180; i++) {
                double a = Math.PI * i / 180;
                pts.add(new LocalPoint(r * Math.cos(a), s + r * Math.sin(a)));
            }
            pts.add(new LocalPoint(-r, 0));
            for (int i = 1; i <= 180; i++) {
                double a = Math.PI + Math.PI * i / 180;
                pts.add(new LocalPoint(r * Math.cos(a), r * Math.sin(a)));
            }
        }
        return pts;
    }

    static final SyntheticWalk LAPS = SyntheticWalk.along(stadiumLaps(3), 0.75, 0.55);

    @Test
    void closedWalkEndsWhereItStarted() {
        List<TrackPoint> rec = LAPS.reconstruct(LAPS.start, 1.0, 0, 0.03, 1, 2, 30, new Random(4));
        LoopClosure lc = LoopClosure.wholeWalk(rec);
        assertThat(lc.misclosure(rec, LAPS.start).distanceTo(new LocalPoint(0, 0)))
                .isGreaterThan(1);
        List<TrackPoint> closed = lc.apply(rec, LAPS.start);
        assertThat(closed.get(closed.size() - 1).position().distanceTo(LAPS.start))
                .isLessThan(1e-9);
        assertThat(lc.misclosure(closed, LAPS.start).distanceTo(new LocalPoint(0, 0)))
                .isLessThan(1e-9);
    }

    /**
     * A compass calibration residual (error depending on heading, 2 deg amplitude, within what the
     * paper reports after calibration) drifts the walk by the same vector every lap; with 1 deg and
     * 3% independent per-step noise on top, closing the loop must at least halve the path RMS error.
     */
    @Test
    void loopClosureOnThreeLapsHalvesThePathError() {
        List<TrackPoint> truth = LAPS.truth();
        for (int seed = 0; seed < 10; seed++) {
            List<TrackPoint> rec = LAPS.reconstruct(LAPS.start, 1.0, 0, 0.03, 1, 2, 30 * seed, new Random(seed));
            List<TrackPoint> closed = LoopClosure.wholeWalk(rec).apply(rec, LAPS.start);
            double before = Trajectories.pathRms(rec, truth, LAPS.start);
            double after = Trajectories.pathRms(closed, truth, LAPS.start);
            assertThat(after)
                    .as("seed %d: %.2f m -> %.2f m", seed, before, after)
                    .isLessThan(before / 2);
        }
    }

    @Test
    void closureCommutesWithTheKnobSimilarity() {
        List<TrackPoint> rec = LAPS.reconstruct(LAPS.start, 1.0, 0, 0.03, 1, 2, 30, new Random(5));
        LoopClosure lc = LoopClosure.wholeWalk(rec);
        KnobCorrection c = new KnobCorrection(4, -2, 1.08, 7);
        List<TrackPoint> a = lc.apply(c.apply(rec, LAPS.start), c.start());
        List<TrackPoint> b = c.apply(lc.apply(rec, LAPS.start), LAPS.start);
        for (int i = 0; i < a.size(); i++) {
            assertThat(a.get(i).position().distanceTo(b.get(i).position())).isLessThan(1e-9);
        }
    }

    @Test
    void closureWithControlPointsFixesKnobsAndDrift() {
        List<TrackPoint> truth = LAPS.truth();
        LocalPoint wrongStart = new LocalPoint(LAPS.start.east() + 3, LAPS.start.north() - 4);
        List<TrackPoint> rec = LAPS.reconstruct(wrongStart, 1.1, 8, 0.03, 1, 2, 30, new Random(6));
        double t = LAPS.durationS();
        // two marks on the far straight's ends in the second lap, the start known
        List<ControlPoint> cps = List.of(
                new ControlPoint("start", 0, LAPS.start),
                new ControlPoint("far bend", 0.45 * t, Trajectories.positionAt(truth, LAPS.start, 0.45 * t)),
                new ControlPoint("back", 0.6 * t, Trajectories.positionAt(truth, LAPS.start, 0.6 * t)));
        MapMatcher.Result r = MapMatcher.fit(rec, wrongStart, cps, LoopClosure.wholeWalk(rec));
        List<TrackPoint> fitted = r.apply(rec, wrongStart);
        assertThat(r.correction().applyToK(1.1)).isCloseTo(1, within(0.01));
        assertThat(r.correction().applyToRotation(8)).isCloseTo(0, within(0.5));
        assertThat(Trajectories.pathRms(fitted, truth, LAPS.start))
                .isLessThan(Trajectories.pathRms(
                        MapMatcher.fit(rec, wrongStart, cps, null).apply(rec, wrongStart), truth, LAPS.start));
        assertThat(fitted.get(fitted.size() - 1)
                        .position()
                        .distanceTo(r.correction().start()))
                .isLessThan(1e-9);
    }

    @Test
    void closureAloneLeavesTheKnobsAndReportsTheGap() {
        List<TrackPoint> rec = LAPS.reconstruct(LAPS.start, 1.0, 0, 0.03, 1, 2, 30, new Random(8));
        LoopClosure lc = LoopClosure.wholeWalk(rec);
        MapMatcher.Result r = MapMatcher.fit(rec, LAPS.start, List.of(), lc);
        assertThat(r.correction()).isEqualTo(KnobCorrection.none(LAPS.start));
        assertThat(r.misclosure()).isEqualTo(lc.misclosure(rec, LAPS.start));
        List<TrackPoint> a = r.apply(rec, LAPS.start), b = lc.apply(rec, LAPS.start);
        for (int i = 0; i < a.size(); i++) {
            assertThat(a.get(i).position().distanceTo(b.get(i).position())).isLessThan(1e-9);
        }
    }

    @Test
    void spanClosureLeavesPointsBeforeItAndShiftsPointsAfterIt() {
        List<TrackPoint> rec = LAPS.reconstruct(LAPS.start, 1.0, 0, 0.03, 1, 2, 30, new Random(7));
        double t = LAPS.durationS();
        LoopClosure lap2 = new LoopClosure(t / 3, 2 * t / 3);
        List<TrackPoint> out = lap2.apply(rec, LAPS.start);
        LocalPoint m = lap2.misclosure(rec, LAPS.start);
        TrackPoint early = out.get(100), late = out.get(out.size() - 1);
        assertThat(early).isEqualTo(rec.get(100));
        assertThat(late.east()).isCloseTo(rec.get(rec.size() - 1).east() - m.east(), within(1e-9));
        assertThat(lap2.misclosure(out, LAPS.start).distanceTo(new LocalPoint(0, 0)))
                .isLessThan(0.02);
    }
}
