package org.netconsole.core.disturbance;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.netconsole.core.trajectory.Stop;

/**
 * The check on synthetic steps: a walk east at 0.7 m a step, 0.55 s apart, in a 21 uT horizontal and 45 uT
 * vertical field with a little noise; {@link #steel} puts a local field on some steps.
 */
class DisturbanceCheckTest {
    static final int N = 200;

    /** Per step: horizontal field, vertical field, lateral force (m/s^2), heading (deg). */
    static final class Walk {
        final double[] h = new double[N];
        final double[] z = new double[N];
        final double[] lat = new double[N];
        final double[] heading = new double[N];
        final boolean[] interp = new boolean[N];

        Walk(long seed) {
            Random r = new Random(seed);
            for (int i = 0; i < N; i++) {
                h[i] = 21 + 0.1 * r.nextGaussian();
                z[i] = 45 + 0.1 * r.nextGaussian();
                lat[i] = 0.35 + 0.03 * r.nextGaussian(); // gravity on the mounting's roll, sway cancelled
                heading[i] = 90 + 0.5 * r.nextGaussian();
            }
        }

        /** Steps a..b next to steel: the field up by {@code dz} vertically, the compass turned by {@code turnDeg}. */
        Walk steel(int a, int b, double dz, double turnDeg) {
            for (int i = a; i <= b; i++) {
                z[i] += dz;
                heading[i] += turnDeg * Math.sin(Math.PI * (i - a + 0.5) / (b - a + 1));
            }
            return this;
        }

        /** A real turn of the walk over steps a..b: {@code deg} in total, and the centripetal force it takes. */
        Walk turn(int a, int b, double deg) {
            double rate = Math.toRadians(deg) / ((b - a + 1) * 0.55);
            for (int i = a; i < N; i++) {
                if (i <= b) {
                    lat[i] -= 0.5 * (0.7 / 0.55) * rate; // half of v*omega seen: the pelvis leans into the turn
                    heading[i] += deg * (i - a + 1.0) / (b - a + 1);
                } else {
                    heading[i] += deg;
                }
            }
            return this;
        }

        Result run(boolean bridge, List<Stop> stops) {
            double[] t = new double[N];
            double[] len = new double[N];
            double[] cos = new double[N];
            double[] sin = new double[N];
            boolean[] stride = new boolean[N];
            for (int i = 0; i < N; i++) {
                t[i] = 0.55 * (i + 1);
                len[i] = 0.7;
                cos[i] = Math.cos(Math.toRadians(heading[i]));
                sin[i] = Math.sin(Math.toRadians(heading[i]));
            }
            FieldTrack f = new FieldTrack(z.clone(), z.clone(), lat.clone());
            DisturbanceCheck.Workspace w = new DisturbanceCheck.Workspace();
            DisturbanceCheck.Slots s = new DisturbanceCheck.Slots(N, interp, stride, t, f, stops);
            DisturbanceCheck.apply(s, len, h.clone(), h.clone(), cos, sin, bridge, w);
            double[] out = new double[N];
            for (int i = 0; i < N; i++) {
                out[i] = Math.toDegrees(Math.atan2(sin[i], cos[i]));
            }
            return new Result(w, DisturbanceReport.of(w, N, t), out);
        }
    }

    record Result(DisturbanceCheck.Workspace w, DisturbanceReport report, double[] heading) {}

    @Test
    void aCleanWalkHasNoDisturbedStepAndKeepsItsHeadings() {
        for (long seed = 0; seed < 20; seed++) {
            Walk walk = new Walk(seed);
            Result r = walk.run(true, List.of());
            assertThat(r.report().spans()).isEmpty();
            assertThat(r.report().judged()).isEqualTo(N);
            assertThat(r.report().referenceFieldUt()).isCloseTo(Math.hypot(21, 45), within(0.05));
            for (int i = 0; i < N; i++) {
                assertThat(r.heading()[i]).isCloseTo(walk.heading[i], within(1e-9));
            }
        }
    }

