package org.netconsole.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.sim.network.Backbone;
import org.netconsole.sim.site.NetMoteGrid;
import org.netconsole.sim.site.Path;
import org.netconsole.sim.site.Site;
import org.netconsole.sim.site.Sites;
import org.netconsole.sim.site.StadiumTrack;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.GaitShape;
import org.netconsole.sim.walker.Subject;
import org.netconsole.sim.walker.Walk;
import org.netconsole.sim.walker.WalkPlan;

class GeometryAndWalkTest {

    @Test
    void iaafLaneOneIsFourHundredMetresAndCloses() {
        StadiumTrack t = StadiumTrack.iaaf(new Vec2(40, 20));
        assertThat(t.lapLengthM()).isCloseTo(400.0, offset(0.02));
        Path lap = t.lap();
        assertThat(lap.length()).isCloseTo(t.lapLengthM(), offset(1e-9));
        assertThat(lap.end().distance(lap.start())).isLessThan(1e-9);
        assertThat(lap.startHeadingDeg()).isEqualTo(90);
        // anticlockwise: after the home straight the walker turns left, north along the east bend
        assertThat(lap.pointAt(84.39 + Math.PI * 36.8 / 2).east()).isCloseTo(40 + 84.39 + 36.8, offset(1e-9));
        assertThat(lap.headingAt(84.39 + Math.PI * 36.8 / 2)).isCloseTo(0, offset(1e-9));
        assertThat(t.laps(3).length()).isCloseTo(3 * t.lapLengthM(), offset(1e-9));
    }

