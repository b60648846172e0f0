package org.netconsole.sim.walker;

/**
 * A walker.
 *
 * @param name            label for the truth file
 * @param legLengthM      leg length (paper Table II)
 * @param k               Weinberg K of this subject (paper Table II: 0.50..0.57)
 * @param cadenceHz       steps per second at normal pace (normal walking: 1.6..2.1 steps/s)
 * @param stepLengthM     step length at normal pace
 * @param stepLengthCv    step-to-step coefficient of variation of the true step length
 *                        (healthy adults: 2..4 %)
 * @param stepTimeCv      step-to-step coefficient of variation of the step time (healthy adults: 1..3 %)
 * @param weinbergScatter per-step relative scatter of the Weinberg model:
 *                        {@code K*(Amax-Amin)^(1/4) = true length * (1 + e)}, e ~ N(0, weinbergScatter)
 * @param placement       where the NavMote is worn
 * @param fastPaceBias    relative error of the Weinberg estimate per unit of pace above normal
 *                        (paper Table III: with the same K, fast walks come out 2..3 % short for all
 *                        three subjects, slow walks show no consistent bias; -0.08 per unit pace gives
 *                        -2.4 % at 1.3x normal speed)
 */
public record Subject(
        String name,
        double legLengthM,
        double k,
        double cadenceHz,
        double stepLengthM,
        double stepLengthCv,
        double stepTimeCv,
        double weinbergScatter,
        Placement placement,
        double fastPaceBias) {
    public Subject {
        if (!(k > 0.2 && k < 1.5)) {
            throw new IllegalArgumentException("Weinberg K " + k + " is implausible (paper: 0.50..0.57)");
        }
        if (!(cadenceHz >= 0.8 && cadenceHz <= 3.0)) {
            throw new IllegalArgumentException("cadence " + cadenceHz + " steps/s is outside 0.8..3.0");
        }
        if (!(stepLengthM >= 0.2 && stepLengthM <= 1.3)) {
            throw new IllegalArgumentException("step length " + stepLengthM + " m is outside 0.2..1.3");
        }
        if (stepLengthCv < 0
                || stepTimeCv < 0
                || weinbergScatter < 0
                || stepLengthCv > 0.2
                || stepTimeCv > 0.2
                || weinbergScatter > 0.2) {
            throw new IllegalArgumentException("variability parameters must be in 0..0.2");
        }
    }

    /**
     * One of the paper's Table II subjects ("A", "B" or "C"). Step length at normal pace is taken as
     * 0.70 x leg length and cadence as 1.9 steps/s scaled by sqrt(1 m / leg) (pendulum scaling),
     * which gives the usual 1.3..1.4 m/s preferred walking speed.
     */
    public static Subject tableII(String id) {
        double leg;
        double k;
        switch (id.toUpperCase()) {
            case "A" -> {
                leg = 0.94;
                k = 0.50;
            }
            case "B" -> {
                leg = 1.06;
                k = 0.55;
            }
            case "C" -> {
                leg = 1.08;
                k = 0.57;
            }
            default -> throw new IllegalArgumentException("Table II has subjects A, B and C, not " + id);
        }
        return new Subject(
                id.toUpperCase(),
                leg,
                k,
                1.9 * Math.sqrt(1.0 / leg),
                0.70 * leg,
                0.03,
                0.02,
                0.03,
                Placement.WAIST,
                -0.08);
    }

    public Subject withK(double newK) {
        return new Subject(
                name,
                legLengthM,
                newK,
                cadenceHz,
                stepLengthM,
                stepLengthCv,
                stepTimeCv,
                weinbergScatter,
                placement,
                fastPaceBias);
    }

    public Subject withPlacement(Placement p) {
        return new Subject(
                name,
                legLengthM,
                k,
                cadenceHz,
                stepLengthM,
                stepLengthCv,
                stepTimeCv,
                weinbergScatter,
                p,
                fastPaceBias);
    }

    public Subject withCadence(double hz) {
        return new Subject(
                name,
                legLengthM,
                k,
                hz,
                stepLengthM,
                stepLengthCv,
                stepTimeCv,
                weinbergScatter,
                placement,
                fastPaceBias);
    }

    public Subject withStepLength(double m) {
        return new Subject(
                name, legLengthM, k, cadenceHz, m, stepLengthCv, stepTimeCv, weinbergScatter, placement, fastPaceBias);
    }

    /** Relative error of K * (Amax - Amin)^(1/4) against the true step length at this pace. */
    public double weinbergBias(double pace) {
        return fastPaceBias * Math.max(0, pace - 1);
    }

    /** Normal walking speed in m/s. */
    public double speed() {
        return cadenceHz * stepLengthM;
    }
}