    @Test
    void steelIsFlaggedFlanksIncludedAndAStraightStretchThroughItBridged() {
        Walk walk = new Walk(1).steel(100, 105, 6, 25);
        Result r = walk.run(true, List.of());
        assertThat(r.report().spans()).hasSize(1);
        DisturbanceReport.Span sp = r.report().spans().get(0);
        assertThat(sp.firstStep()).isLessThanOrEqualTo(100);
        assertThat(sp.lastStep()).isGreaterThanOrEqualTo(105);
        assertThat(sp.worstFieldUt()).isCloseTo(6 * 45 / Math.hypot(21, 45), within(0.5));
        assertThat(sp.bridge()).isEqualTo(DisturbanceCheck.Bridge.BRIDGED);
        assertThat(sp.turnDeg()).isLessThan(5);
        for (int i = 100; i <= 105; i++) {
            assertThat(r.w().bridged()[i]).isTrue();
            assertThat(r.heading()[i]).as("step %d", i).isCloseTo(90, within(1.5));
        }
        // without bridging the steps are flagged and keep the compass's headings
        Result off = walk.run(false, List.of());
        assertThat(off.report().spans().get(0).bridge()).isEqualTo(DisturbanceCheck.Bridge.OFF);
        assertThat(off.heading()[102]).isCloseTo(walk.heading[102], within(1e-9));
        assertThat(Math.abs(off.heading()[102] - 90)).isGreaterThan(15);
    }

    /**
     * Two sources a few metres apart, opposite in sign: F passes through the reference on the one step between them
     * (our simulator's two beams, seed 3), whose compass is still turned. It joins the two stretches, which are
     * bridged as one; as two, each had that step for an anchor and differed from the other side's by 20 deg.
     */
    @Test
    void aLoneStepBetweenTwoSourcesJoinsTheirStretches() {
        Walk walk = new Walk(2).steel(100, 104, 6, 25).steel(106, 110, -6, -25);
        walk.heading[105] += 20;
        Result r = walk.run(true, List.of());
        assertThat(r.report().spans()).hasSize(1);
        assertThat(r.report().spans().get(0).bridge()).isEqualTo(DisturbanceCheck.Bridge.BRIDGED);
        assertThat(r.heading()[105]).isCloseTo(90, within(1.5));
    }

    @Test
    void aDipChangeAloneNeedsTwoStepsAndItsOwnFloor() {
        // one step whose tilt estimate is off (the dip moves, the magnitude does not): not steel
        Walk one = new Walk(2);
        double f = Math.hypot(one.h[50], one.z[50]);
        double dip = Math.toRadians(65 - 12);
        one.h[50] = f * Math.cos(dip);
        one.z[50] = f * Math.sin(dip);
        assertThat(one.run(true, List.of()).report().spans()).isEmpty();
        // the same on two consecutive steps is a disturbance
        Walk two = new Walk(2);
        for (int i : new int[] {50, 51}) {
            double fi = Math.hypot(two.h[i], two.z[i]);
            two.h[i] = fi * Math.cos(dip);
            two.z[i] = fi * Math.sin(dip);
        }
        Result r = two.run(true, List.of());
        assertThat(r.report().spans()).hasSize(1);
        assertThat(r.report().spans().get(0).worstDipDeg()).isLessThan(-DisturbanceCheck.MIN_DIP_DEG);
    }

    @Test
    void aTurnInsideTheSteelIsNotBridgedEvenBackOnTheSameHeading() {
        // a 90 degree turn inside: the headings on the two sides differ
        Result turned = new Walk(3).steel(100, 107, 6, 25).turn(102, 105, 90).run(true, List.of());
        assertThat(turned.report().spans().get(0).bridge()).isEqualTo(DisturbanceCheck.Bridge.HEADINGS);
        // left and right again (a jog round an obstacle): same heading after, the accelerometer shows it
        Result jog = new Walk(3)
                .steel(100, 109, 6, 25)
                .turn(101, 103, -90)
                .turn(106, 108, 90)
                .run(true, List.of());
        DisturbanceReport.Span sp = jog.report().spans().get(0);
        assertThat(sp.bridge()).isEqualTo(DisturbanceCheck.Bridge.TURN);
        assertThat(sp.turnDeg()).isGreaterThan(30);
        assertThat(jog.w().bridged()[104]).isFalse();
    }

