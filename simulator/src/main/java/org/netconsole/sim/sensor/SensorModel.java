package org.netconsole.sim.sensor;

import org.netconsole.sim.Rng;
import org.netconsole.sim.walker.Walk;

/**
 * The DMC-SX at 30 Hz on the subject: gravity-positive specific force and the (distorted) Earth
 * field, both rotated into the sensor frame with the body attitude and the mounting, plus noise,
 * then quantised to 1 mg and 10 nT and clipped to the sensor's range.
 */
public final class SensorModel {
    /** Soft-tissue jitter correlation time: skin and clothing motion sits at ~5..15 Hz. */
    private static final double JITTER_TAU_S = 0.03;

    private SensorModel() {}

    /** Sensor-to-NED rotation at t (body attitude times mounting). */
    public static Mat3 sensorToNed(Walk walk, Mounting mounting, double t) {
        return BodyMotion.bodyToNed(walk, t).times(mounting.bodyToSensor());
    }

    /** Noise-free specific force (gravity-positive) in the sensor frame, m/s^2. */
    public static Vec3 specificForce(Walk walk, Mounting mounting, double t) {
        Mat3 body = BodyMotion.bodyToNed(walk, t);
        Vec3 a = BodyMotion.accelerationNed(walk, t)
                .plus(BodyMotion.leverArmNed(walk, t, walk.subject().placement().leverArmM(), body));
        Vec3 rn = new Vec3(-a.x(), -a.y(), SensorConfig.G - a.z());
        return body.times(mounting.bodyToSensor()).transposeTimes(rn);
    }

    public static RawSamples simulate(Walk walk, SensorConfig cfg, Rng rng) {
        double rate = cfg.sampleRateHz();
        int n = (int) Math.floor(walk.duration() * rate) + 1;
        int[][] ch = new int[6][n];
        Vec3 bEarth = cfg.field().ned();
        boolean local = !cfg.anomalies().isEmpty();
        double rho = StrictMath.exp(-1 / (rate * JITTER_TAU_S));
        double innov = Math.sqrt(1 - rho * rho);
        double jx = 0;
        double jy = 0;
        double jz = 0;
        double tissue = walk.shape().softTissueMg();
        Mat3 mountToSensor = cfg.mounting().bodyToSensor();
        double lever = walk.subject().placement().leverArmM();
        for (int k = 0; k < n; k++) {
            double t = k / rate;
            Mat3 body = BodyMotion.bodyToNed(walk, t);
            Mat3 r = body.times(mountToSensor);
            Vec3 a = BodyMotion.accelerationNed(walk, t).plus(BodyMotion.leverArmNed(walk, t, lever, body));
            Vec3 f = r.transposeTimes(new Vec3(-a.x(), -a.y(), SensorConfig.G - a.z()));
            Vec3 bNed = local ? cfg.fieldAt(walk.comAt(t)) : bEarth;
            Vec3 m = cfg.iron().apply(r.transposeTimes(bNed));
            jx = rho * jx + innov * rng.gaussian();
            jy = rho * jy + innov * rng.gaussian();
            jz = rho * jz + innov * rng.gaussian();
            double e = walk.envelopeAt(t) * tissue;
            double mgPerMs2 = 1000 / SensorConfig.G;
            ch[0][k] = quantise(f.x() * mgPerMs2 + e * jx + rng.gaussian(0, cfg.accelNoiseMg()), cfg.accelRangeMg());
            ch[1][k] = quantise(f.y() * mgPerMs2 + e * jy + rng.gaussian(0, cfg.accelNoiseMg()), cfg.accelRangeMg());
            ch[2][k] = quantise(f.z() * mgPerMs2 + e * jz + rng.gaussian(0, cfg.accelNoiseMg()), cfg.accelRangeMg());
            double unitsPerUt = 100; // 10 nT units
            ch[3][k] = quantise((m.x() + rng.gaussian(0, cfg.magNoiseUt())) * unitsPerUt, cfg.magRangeUt() * 100);
            ch[4][k] = quantise((m.y() + rng.gaussian(0, cfg.magNoiseUt())) * unitsPerUt, cfg.magRangeUt() * 100);
            ch[5][k] = quantise((m.z() + rng.gaussian(0, cfg.magNoiseUt())) * unitsPerUt, cfg.magRangeUt() * 100);
        }
        return new RawSamples(ch, rate);
    }

    private static int quantise(double v, double range) {
        return (int) Math.max(-range, Math.min(range, Math.round(v)));
    }
}
