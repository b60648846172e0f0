package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.core.step.StepFixtures.ext;
import static org.netconsole.core.step.StepFixtures.standing;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Issue 12 section 3, as the held-out Felius "average" walk (after a stroke, 3.0 s strides, docs/ACCURACY.md "Branch
 * gait8") shows it: each stride's vertical acceleration holds four bumps of walking size (a braking heel strike,
 * push-offs, the other foot brought alongside), all passing rules (a)-(c); only the lateral sway, once over each stance
 * foot, repeats once a stride.
 */
class SwayStrideTest {
    private static final double RATE = 30;

    /**
     * {@code strides} strides of {@code strideTicks}, each with {@code bumps} bumps swinging 1.6 m/s^2 at uneven
     * spacing (or 2, evenly), the lateral acceleration swaying 0.8 m/s^2 with period {@code swayPeriodTicks}.
     */
    private static List<Extremum> walk(int strides, int strideTicks, int bumps, double swayPeriodTicks) {
        List<Extremum> c = new ArrayList<>(standing(0, 60, 3));
        int t0 = 66;
        double[] at = bumps == 4 ? new double[] {0, 0.22, 0.47, 0.73} : new double[] {0, 0.5};
        for (int s = 0; s < strides; s++) {
            for (double f : at) {
                int t = t0 + s * strideTicks + (int) Math.round(f * strideTicks);
                c.add(ext(true, t, Extremum.G + 0.8, 0.8 * Math.sin(2 * Math.PI * t / swayPeriodTicks)));
                int m = t + 5;
                c.add(ext(false, m, Extremum.G - 0.8, 0.8 * Math.sin(2 * Math.PI * m / swayPeriodTicks)));
            }
        }
        int end = t0 + strides * strideTicks;
        c.addAll(standing(end, end + 120, 4));
        return c;
    }

    private static DetectedSteps detect(List<Extremum> c) {
        return new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
    }

    @Test
    void fourBumpsToAStrideTheSwayRepeatsOnceAreTwoSteps() {
        // 12 strides of 3.0 s: 48 bumps, 2 x 12 footsteps (one over the span's 11 strides and the last stride's start)
        DetectedSteps s = detect(walk(12, 90, 4, 90));
        assertThat(s.count()).isBetween(22, 25);
        for (int k = 1; k < s.count(); k++) {
            assertThat(s.maxima().get(k).tick() - s.maxima().get(k - 1).tick())
                    .as("step " + k)
                    .isGreaterThanOrEqualTo(10);
        }
    }

    @Test
    void aWalkWhoseSwayRepeatsEveryTwoStepsIsLeftAlone() {
        // the same bumps, swaying to the other side at each: 48 steps of a fast shuffle, not a slow walk's bumps
        assertThat(detect(walk(12, 90, 4, 45)).count()).isEqualTo(48);
        // an ordinary walk: 0.6 s steps, the sway repeating every two
        assertThat(detect(walk(20, 36, 2, 36)).count()).isEqualTo(40);
    }
}