    @Test
    void longOrEdgeOrBlindStretchesAreNotBridgedAStopIsNoTurn() {
        Result longRun = new Walk(4)
                .steel(60, 60 + DisturbanceCheck.MAX_BRIDGE_STEPS + 2, 6, 20)
                .run(true, List.of());
        assertThat(longRun.report().spans().get(0).bridge()).isEqualTo(DisturbanceCheck.Bridge.LONG);
        Result edge = new Walk(4).steel(N - 5, N - 1, 6, 20).run(true, List.of());
        assertThat(edge.report().spans().get(0).bridge()).isEqualTo(DisturbanceCheck.Bridge.EDGE);
        Walk blind = new Walk(4).steel(100, 105, 6, 20);
        for (int i = 101; i <= 104; i++) {
            blind.lat[i] = Double.NaN; // lines lost there: no stride of accelerations
        }
        assertThat(blind.run(true, List.of()).report().spans().get(0).bridge())
                .isEqualTo(DisturbanceCheck.Bridge.BLIND);
        // standing at a steel door in the middle: bridged all the same (the heading after it is measured)
        Result door = new Walk(4).steel(100, 105, 6, 20).run(true, List.of(new Stop(0.55 * 103 + 0.1, 0.55 * 103 + 4)));
        assertThat(door.report().spans().get(0).bridge()).isEqualTo(DisturbanceCheck.Bridge.BRIDGED);
    }

    @Test
    void theDetectionIsKeptForTheSameCalibrationAndRedoneForAnother() {
        Walk walk = new Walk(6).steel(100, 105, 6, 20);
        double[] t = new double[N];
        double[] len = new double[N];
        double[] cos = new double[N];
        double[] sin = new double[N];
        for (int i = 0; i < N; i++) {
            t[i] = 0.55 * (i + 1);
            len[i] = 0.7;
            cos[i] = Math.cos(Math.toRadians(walk.heading[i]));
            sin[i] = Math.sin(Math.toRadians(walk.heading[i]));
        }
        DisturbanceCheck.Slots s = new DisturbanceCheck.Slots(
                N,
                walk.interp,
                new boolean[N],
                t,
                new FieldTrack(walk.z.clone(), walk.z.clone(), walk.lat.clone()),
                List.of());
        DisturbanceCheck.Workspace w = new DisturbanceCheck.Workspace();
        double[] h = walk.h.clone();
        DisturbanceCheck.apply(s, len, h, h, cos.clone(), sin.clone(), true, w, "calibration A");
        assertThat(w.disturbed()[102]).isTrue();
        // another field on step 30 under the same key: the knobs that cannot move F (K here) keep the detection
        h[30] += 10;
        double[] longer = len.clone();
        java.util.Arrays.fill(longer, 0.8);
        DisturbanceCheck.apply(s, longer, h, h, cos.clone(), sin.clone(), true, w, "calibration A");
        assertThat(w.disturbed()[30]).isFalse();
        assertThat(w.bridged()[102]).isTrue(); // the bridges are worked out again all the same
        DisturbanceCheck.apply(s, longer, h, h, cos.clone(), sin.clone(), true, w, "calibration B");
        assertThat(w.disturbed()[30]).isTrue();
        DisturbanceCheck.apply(s, longer, h, h, cos.clone(), sin.clone(), false, w, "calibration B");
        assertThat(w.bridged()[102]).isFalse();
    }

    @Test
    void tooFewStepsAreNotJudged() {
        Walk w = new Walk(5);
        for (int i = DisturbanceCheck.MIN_STEPS - 1; i < N; i++) {
            w.interp[i] = true;
        }
        Result r = w.run(true, List.of());
        assertThat(r.report().judged()).isZero();
        assertThat(r.report().spans()).isEmpty();
    }
}
