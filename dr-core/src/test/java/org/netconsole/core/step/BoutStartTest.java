package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.core.step.StepFixtures.ext;
import static org.netconsole.core.step.StepFixtures.standing;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Issue 12 section 3, no steps while standing before the walk, as the widened real lower backs show it (docs/ACCURACY.md
 * "Branch gait8"): a lone weight shift or standing up 2 s before the walk (UNISS S011, mobgap HA001), and a
 * Parkinsonian walk that takes five steps to reach its walking swing behind a faint weight shift (UNISS S020).
 */
class BoutStartTest {
    private static final double RATE = 30;
    private static final int PERIOD = 18; // 0.6 s steps

    /** A pair from tick t: maximum {@code up} above g, minimum {@code down} below it, half a step later. */
    private static void pair(List<Extremum> c, int t, double up, double down) {
        c.add(ext(true, t, Extremum.G + up, 0));
        c.add(ext(false, t + PERIOD / 2, Extremum.G - down, 0));
    }

    /** {@code n} steps of walking swing (1.6 m/s^2) from tick t; returns the tick after them. */
    private static int walk(List<Extremum> c, int t, int n) {
        for (int i = 0; i < n; i++, t += PERIOD) {
            pair(c, t, 0.8, 0.8);
        }
        return t;
    }

    private static int count(List<Extremum> c) {
        return new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE).count();
    }

    /** Standing, a lone pair swinging {@code up + down}, {@code gap} ticks of standing, 20 steps, standing. */
    private static List<Extremum> lonePairBefore(double up, double down, int gap) {
        List<Extremum> c = new ArrayList<>(standing(0, 60, 3));
        pair(c, 60, up, down);
        int t = 60 + PERIOD / 2 + 3;
        c.addAll(standing(t, t + gap, 5));
        t = walk(c, t + gap + 3, 20);
        c.addAll(standing(t, t + 120, 4));
        return c;
    }

    @Test
    void aLonePairBeforeTheWalkIsNoStep() {
        assertThat(count(lonePairBefore(0.3, 0.3, 60))).as("a weight shift").isEqualTo(20);
        assertThat(count(lonePairBefore(3.0, 3.0, 60))).as("standing up").isEqualTo(20);
    }

    @Test
    void oneOrTwoStepsAfterTheWalkHasBegunStay() {
        // 20 steps, 10 s standing, two steps of walking size, 10 s standing, 20 steps: the two are steps
        // (repositioning)
        List<Extremum> c = new ArrayList<>(standing(0, 60, 3));
        int t = walk(c, 66, 20);
        c.addAll(standing(t, t + 300, 6));
        t = walk(c, t + 303, 2);
        c.addAll(standing(t, t + 300, 7));
        t = walk(c, t + 303, 20);
        c.addAll(standing(t, t + 120, 4));
        assertThat(count(c)).isEqualTo(42);
    }

    @Test
    void aFaintWeightShiftBeforeASlowlyGrowingWalkIsNoStep() {
        // a faint bump (rise 0.25 of the walk's heel strikes) one step period before five steps that grow from 0.5 to
        // 0.9 m/s^2 (under 0.6 of the walk's 1.6, all rising 0.3 or more), then the walk
        List<Extremum> c = new ArrayList<>(standing(0, 60, 3));
        pair(c, 66, 0.2, 0.3);
        int t = 66 + PERIOD;
        for (int i = 0; i < 5; i++, t += PERIOD) {
            pair(c, t, 0.3 + 0.05 * i, 0.2 + 0.05 * i);
        }
        t = walk(c, t, 20);
        c.addAll(standing(t, t + 120, 4));
        assertThat(count(c)).isEqualTo(25);
    }
}
