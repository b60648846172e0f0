package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.core.step.StepFixtures.ext;
import static org.netconsole.core.step.StepFixtures.standing;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Issue 12 section 3, as a real post-stroke lower back shows it (UNISS-UNIGE S029, docs/ACCURACY.md "Branch gait5"):
 * the pelvis sways over each stance foot, so consecutive heel strikes alternate side in ay; midway through the walk
 * the paretic foot's heel strikes weaken under rule (a)'s threshold while keeping the stride's rhythm, and every
 * other step was lost (the steps found two periods apart, all on the strong foot's side).
 */
class SwayStepsTest {
    private static final double RATE = 30;
    private static final int PERIOD = 18; // 0.6 s steps

    /** An extremum with forward acceleration {@code ax} (the trunk's sagittal tilt). */
    private static Extremum leaning(boolean max, int tick, double ax, double az, double ay) {
        return new Extremum(max, tick, tick, ax, ay, az, 20, 0, 45);
    }

    /**
     * 12 steps with both feet's heel strikes strong, then 17 whose paretic heel strikes (every other one) rise only to
     * {@code pareticAz} above g with their sway at {@code pareticAy} (the strong foot sways at +0.8 m/s^2) and their
     * forward acceleration at {@code pareticAx}.
     */
    private static List<Extremum> pareticWalk(double pareticAz, double pareticAy, double pareticAx) {
        List<Extremum> c = new ArrayList<>(standing(0, 60, 3));
        int t0 = 66;
        for (int i = 0; i < 29; i++) {
            int t = t0 + PERIOD * i;
            boolean strong = i % 2 == 0;
            double maxAz = strong ? 1.5 : i < 12 ? 1.0 : pareticAz;
            double minAz = strong ? -1.5 : -0.9;
            boolean weak = !strong && i >= 12;
            c.add(leaning(true, t, weak ? pareticAx : 0, Extremum.G + maxAz, strong ? 0.8 : weak ? pareticAy : -0.8));
            c.add(ext(false, t + PERIOD / 2, Extremum.G + minAz, 0));
        }
        c.addAll(standing(t0 + PERIOD * 29, t0 + PERIOD * 29 + 120, 4));
        return c;
    }

    @Test
    void aWeakHeelStrikeSwayingToTheOtherSideInTheStridesRhythmIsAStep() {
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(pareticWalk(-0.3, -0.8, 0.5), RATE);
        assertThat(s.count()).isEqualTo(29);
        for (int k = 1; k < s.count(); k++) {
            assertThat(s.maxima().get(k).tick() - s.maxima().get(k - 1).tick())
                    .as("step " + k)
                    .isEqualTo(PERIOD);
        }
    }

    @Test
    void aBumpSwayingToTheSameSideIsNoStep() {
        // the pelvis stays over the strong foot: a second bump of its stance, not a step of the other foot
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(pareticWalk(-0.3, 0.8, 0.5), RATE);
        assertThat(s.count()).isEqualTo(21);
    }

    @Test
    void aBumpWithTheTrunkBentIsNoStep() {
        // 36 deg of sagittal tilt against the steps' 0: the trunk bending (sitting down, reaching), not a heel strike
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(pareticWalk(-0.3, -0.8, 7.0), RATE);
        assertThat(s.count()).isEqualTo(21);
    }
    /**
     * A walk whose heel strikes sway little (+-0.1 m/s^2, 10 mg: a real post-stroke lower back, UNISS-UNIGE S025,
     * median alternation 24 mg) and one weak heel strike in the middle swaying {@code weakAy}: the sway's scale is at
     * least {@link SwaySteps#MIN_ALTERNATION}, so a bout with little sway still shows a step on the other side.
     */
    private static List<Extremum> faintSwayWalk(double weakAy) {
        List<Extremum> c = new ArrayList<>(standing(0, 60, 3));
        int t0 = 66;
        for (int i = 0; i < 29; i++) {
            int t = t0 + PERIOD * i;
            boolean weak = i == 15;
            c.add(ext(true, t, Extremum.G + (weak ? -0.3 : 1.5), weak ? weakAy : i % 2 == 0 ? 0.1 : -0.1));
            c.add(ext(false, t + PERIOD / 2, Extremum.G + (weak ? -0.9 : -1.5), 0));
        }
        c.addAll(standing(t0 + PERIOD * 29, t0 + PERIOD * 29 + 120, 4));
        return c;
    }

    @Test
    void aWalkWithLittleSwayStillGetsTheStepSwayingToTheOtherSide() {
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(faintSwayWalk(-0.5), RATE);
        assertThat(s.count()).isEqualTo(29);
    }

    @Test
    void aWalkWithLittleSwayGetsNoStepSwayingToTheSameSide() {
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(faintSwayWalk(0.15), RATE);
        assertThat(s.count()).isEqualTo(28);
    }
}
