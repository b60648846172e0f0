package org.netconsole.core.step;

/**
 * Step detection knobs (ALGORITHM.md section 2). Thresholds adapt to the signal: an extremum
 * must stand out from the baseline (midway between the median of the last candidate maxima and
 * that of the last candidate minima, which tracks g*cos(tilt) for a tilted sensor) by {@code max(minDelta, relativeThreshold * S)}, where S is
 * the median half-swing (Amax-Amin)/2 of the last steps. A slow walker with a lower-back sensor
 * swings a few tenths of m/s^2 after the 8-sample mean, a fast one several m/s^2, so no single
 * fixed threshold fits both; S is forgotten at every stop, so a new bout starts at the floor.
 *
 * @param minDelta          absolute floor of the threshold, m/s^2. Default 0.15 (about 15 mg): above what
 *                          the 8-sample mean of a standing subject wanders (sensor noise plus sway, a few mg),
 *                          below the smallest swings of a slow walk measured at the lower back.
 * @param relativeThreshold fraction of the recent median half-swing an extremum must reach beyond the
 *                          baseline. Default 0.10: the double peaks that survive the average are far smaller
 *                          than the step's own swing, while the shortened steps of a turn stay above it.
 * @param minPeriodS        least time between two accepted extrema of one kind, s. Default 0.25: walking
 *                          stays below 3 steps/s (paper III-B.3), with margin.
 * @param periodFraction    the minimum period also grows to this fraction of the recent median step
 *                          period (default 0.5), so one step cannot be counted twice at slow cadence.
 * @param maxHalfStepS      a maximum and the minimum that closes its step must be closer than this, s.
 *                          Default 1.0: twice the half-period of a very slow (1 step/s) walk.
 * @param stopMinS          a pause between steps longer than this (and than {@code stopFactor} step periods) is a
 *                          stop, s. Default 1.5.
 * @param stopFactor        default 3 step periods ("a few step periods", ALGORITHM.md section 2).
 * @param baselineWindow    candidates (half maxima, half minima) behind the baseline. Default 16 (about 4 s of walking).
 * @param swingWindow       steps in the running median swing S. Default 8.
 * @param turnMaxS          turn bridge (docs/DEAD_RECKONING.md section 2): longest "stop" between two walking bouts
 *                          that may be a turn walked in short steps, s. Default 8: a U-turn takes a few seconds.
 *                          0 switches the bridge off.
 * @param turnMinDeg        least change of the magnetic heading across the bridged span, deg. Default 60: more than
 *                          sway and the uncalibrated hard/soft iron can fake while standing, less than a corner.
 * @param turnPeriodRatio   each bridged step period, maximum to maximum, between the bout's median period divided
 *                          and multiplied by this; bout-end steps by its square root. Default 1.7 = 1.3^2: cadence
 *                          changes by up to about 30% into the slow-down and as much again into the pivot steps;
 *                          standing noise has no cadence. The window never holds two heel strikes of a turn
 *                          walked slower.
 * @param turnMinSwing      each bridged step's minimum at least this far below both its maxima, m/s^2. Default 0.05
 *                          (5 mg): three times the 8-sample-mean noise of a standing subject (1-1.7 mg rms), below
 *                          the 20-40 mg of a slow lower-back turn step. Not applied where the two chains meet.
 * @param endMaxSteps       bout ends: at most this many steps added at each end of a walking bout where rule (a)
 *                          ended it early (gait termination and initiation take one to three). Default 3; 0: off.
 * @param endMinSwing       their peak-to-peak floor, m/s^2. Default 0.08 (8 mg): higher than the bridge's, as no
 *                          heading cue backs them.
 */
