package org.netconsole.core.disturbance;

import java.util.List;

/**
 * The magnetic disturbances of one reconstruction ({@link DisturbanceCheck}).
 *
 * @param judged           received steps judged (0: too few steps for a reference, nothing judged)
 * @param referenceFieldUt the session's calibrated field magnitude, median over its steps, microtesla
 * @param referenceDipDeg  the session's dip angle, median, degrees
 * @param fieldNoiseUt     robust standard deviation of the steps' field magnitude
 * @param dipNoiseDeg      robust standard deviation of the steps' dip
 * @param fieldThresholdUt departure of the magnitude that makes a step disturbed
 * @param dipThresholdDeg  departure of the dip that makes a step disturbed
 * @param spans            runs of disturbed steps, in time order
 */
public record DisturbanceReport(
        int judged,
        double referenceFieldUt,
        double referenceDipDeg,
        double fieldNoiseUt,
        double dipNoiseDeg,
        double fieldThresholdUt,
        double dipThresholdDeg,
        List<Span> spans) {
    public DisturbanceReport {
        spans = List.copyOf(spans);
    }

    /**
     * One run of disturbed steps.
     *
     * @param firstStep    index of its first step in the trajectory (0-based)
     * @param lastStep     index of its last step
     * @param fromS        time of its first step, s since the session started
     * @param toS          time of its last step
     * @param worstFieldUt the largest departure of the field magnitude in it, signed, microtesla
     * @param worstDipDeg  the largest departure of the dip, signed, degrees
     * @param bridged      its headings were bridged from the undisturbed steps around it
     * @param bridgedSteps how many of its steps: the received ones (inferred steps in it interpolate between
     *                     their bridged neighbours)
     * @param bridge       what became of its bridge, and why when it was not bridged
     * @param turnDeg      the largest turn the accelerometer showed inside it, degrees (NaN: not looked at,
     *                     the bridge failed before)
     */
    public record Span(
            int firstStep,
            int lastStep,
            double fromS,
            double toS,
            double worstFieldUt,
            double worstDipDeg,
            boolean bridged,
            int bridgedSteps,
            DisturbanceCheck.Bridge bridge,
            double turnDeg) {
        public int steps() {
            return lastStep - firstStep + 1;
        }
    }

    /** Steps in disturbed spans. */
    public int disturbedSteps() {
        return spans.stream().mapToInt(Span::steps).sum();
    }

    /** Steps whose heading was bridged. */
    public int bridgedSteps() {
        return spans.stream().mapToInt(Span::bridgedSteps).sum();
    }

    /**
     * The disturbed stretches of the last {@link DisturbanceCheck#apply} into {@code w} over slots with times {@code timeS}:
     * runs of consecutive disturbed slots, with their worst departures.
     */
    public static DisturbanceReport of(DisturbanceCheck.Workspace w, int n, double[] timeS) {
        List<Span> spans = new java.util.ArrayList<>();
        for (int i = 0; i < n; ) {
            if (!w.disturbed[i]) {
                i++;
                continue;
            }
            int j = DisturbanceCheck.runEnd(w.disturbed, i, n);
            double worstF = 0;
            double worstD = 0;
            int bridged = 0;
            for (int q = i; q <= j; q++) {
                if (Math.abs(w.fieldDevUt[q]) > Math.abs(worstF)) {
                    worstF = w.fieldDevUt[q];
                }
                if (Math.abs(w.dipDevDeg[q]) > Math.abs(worstD)) {
                    worstD = w.dipDevDeg[q];
                }
                bridged += w.bridged[q] ? 1 : 0;
            }
            spans.add(new Span(
                    i,
                    j,
                    timeS[i],
                    timeS[j],
                    worstF,
                    worstD,
                    bridged > 0,
                    bridged,
                    DisturbanceCheck.Bridge.values()[w.note[i]],
                    w.note[i] == DisturbanceCheck.Bridge.OFF.ordinal() ? Double.NaN : w.turnDeg[i]));
            i = j + 1;
        }
        return new DisturbanceReport(
                w.judged,
                w.referenceFieldUt,
                w.referenceDipDeg,
                w.fieldNoiseUt,
                w.dipNoiseDeg,
                DisturbanceCheck.fieldThreshold(w.fieldNoiseUt),
                DisturbanceCheck.dipThreshold(w.dipNoiseDeg),
                spans);
    }
}