    @Test
    void polylineCornersAreRoundedAndHeadingIsContinuous() {
        Path p = Path.polyline(List.of(new Vec2(0, 0), new Vec2(10, 0), new Vec2(10, 10)), 1.0);
        // a 90 deg corner with a 1 m arc is 2 - pi/2 m shorter than the polyline
        assertThat(p.length()).isCloseTo(20 - 2 + Math.PI / 2, offset(1e-9));
        assertThat(p.end().distance(new Vec2(10, 10))).isLessThan(1e-9);
        for (double s = 0.01; s < p.length(); s += 0.01) {
            assertThat(Math.abs(p.headingAt(s) - p.headingAt(s - 0.01))).isLessThan(1.0);
            assertThat(p.pointAt(s).distance(p.pointAt(s - 0.01))).isCloseTo(0.01, offset(1e-6));
        }
        assertThatThrownBy(() -> Path.polyline(List.of(new Vec2(0, 0), new Vec2(1, 0), new Vec2(0, 0)), 1))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void serialIdGridAndEveryDeploymentIsConnected() {
        NetMoteGrid g = NetMoteGrid.standard();
        assertThat(g.position(301)).isEqualTo(new Vec2(30, 10));
        assertThat(g.position(1203)).isEqualTo(new Vec2(120, 30));
        assertThat(NetMoteGrid.serialId(12, 3)).isEqualTo(1203);
        for (Site site : List.of(Sites.stadium(), Sites.testArea(), Sites.building())) {
            Backbone b = new Backbone(site.deployment());
            for (int id : site.deployment().netmotes()) {
                assertThat(b.connected(id)).as(site.name() + " " + id).isTrue();
                int parent = b.parent(id);
                assertThat(b.hops(id)).isEqualTo(parent == Backbone.RELAY ? 1 : b.hops(parent) + 1);
            }
        }
    }

    @Test
    void stepsTileThePathInSpaceAndTime() {
        Path path = Path.from(new Vec2(0, 0), 90)
                .straight(30)
                .arc(5, -90)
                .straight(20)
                .build();
        WalkPlan plan = new WalkPlan(
                path,
                List.of(new WalkPlan.Stop(30, 2, "look")),
                List.of(new WalkPlan.PaceChange(0, 1.0), new WalkPlan.PaceChange(38, 1.4)),
                3,
                4,
                0);
        Subject subj = Subject.tableII("A");
        Walk w = Walk.generate(
                plan, subj, GaitShape.typical(subj.placement(), Rng.stream(1, "shape")), Rng.stream(1, "gait"));
        double s = 0;
        double t = 3;
        for (Walk.Step st : w.steps()) {
            assertThat(st.sStart()).isCloseTo(s, offset(1e-9));
            assertThat(st.tStart()).isGreaterThanOrEqualTo(t - 1e-9);
            s = st.sEnd();
            t = st.tEnd();
            // distance along the path is monotonic inside a step
            double prev = w.sAt(st.tStart());
            for (double u = 0.05; u <= 1.0; u += 0.05) {
                double now = w.sAt(st.tStart() + u * st.duration());
                assertThat(now).isGreaterThanOrEqualTo(prev - 1e-9);
                prev = now;
            }
        }
        assertThat(s).isCloseTo(path.length(), offset(1e-9));
        // the walker stands at the stop and at the end
        assertThat(w.stands()).extracting(Walk.Stand::reason).containsExactly("start", "look", "end");
        assertThat(w.envelopeAt(w.stands().get(1).tStart() + 0.5)).isZero();
        // faster pace: longer and quicker steps
        double normal = w.steps().stream()
                .filter(x -> x.pace() == 1.0 && x.index() > 2 && x.sEnd() < 28)
                .mapToDouble(x -> x.length() / x.duration())
                .average()
                .orElseThrow();
        double fast = w.steps().stream()
                .filter(x -> x.pace() == 1.4 && x.sStart() > 40 && x.sEnd() < path.length() - 1)
                .mapToDouble(x -> x.length() / x.duration())
                .average()
                .orElseThrow();
        assertThat(fast / normal).isCloseTo(1.4, offset(0.1));
    }

    /**
     * Issue 12 section 3: standing next to walking moves as real lower backs show it. The weight shift before a bout
     * drops the pelvis about 70 mg and moves it sideways; after a bout the body settles, about 30 mg peak to peak, dying
     * out within a second, with no lateral motion; the middle of a stand is still.
     */
    @Test
    void weightShiftBeforeAndSettlingAfterABout() {
        Walk w = lookWalk();
        Walk.Stand look = w.stands().get(1);
        double dip = 0;
        double lateral = 0;
        for (double t = look.tEnd() - 0.5; t < look.tEnd(); t += 0.01) {
            dip = Math.min(dip, w.verticalAccel(t));
            lateral = Math.max(lateral, Math.abs(w.lateralOffset(t)));
        }
        assertThat(dip / 9.80665).isBetween(-0.08, -0.06);
        assertThat(lateral).isGreaterThan(0.015);
        double hi = Double.NEGATIVE_INFINITY;
        double lo = Double.POSITIVE_INFINITY;
        for (double t = look.tStart(); t < look.tStart() + 1.0; t += 0.01) {
            hi = Math.max(hi, w.verticalAccel(t));
            lo = Math.min(lo, w.verticalAccel(t));
            assertThat(w.lateralOffset(t)).isZero();
        }
        assertThat((hi - lo) / 9.80665).isBetween(0.025, 0.035); // 10-20 mg after the 8-sample mean
        double mid = 0;
        for (double t = look.tStart() + 2.0; t < look.tEnd() - 0.6; t += 0.01) {
            mid = Math.max(mid, Math.abs(w.verticalAccel(t)));
        }
        assertThat(mid / 9.80665).isLessThan(0.001);
    }

    /**
     * Gait initiation: standing over both feet, the pelvis is midway between them at the first heel strike, so it
     * has travelled about half the first step before it, from rest, and it is moving when the heel lands (before,
     * it stood still until the first heel strike and started from zero speed there). The bout's first step's record
     * holds that travel, so the steps still tile the path.
     */
    @Test
    void theFirstSwingMovesThePelvisHalfAStepBeforeTheFirstHeelStrike() {
        Walk w = lookWalk();
        int bouts = 0;
        for (Walk.Step st : w.steps()) {
            if (st.index() > 0 && !w.steps().get(st.index() - 1).closing()) {
                assertThat(w.initiationM(st.index())).isZero();
                continue;
            }
            bouts++;
            double own = st.length() - w.initiationM(st.index());
            double travel = w.sAt(st.tStart()) - st.sStart();
            assertThat(travel).isCloseTo(w.initiationM(st.index()), offset(1e-9));
            assertThat(travel / own).isBetween(0.4, 0.6);
            // from rest: still a second before, moving forward only, faster than half the step's mean at the heel
            // strike
            assertThat(w.sAt(st.tStart() - 1.0)).isEqualTo(st.sStart());
            double prev = st.sStart();
            for (double t = st.tStart() - 1.0; t <= st.tStart(); t += 0.01) {
                assertThat(w.sAt(t)).isGreaterThanOrEqualTo(prev - 1e-12);
                prev = w.sAt(t);
            }
            double h = 1e-3;
            double speed = (w.sAt(st.tStart() + h) - w.sAt(st.tStart() - h)) / (2 * h);
            assertThat(speed).isGreaterThan(0.5 * own / st.duration());
        }
        assertThat(bouts).isEqualTo(2);
    }

    /** 20 m east with a 4 s stop at 10 m ("look"), subject A. */
    private static Walk lookWalk() {
        Path path = Path.from(new Vec2(0, 0), 90).straight(20).build();
        WalkPlan plan = new WalkPlan(
                path, List.of(new WalkPlan.Stop(10, 4, "look")), List.of(new WalkPlan.PaceChange(0, 1.0)), 3, 4, 0);
        Subject subj = Subject.tableII("A");
        return Walk.generate(
                plan, subj, GaitShape.typical(subj.placement(), Rng.stream(1, "shape")), Rng.stream(1, "gait"));
    }

    /** After the closing step's minimum the body stands over both feet: the lead-out carries no further heel strike. */
    @Test
    void theLeadOutAfterAClosingStepIsStill() {
        Walk w = lookWalk();
        java.util.Arrays.fill(w.amplitudes(), 1.0);
        Walk.Step closing =
                w.steps().stream().filter(Walk.Step::closing).findFirst().orElseThrow();
        double walking = 0;
        for (double t = closing.tStart(); t < closing.tEnd(); t += 0.01) {
            walking = Math.max(walking, Math.abs(w.verticalAccel(t)));
        }
        assertThat(walking).isGreaterThan(0.5);
        double after = closing.tEnd() + 0.06 * closing.duration();
        for (double t = after; t < after + 0.15 * closing.duration(); t += 0.005) {
            assertThat(w.envelopeAt(t)).isPositive();
            assertThat(w.verticalAccel(t)).isZero();
        }
    }
}