public record DetectorSettings(
        double minDelta,
        double relativeThreshold,
        double minPeriodS,
        double periodFraction,
        double maxHalfStepS,
        double stopMinS,
        double stopFactor,
        int baselineWindow,
        int swingWindow,
        double turnMaxS,
        double turnMinDeg,
        double turnPeriodRatio,
        double turnMinSwing,
        int endMaxSteps,
        double endMinSwing) {
    public static final DetectorSettings DEFAULTS = new Builder().build();

    public DetectorSettings {
        if (!(minDelta >= 0)
                || !(relativeThreshold >= 0 && relativeThreshold < 1)
                || !(minPeriodS >= 0)
                || !(periodFraction >= 0 && periodFraction < 1)
                || !(maxHalfStepS > 0)
                || !(stopMinS > 0)
                || !(stopFactor >= 1)
                || baselineWindow < 1
                || swingWindow < 1
                || !(turnMaxS >= 0)
                || !(turnMinDeg >= 0 && turnMinDeg <= 180)
                || !(turnPeriodRatio >= 1)
                || !(turnMinSwing >= 0)
                || endMaxSteps < 0
                || !(endMinSwing >= 0)) {
            throw new IllegalArgumentException("detector settings out of range: " + this);
        }
    }

    /** A builder holding the defaults. */
    public static Builder builder() {
        return new Builder();
    }

    /** A builder holding these settings. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** Named construction of {@link DetectorSettings}; unset knobs keep their defaults (or the copied settings'). */
    public static final class Builder {
        private double minDelta = 0.15;
        private double relativeThreshold = 0.10;
        private double minPeriodS = 0.25;
        private double periodFraction = 0.5;
        private double maxHalfStepS = 1.0;
        private double stopMinS = 1.5;
        private double stopFactor = 3.0;
        private int baselineWindow = 16;
        private int swingWindow = 8;
        private double turnMaxS = 8.0;
        private double turnMinDeg = 60.0;
        private double turnPeriodRatio = 1.7;
        private double turnMinSwing = 0.05;
        private int endMaxSteps = 3;
        private double endMinSwing = 0.08;

        private Builder() {}

        private Builder(DetectorSettings d) {
            minDelta = d.minDelta;
            relativeThreshold = d.relativeThreshold;
            minPeriodS = d.minPeriodS;
            periodFraction = d.periodFraction;
            maxHalfStepS = d.maxHalfStepS;
            stopMinS = d.stopMinS;
            stopFactor = d.stopFactor;
            baselineWindow = d.baselineWindow;
            swingWindow = d.swingWindow;
            turnMaxS = d.turnMaxS;
            turnMinDeg = d.turnMinDeg;
            turnPeriodRatio = d.turnPeriodRatio;
            turnMinSwing = d.turnMinSwing;
            endMaxSteps = d.endMaxSteps;
            endMinSwing = d.endMinSwing;
        }

        public Builder minDelta(double v) {
            minDelta = v;
            return this;
        }

        public Builder relativeThreshold(double v) {
            relativeThreshold = v;
            return this;
        }

        public Builder minPeriodS(double v) {
            minPeriodS = v;
            return this;
        }

        public Builder periodFraction(double v) {
            periodFraction = v;
            return this;
        }

        public Builder maxHalfStepS(double v) {
            maxHalfStepS = v;
            return this;
        }

        public Builder stopMinS(double v) {
            stopMinS = v;
            return this;
        }

        public Builder stopFactor(double v) {
            stopFactor = v;
            return this;
        }

        public Builder baselineWindow(int v) {
            baselineWindow = v;
            return this;
        }

        public Builder swingWindow(int v) {
            swingWindow = v;
            return this;
        }

        /** The turn bridge's knobs ({@code maxS} 0: no bridge). */
        public Builder turnBridge(double maxS, double minDeg, double periodRatio, double minSwing) {
            turnMaxS = maxS;
            turnMinDeg = minDeg;
            turnPeriodRatio = periodRatio;
            turnMinSwing = minSwing;
            return this;
        }

        /** The bout-end knobs ({@code maxSteps} 0: bouts end where rule (a) ends them). */
        public Builder boutEnds(int maxSteps, double minSwing) {
            endMaxSteps = maxSteps;
            endMinSwing = minSwing;
            return this;
        }

        /** The settings; out-of-range knobs throw {@link IllegalArgumentException}. */
        public DetectorSettings build() {
            return new DetectorSettings(
                    minDelta,
                    relativeThreshold,
                    minPeriodS,
                    periodFraction,
                    maxHalfStepS,
                    stopMinS,
                    stopFactor,
                    baselineWindow,
                    swingWindow,
                    turnMaxS,
                    turnMinDeg,
                    turnPeriodRatio,
                    turnMinSwing,
                    endMaxSteps,
                    endMinSwing);
        }
    }
}
