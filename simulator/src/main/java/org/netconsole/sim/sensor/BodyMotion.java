package org.netconsole.sim.sensor;

import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.GaitShape;
import org.netconsole.sim.walker.Walk;

/**
 * Trunk kinematics at an instant, from a {@link Walk}: the kinematic acceleration in NED (m/s^2)
 * and the body attitude. Horizontal acceleration is the second difference of the centre-of-mass
 * ground track (path, speed changes, curvature and lateral sway all included consistently);
 * vertical acceleration is the walk's calibrated waveform.
 */
public final class BodyMotion {
    /** Step for the finite differences: small against the ~0.5 s step, large against rounding. */
    private static final double H = 1.0 / 240;

    private BodyMotion() {}

    /** Kinematic acceleration (north, east, down), m/s^2. */
    public static Vec3 accelerationNed(Walk walk, double t) {
        Vec2 a = walk.comAt(t - H);
        Vec2 b = walk.comAt(t);
        Vec2 c = walk.comAt(t + H);
        double ae = (a.east() - 2 * b.east() + c.east()) / (H * H);
        double an = (a.north() - 2 * b.north() + c.north()) / (H * H);
        return new Vec3(an, ae, -walk.verticalAccel(t));
    }

    /** Speed along the path, m/s. */
    public static double speed(Walk walk, double t) {
        return (walk.sAt(t + H) - walk.sAt(t - H)) / (2 * H);
    }

    /**
     * Body-to-NED rotation: yaw = direction of travel + pelvic rotation, pitch = forward lean + pelvic
     * tilt, roll = pelvic obliquity + leaning into turns. Pelvic rotation is extreme at heel strike
     * (the leading leg's hip forward), obliquity at mid-stance (the swing side drops).
     */
    public static Mat3 bodyToNed(Walk walk, double t) {
        double[] a = attitudeDeg(walk, t);
        return Mat3.fromEuler(Math.toRadians(a[0]), Math.toRadians(a[1]), Math.toRadians(a[2]));
    }

    /** Body yaw, pitch, roll in degrees at t (yaw continuous, not wrapped). */
    static double[] attitudeDeg(Walk walk, double t) {
        GaitShape g = walk.shape();
        double e = walk.envelopeAt(t);
        double ph = walk.phaseAt(t);
        double yaw = walk.headingAt(t);
        double pitch = 0;
        double roll = 0;
        // Quiet-standing postural sway (and its residue while walking): a few tenths of a degree at
        // 0.1..0.6 Hz.
        double[] sway = g.sway();
        for (int i = 0; i < sway.length; i += 5) {
            double w = StrictMath.sin(2 * Math.PI * sway[i + 1] * t + sway[i + 2]);
            yaw += sway[i] * w * sway[i + 3];
            pitch += sway[i] * w;
            roll += sway[i] * w * sway[i + 4];
        }
        if (e > 0) {
            yaw += -g.pelvisYawDeg() * e * StrictMath.cos(Math.PI * ph);
            double v = speed(walk, t);
            double vNominal = walk.subject().speed();
            pitch += g.forwardLeanDeg() * e * Math.min(1.5, v / vNominal)
                    + g.pelvisPitchDeg() * e * StrictMath.cos(2 * Math.PI * (ph - g.peakDelay()));
            roll += g.pelvisRollDeg() * e * StrictMath.sin(Math.PI * ph);
            // Walkers lean into a turn, but less than a rigid inverted pendulum would (the feet steer):
            // half the equilibrium angle atan(v^2 * curvature / g).
            double kappa = walk.path().curvatureAt(walk.sAt(t));
            roll += 0.5 * Math.toDegrees(StrictMath.atan(v * v * kappa / SensorConfig.G));
        }
        return new double[] {yaw, pitch, roll};
    }

    /**
     * Lever-arm acceleration (NED, m/s^2) of a sensor {@code forwardM} in front of the trunk's
     * vertical axis of rotation: the pelvis turning (gait rotation, turns) swings it sideways
     * (tangential, alpha * r) and pulls it inwards (centripetal, omega^2 * r). Pitch and roll rates
     * are left out: their lever arms (the sensor's height above the hip) act mostly along the
     * vertical the Weinberg amplitude already describes.
     */
    public static Vec3 leverArmNed(Walk walk, double t, double forwardM, Mat3 bodyToNed) {
        if (forwardM == 0) {
            return Vec3.ZERO;
        }
        // the yaw's differences, not its values: the path after the calibration circle restarts its heading whole
        // turns lower (810 -> 90 deg), the same attitude, not a turn in 1/120 s (the sample beside it read 2.9e5 m/s^2)
        double y1 = attitudeDeg(walk, t)[0];
        double d0 = Math.toRadians(wrapDeg(attitudeDeg(walk, t - H)[0] - y1));
        double d2 = Math.toRadians(wrapDeg(attitudeDeg(walk, t + H)[0] - y1));
        double omega = (d2 - d0) / (2 * H);
        double alpha = (d2 + d0) / (H * H);
        return bodyToNed.times(new Vec3(-omega * omega * forwardM, alpha * forwardM, 0));
    }

    /** An angle difference in (-180, 180] degrees. */
    static double wrapDeg(double d) {
        double w = d - 360 * Math.floor((d + 180) / 360);
        return w == -180 ? 180 : w;
    }
}
