package org.netconsole.sim.walker;

import org.netconsole.sim.Rng;

/**
 * The shape of one subject's gait, beyond step length and cadence. Phases are fractions of a step
 * (0 = heel strike); stride-frequency terms alternate sign from one step to the next.
 *
 * @param peakDelay          phase of the vertical acceleration peak after heel strike (the loading
 *                           response peaks within the first ~10 % of the stride, i.e. ~0.05..0.15 step)
 * @param second             2nd-harmonic amplitude relative to the fundamental (double peaks, Fig. 9)
 * @param secondPhase        its phase
 * @param third              3rd-harmonic amplitude (triple peaks)
 * @param thirdPhase         its phase
 * @param speedFluctuation   forward speed swing: speed at heel strike is (1 + this) x mean step speed
 *                           (inverted pendulum: fastest in double support, slowest at mid-stance;
 *                           ~0.2 m/s peak-to-peak at 1.3 m/s)
 * @param lateralSwayM       medio-lateral centre-of-mass excursion amplitude (about +/-2 cm)
 * @param pelvisYawDeg       pelvic rotation amplitude at stride frequency (about +/-4 deg)
 * @param pelvisPitchDeg     pelvic tilt amplitude at step frequency (about +/-1.5 deg)
 * @param pelvisRollDeg      pelvic obliquity amplitude at stride frequency (about +/-3.5 deg)
 * @param forwardLeanDeg     trunk forward lean while walking at normal pace (a few degrees)
 * @param softTissueMg       RMS of the non-periodic jitter of a strapped sensor (skin, clothing) while walking
 * @param sway               postural sway terms (see {@link #sway()}); quiet standing sways the trunk by
 *                           a few tenths of a degree at 0.1..0.6 Hz
 */
public record GaitShape(
        double peakDelay,
        double second,
        double secondPhase,
        double third,
        double thirdPhase,
        double speedFluctuation,
        double lateralSwayM,
        double pelvisYawDeg,
        double pelvisPitchDeg,
        double pelvisRollDeg,
        double forwardLeanDeg,
        double softTissueMg,
        double[] sway) {

    public GaitShape {
        sway = sway.clone();
        if (sway.length % 5 != 0) {
            throw new IllegalArgumentException("sway terms come in fives");
        }
    }

    /**
     * Postural sway terms, five numbers each: amplitude (deg, on pitch), frequency (Hz), phase (rad),
     * yaw share, roll share.
     */
    @Override
    public double[] sway() {
        return sway.clone();
    }

    /** Typical values with a per-subject spread drawn from {@code rng}. */
    public static GaitShape typical(Placement placement, Rng rng) {
        // A sensor on the lower back sits on the sacrum/lumbar spine: less pelvic tilt is seen than at
        // the front of the waist, where belt and abdomen add motion.
        double pitchAmp = placement == Placement.LOWER_BACK ? 1.0 : 1.5;
        return new GaitShape(
                rng.uniform(0.06, 0.12),
                rng.uniform(0.25, 0.45),
                rng.uniform(0.0, 0.1),
                rng.uniform(0.15, 0.30),
                rng.uniform(0.0, 0.1),
                rng.uniform(0.06, 0.10),
                rng.uniform(0.015, 0.025),
                rng.uniform(3.0, 5.0),
                pitchAmp * rng.uniform(0.8, 1.2),
                rng.uniform(2.5, 4.5),
                rng.uniform(1.5, 3.5),
                rng.uniform(8, 15),
                swayTerms(rng));
    }

    private static double[] swayTerms(Rng rng) {
        double[] s = new double[15];
        for (int i = 0; i < 15; i += 5) {
            s[i] = rng.uniform(0.1, 0.3);
            s[i + 1] = rng.uniform(0.1, 0.6);
            s[i + 2] = rng.uniform(0, 2 * Math.PI);
            s[i + 3] = rng.uniform(-1, 1);
            s[i + 4] = rng.uniform(-1, 1);
        }
        return s;
    }
}
