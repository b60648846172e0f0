package org.netconsole.maps.matching;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/** Map matching weighs magnetically disturbed steps down, and leaves a clean walk as it was. */
class MatchWeightsTest {
    static final double STEP = 0.7;
    static final LocalPoint START = new LocalPoint(10, 20);

    /**
     * A 42 m square walked anticlockwise from START, 60 steps a side; steps {@code from..to} disturbed (their
     * heading {@code errDeg} off, as a compass next to steel), and flagged so when {@code flag}.
     */
    static List<TrackPoint> square(int from, int to, double errDeg, boolean flag) {
        List<TrackPoint> out = new ArrayList<>();
        double e = START.east();
        double n = START.north();
        for (int i = 0; i < 240; i++) {
            double h = Math.toRadians(90 - 90 * (i / 60)) + (i >= from && i <= to ? Math.toRadians(errDeg) : 0);
            e += STEP * Math.sin(h);
            n += STEP * Math.cos(h);
            out.add(new TrackPoint(0.55 * (i + 1), e, n, false, flag && i >= from && i <= to, false));
        }
        return out;
    }

    static double rms(List<TrackPoint> a, List<TrackPoint> truth) {
        double s = 0;
        for (int i = 0; i < a.size(); i++) {
            s += Math.pow(a.get(i).position().distanceTo(truth.get(i).position()), 2);
        }
        return Math.sqrt(s / a.size());
    }

    @Test
    void loopClosurePutsTheMisclosureOnTheDisturbedSteps() {
        List<TrackPoint> truth = square(0, -1, 0, false);
        List<TrackPoint> flagged = square(70, 84, 25, true);
        List<TrackPoint> unflagged = square(70, 84, 25, false);
        LoopClosure lc = LoopClosure.wholeWalk(flagged);
        List<TrackPoint> weighted = lc.apply(flagged, START);
        List<TrackPoint> plain = lc.apply(unflagged, START);
        // both close the loop
        assertThat(weighted.get(239).position().distanceTo(START)).isLessThan(1e-9);
        assertThat(plain.get(239).position().distanceTo(START)).isLessThan(1e-9);
        // the steps before the steel move less: the error happened after them (a disturbed step's share of the
        // misclosure is MatchWeights.DISTURBED times its length)
        double before = weighted.get(69).position().distanceTo(truth.get(69).position());
        double plainBefore = plain.get(69).position().distanceTo(truth.get(69).position());
        double share = 70.0 / (225 + 15 * MatchWeights.DISTURBED);
        assertThat(before / plainBefore).isCloseTo(share / (70.0 / 240), within(0.02));
        assertThat(rms(weighted, truth)).isLessThan(0.95 * rms(plain, truth));
        assertThat(weighted.get(75).disturbed()).isTrue();
    }

    @Test
    void theClosureBufferWeighsAsTheListRuleDoes() {
        List<TrackPoint> flagged = square(70, 84, 25, true);
        int n = flagged.size();
        double[] t = new double[n];
        double[] e = new double[n];
        double[] no = new double[n];
        boolean[] dist = new boolean[n];
        for (int i = 0; i < n; i++) {
            t[i] = flagged.get(i).timeS();
            e[i] = flagged.get(i).east();
            no[i] = flagged.get(i).north();
            dist[i] = flagged.get(i).disturbed();
        }
        var traj = new org.netconsole.core.trajectory.Trajectory(
                n,
                t,
                e,
                no,
                new double[n],
                new double[n],
                new boolean[n],
                START.east(),
                START.north(),
                0,
                dist,
                new boolean[n]);
        var closed = new LoopClosureBuffer().close(traj, LoopClosureBuffer.wholeWalk(traj));
        List<TrackPoint> list = LoopClosure.wholeWalk(flagged).apply(flagged, START);
        for (int i = 0; i < n; i++) {
            assertThat(closed.trajectory().east()[i]).isCloseTo(list.get(i).east(), within(1e-9));
            assertThat(closed.trajectory().north()[i]).isCloseTo(list.get(i).north(), within(1e-9));
        }
        assertThat(closed.trajectory().disturbed()[75]).isTrue();
        // the reported span is the path walked, not the weighted one
        assertThat(closed.spanM()).isCloseTo(240 * STEP, within(1e-6));
    }

    @Test
    void controlPointsAfterTheSteelWeighLessInTheFit() {
        List<TrackPoint> truth = square(0, -1, 0, false);
        // the disturbance is in the last side, before the last two control points
        List<TrackPoint> flagged = square(185, 200, 30, true);
        List<TrackPoint> unflagged = square(185, 200, 30, false);
        List<ControlPoint> cps = new ArrayList<>();
        for (int i : new int[] {59, 119, 179, 219, 239}) {
            cps.add(new ControlPoint("p" + i, truth.get(i).timeS(), truth.get(i).position()));
        }
        MapMatcher.Result w = MapMatcher.fit(flagged, START, cps, null);
        MapMatcher.Result p = MapMatcher.fit(unflagged, START, cps, null);
        // the walk's K and rotation were right: the weighted fit stays nearer 1 and 0
        assertThat(Math.abs(w.correction().kMultiplier() - 1))
                .isLessThan(Math.abs(p.correction().kMultiplier() - 1));
        assertThat(Math.abs(w.correction().rotationDeg()))
                .isLessThan(Math.abs(p.correction().rotationDeg()));
    }

    @Test
    void aCleanWalkIsFittedAndClosedExactlyAsBefore() {
        List<TrackPoint> clean = square(70, 84, 4, false);
        double[] ones = new double[clean.size()];
        java.util.Arrays.fill(ones, 1);
        for (TrackPoint p : clean) {
            assertThat(MatchWeights.of(p.disturbed(), p.bridged())).isEqualTo(1.0);
        }
        List<ControlPoint> cps = List.of(
                new ControlPoint("a", 33, new LocalPoint(52, 21)),
                new ControlPoint("b", 99, new LocalPoint(51, 60)),
                new ControlPoint("c", 130, new LocalPoint(11, 63)));
        for (ControlPoint cp : cps) {
            assertThat(MatchWeights.pointWeight(clean, START, ones, cp.timeS())).isEqualTo(1.0);
        }
        MapMatcher.Result r = MapMatcher.fit(clean, START, cps, null);
        // the unweighted closed form, by hand
        List<LocalPoint> from = new ArrayList<>();
        List<LocalPoint> to = new ArrayList<>();
        for (ControlPoint cp : cps) {
            from.add(Trajectories.positionAt(clean, START, cp.timeS()));
            to.add(cp.position());
        }
        var s = org.netconsole.maps.Similarity2D.fit(from, to, true);
        assertThat(r.correction().kMultiplier()).isEqualTo(s.scale());
        assertThat(r.correction().rotationDeg()).isEqualTo(-Math.toDegrees(s.angleRad()));
    }
}
