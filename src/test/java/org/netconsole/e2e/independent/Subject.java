package org.netconsole.e2e.independent;

import java.util.function.Consumer;

/**
 * A walker and the way the NavMote sits on them. Vertical acceleration is a harmonic gait model
 * (inverted pendulum: fundamental at the step frequency, plus subject-specific 2nd/3rd harmonics
 * for the double/triple peaks of heel strike); its 8-sample-filtered swing follows Weinberg
 * {@code L = K (Amax-Amin)^(1/4)} per step with scatter. Forward and lateral pelvis accelerations
 * are tied to the vertical one (same per-step scale), so the 8-sample means of the extremum lines
 * carry a walking bias in the attitude.
 *
 * @param k          the subject's true Weinberg K
 * @param stepLength step length at normal pace, m
 * @param cadence    steps per second at normal pace
 * @param h2         2nd harmonic of vertical acceleration, relative amplitude; {@code p2} its phase (rad)
 * @param h3         3rd harmonic; {@code p3} its phase
 * @param fwd        forward acceleration / vertical (same scale); {@code pf} its phase vs vertical (rad): the
 *                   forward acceleration's fundamental peaks {@code pf} before the vertical's (real lower backs,
 *                   UNISS-UNIGE healthy elderly: 1.4-2.35 rad, amplitude 0.6-1.2 of the vertical's), so the pelvis is
 *                   fastest about when the vertical acceleration peaks and slowest about its minimum
 * @param lat        lateral acceleration (stride frequency) / vertical; {@code pl} phase
 * @param pitchOscDeg body pitch oscillation at step frequency, deg
 * @param rollOscDeg  body roll oscillation at stride frequency, deg
 * @param yawOscDeg   pelvis yaw oscillation at stride frequency, deg
 * @param mountPitchDeg mounting tilt (pitch), deg; {@code mountRollDeg} roll
 * @param mountYawDeg   mounting yaw: sensor X vs the direction of travel, deg
 * @param scatter    per-step Weinberg scatter (relative sd of L at a given amplitude)
 * @param asym       left/right step duration asymmetry (relative)
 */
