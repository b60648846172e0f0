package org.netconsole.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.junit.jupiter.api.Test;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.sensor.BodyMotion;
import org.netconsole.sim.sensor.Vec3;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.GaitShape;
import org.netconsole.sim.walker.Walk;

/** The calibration circle at walking speed, and the walks that do not go round the compass. */
class CalibrationCircleTest {

    @Test
    void theCircleIsDrawnPerSeedWithinWhatPeopleWalk() {
        double rMin = 9;
        double rMax = 0;
        for (long seed = 1; seed <= 30; seed++) {
            GroundTruth.Calibration c = FieldTest.run(
                            ScenarioSpec.straight(10), seed, LossProfile.CLEAN, Dialect.TINYOS1)
                    .truth()
                    .calibration();
            assertThat(c.radiusM()).isBetween(1.0, 3.0);
            assertThat(c.speedMs()).isBetween(0.8, 1.4);
            rMin = Math.min(rMin, c.radiusM());
            rMax = Math.max(rMax, c.radiusM());
        }
        assertThat(rMax - rMin).as("radii spread over the range").isGreaterThan(1.2);
        ScenarioSpec fixed = ScenarioSpec.straight(10).withCircle(new ScenarioSpec.Circle(1.5, 1.2));
        GroundTruth.Calibration c = FieldTest.run(fixed, 3, LossProfile.CLEAN, Dialect.TINYOS1)
                .truth()
                .calibration();
        assertThat(c.radiusM()).isEqualTo(1.5);
        assertThat(c.speedMs()).isEqualTo(1.2);
        assertThat(c.distanceM()).isCloseTo(2 * 2 * Math.PI * 1.5, offset(1e-3));
    }

    /**
     * Over the steady part of a 1.5 m circle walked at 1.2 m/s the pelvis accelerates towards the centre by
     * v^2/r (0.96 m/s^2): the mean horizontal acceleration over whole turns, the walking accelerations averaging out.
     */
    @Test
    void thePelvisOnTheCircleFeelsTheCentripetalAcceleration() {
        ScenarioSpec spec = ScenarioSpec.straight(10).withCircle(new ScenarioSpec.Circle(1.5, 1.2));
        Scenarios.Layout layout = Scenarios.layout(spec);
        Walk walk = Walk.generate(
                layout.plan(),
                spec.subject(),
                GaitShape.typical(spec.subject().placement(), Rng.stream(1, "shape")),
                Rng.stream(1, "gait"));
        double t0 = walk.calibrationStartT() + 3; // past the start-up
        double turn = 2 * Math.PI * 1.5 / 1.2;
        double sum = 0;
        double speed = 0;
        int n = 0;
        for (double t = t0; t < t0 + turn; t += 1.0 / 240) {
            Vec3 a = BodyMotion.accelerationNed(walk, t);
            Vec2 centre = layout.start()
                    .plus(new Vec2(
                            1.5 * Math.cos(Math.toRadians(layout.startHeadingDeg())),
                            -1.5 * Math.sin(Math.toRadians(layout.startHeadingDeg()))));
            Vec2 p = walk.positionAt(t);
            double toCentreE = (centre.east() - p.east()) / 1.5;
            double toCentreN = (centre.north() - p.north()) / 1.5;
            sum += a.x() * toCentreN + a.y() * toCentreE; // NED x north, y east
            speed += BodyMotion.speed(walk, t);
            n++;
        }
        double v = speed / n;
        assertThat(v).isCloseTo(1.2, offset(0.12));
        assertThat(sum / n).isCloseTo(v * v / 1.5, offset(0.05 * v * v / 1.5));
    }

    @Test
    void theLettersAndTheCircleWalkGoWhereTheyShould() {
        GroundTruth n = FieldTest.run(ScenarioSpec.letterN(20), 2, LossProfile.CLEAN, Dialect.TINYOS1)
                .truth();
        // two directions: north up the stems, south-south-east down the diagonal (15 m across, 20 down)
        double diagonal = Math.toDegrees(Math.atan2(15, -20));
        long up = n.steps().stream()
                .filter(s -> !s.calibration() && Math.abs(s.headingDeg()) < 5)
                .count();
        long down = n.steps().stream()
                .filter(s -> !s.calibration() && Math.abs(s.headingDeg() - diagonal) < 5)
                .count();
        assertThat(up).isGreaterThan(40);
        assertThat(down).isGreaterThan(25);
        assertThat(n.walkDistanceM()).isBetween(57.0, 65.0); // the sharp corners' arcs cut 2.8 m each
        GroundTruth d = FieldTest.run(ScenarioSpec.letterD(20), 2, LossProfile.CLEAN, Dialect.TINYOS1)
                .truth();
        GroundTruth.StepTruth last = d.steps().get(d.steps().size() - 1);
        assertThat(Math.hypot(last.east() - d.startEast(), last.north() - d.startNorth()))
                .as("the D closes")
                .isLessThan(0.05);
        GroundTruth c = FieldTest.run(ScenarioSpec.circle(4, 1), 2, LossProfile.CLEAN, Dialect.TINYOS1)
                .truth();
        assertThat(c.walkDistanceM()).isCloseTo(2 * Math.PI * 4, offset(0.01));
        // people slow down into the letters' sharp corners
        assertThat(n.steps().stream()
                        .filter(s -> !s.calibration())
                        .mapToDouble(GroundTruth.StepTruth::pace)
                        .min()
                        .orElseThrow())
                .isCloseTo(Scenarios.CORNER_PACE, offset(1e-9));
    }
    /**
     * The trunk leans into the track's bends (36.8 m at walking speed: 0.28 deg of balancing angle, half of it leant):
     * the mean roll over the bends against the straights, where the gait's roll and sway average out.
     */
    @Test
    void theTrunkLeansIntoTheTracksBends() {
        ScenarioSpec spec = ScenarioSpec.track(1);
        Scenarios.Layout layout = Scenarios.layout(spec);
        Walk walk = Walk.generate(
                layout.plan(),
                spec.subject(),
                GaitShape.typical(spec.subject().placement(), Rng.stream(2, "shape")),
                Rng.stream(2, "gait"));
        double[] roll = new double[2];
        double lean = 0;
        int[] n = new int[2];
        for (double t = walk.calibrationEndT() + 10; t < walk.duration() - 10; t += 1.0 / 30) {
            double kappa = walk.path().curvatureAt(walk.sAt(t));
            if (walk.envelopeAt(t) < 1 || Math.abs(kappa) > 0.05) {
                continue; // starting, stopping, the calibration circle
            }
            org.netconsole.sim.sensor.Mat3 m = BodyMotion.bodyToNed(walk, t);
            int bend = kappa == 0 ? 0 : 1;
            roll[bend] += Math.toDegrees(Math.atan2(m.m21(), m.m22()));
            n[bend]++;
            if (bend == 1) {
                double v = BodyMotion.speed(walk, t);
                lean += 0.5 * Math.toDegrees(Math.atan(v * v * kappa / 9.80665));
            }
        }
        assertThat(n[0]).isGreaterThan(1000);
        assertThat(n[1]).isGreaterThan(1000);
        lean /= n[1];
        assertThat(Math.abs(lean)).isGreaterThan(0.1);
        assertThat(roll[1] / n[1] - roll[0] / n[0]).isCloseTo(lean, offset(0.03));
    }
}