record Subject(
        String name,
        double k,
        double stepLength,
        double cadence,
        double h2,
        double p2,
        double h3,
        double p3,
        double fwd,
        double pf,
        double lat,
        double pl,
        double pitchOscDeg,
        double rollOscDeg,
        double yawOscDeg,
        double mountPitchDeg,
        double mountRollDeg,
        double mountYawDeg,
        double scatter,
        double asym) {

    /** Waist, normal adult (the track and K walks): double peaks, moderate sway. */
    static Subject waistNormal() {
        return new Subject(
                "waist-normal",
                0.53,
                0.72,
                1.85,
                0.55,
                0.9,
                0.25,
                2.1,
                0.9,
                2.0,
                0.35,
                0.4,
                1.8,
                2.5,
                2.0,
                5.0,
                -3.0,
                2.5,
                0.025,
                0.02);
    }

    /** Lower back, slow elderly walker: small vertical swing (about 0.13 g p-p), 1.55 Hz. */
    static Subject lowerBackSlow() {
        return new Subject(
                "lowerback-slow",
                0.47,
                0.50,
                1.55,
                0.45,
                1.4,
                0.6,
                0.3,
                1.05,
                2.2,
                0.55,
                1.0,
                1.2,
                2.0,
                2.5,
                9.0,
                2.0,
                -1.5,
                0.03,
                0.05);
    }

    /** Lower back, fast walker: large swing (about 0.45 g p-p), 2.15 Hz. */
    static Subject lowerBackFast() {
        return new Subject(
                "lowerback-fast",
                0.56,
                0.82,
                2.15,
                0.35,
                0.2,
                0.3,
                1.7,
                0.85,
                2.2,
                0.3,
                -0.6,
                2.5,
                3.0,
                3.0,
                7.0,
                -4.0,
                3.0,
                0.02,
                0.02);
    }

    /** Lower back, triple-peaked heel strike (strong 3rd harmonic), normal pace. */
    static Subject lowerBackTriple() {
        return new Subject(
                "lowerback-triple",
                0.50,
                0.62,
                1.75,
                0.3,
                2.6,
                0.85,
                0.1,
                0.95,
                2.1,
                0.45,
                0.2,
                1.5,
                2.5,
                2.0,
                6.0,
                1.0,
                0.0,
                0.03,
                0.03);
    }

    /** The lower-back walkers the step-count sets walk, in their session order, and the waist walker beside them. */
    static java.util.List<Subject> lowerBackSet() {
        return java.util.List.of(
                lowerBackSlow(), lowerBackFast(), lowerBackTriple(), lowerBackShuffle(), waistNormal());
    }

    /** Lower back, short steps at a brisk cadence (about 0.2 g p-p), strong double peak. */
    static Subject lowerBackShuffle() {
        return new Subject(
                "lowerback-shuffle",
                0.45,
                0.52,
                2.0,
                0.75,
                0.6,
                0.2,
                1.0,
                1.0,
                2.1,
                0.5,
                0.8,
                1.0,
                1.5,
                1.5,
                11.0,
                -2.0,
                1.0,
                0.03,
                0.04);
    }

    /** The same subject with the pelvis yaw oscillation set to {@code deg} (sensitivity runs). */
    Subject withYawOsc(double deg) {
        return varied(v -> v.yawOscDeg = deg);
    }

    /** The same subject with another mounting tilt (sensitivity runs). */
    Subject withMountTilt(double pitchDeg, double rollDeg) {
        return varied(v -> {
            v.mountPitchDeg = pitchDeg;
            v.mountRollDeg = rollDeg;
        });
    }

    /** The same subject with another mounting yaw (sensitivity runs). */
    Subject withMountYaw(double deg) {
        return varied(v -> v.mountYawDeg = deg);
    }

    /** The same subject with no pitch/roll oscillation (sensitivity runs). */
    Subject withoutTiltOsc() {
        return withTiltOsc(0, 0);
    }

    /** The same subject with its stride-periodic pitch and roll swings set (sensitivity runs). */
    Subject withTiltOsc(double pitchDeg, double rollDeg) {
        return varied(v -> {
            v.pitchOscDeg = pitchDeg;
            v.rollOscDeg = rollDeg;
        });
    }

    /** The same subject with the horizontal walking accelerations scaled (sensitivity runs). */
    Subject withSway(double factor) {
        return varied(v -> {
            v.fwd = fwd * factor;
            v.lat = lat * factor;
        });
    }

    /** The same subject with its step-to-step scatter and left/right asymmetry set (sensitivity runs). */
    Subject withGaitScatter(double scatter, double asym) {
        return varied(v -> {
            v.scatter = scatter;
            v.asym = asym;
        });
    }

    /** This subject with {@code change} made to its values: the with-methods' one copy of the record. */
    private Subject varied(Consumer<Values> change) {
        Values v = new Values(this);
        change.accept(v);
        return v.subject();
    }

    /** A subject's values, some of them to be changed ({@link #varied}). */
    private static final class Values {
        String name;
        double k, stepLength, cadence, h2, p2, h3, p3, fwd, pf, lat, pl;
        double pitchOscDeg, rollOscDeg, yawOscDeg, mountPitchDeg, mountRollDeg, mountYawDeg, scatter, asym;

        Values(Subject s) {
            name = s.name;
            k = s.k;
            stepLength = s.stepLength;
            cadence = s.cadence;
            h2 = s.h2;
            p2 = s.p2;
            h3 = s.h3;
            p3 = s.p3;
            fwd = s.fwd;
            pf = s.pf;
            lat = s.lat;
            pl = s.pl;
            pitchOscDeg = s.pitchOscDeg;
            rollOscDeg = s.rollOscDeg;
            yawOscDeg = s.yawOscDeg;
            mountPitchDeg = s.mountPitchDeg;
            mountRollDeg = s.mountRollDeg;
            mountYawDeg = s.mountYawDeg;
            scatter = s.scatter;
            asym = s.asym;
        }

        Subject subject() {
            return new Subject(
                    name,
                    k,
                    stepLength,
                    cadence,
                    h2,
                    p2,
                    h3,
                    p3,
                    fwd,
                    pf,
                    lat,
                    pl,
                    pitchOscDeg,
                    rollOscDeg,
                    yawOscDeg,
                    mountPitchDeg,
                    mountRollDeg,
                    mountYawDeg,
                    scatter,
                    asym);
        }
    }
}
