package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Issue 12 section 3, as a real post-stroke lower back shows it (UNISS-UNIGE S024, docs/ACCURACY.md "Branch gait7"):
 * for a stretch of the walk each stride shows one heel strike of walking size, a few small wiggles, the paretic heel
 * strike rising a little above its own minimum but not above rule (a)'s threshold, and a deep minimum 1.17 s after
 * the strong heel strike (over {@code maxHalfStepS}): rules (a)-(c) pair nothing there, and every step of the stretch
 * was lost.
 */
class StrideStepsTest {
    private static final double RATE = 30;
    private static final int PERIOD = 26; // 0.87 s steps

    private static Extremum ext(boolean max, int tick, double az) {
        return new Extremum(max, tick, tick, 0, 0, az, 20, 0, 45);
    }

    private static List<Extremum> standing(int from, int to, long seed) {
        Random rnd = new Random(seed);
        List<Extremum> out = new ArrayList<>();
        boolean max = true;
        for (int t = from; t < to; t += 2 + rnd.nextInt(3)) {
            out.add(ext(max, t, Extremum.G + (max ? 1 : -1) * Math.abs(0.02 * rnd.nextGaussian())));
            max = !max;
        }
        return out;
    }

    /** {@code n} steps with both heel strikes strong from tick t; returns the tick after them. */
    private static int steps(List<Extremum> c, int t, int n) {
        for (int i = 0; i < n; i++, t += PERIOD) {
            c.add(ext(true, t, Extremum.G + 1.2));
            c.add(ext(false, t + PERIOD / 2, Extremum.G - 1.2));
        }
        return t;
    }

    /**
     * One stride from tick t lasting {@code stride} ticks: the strong heel strike {@code top} above g, two wiggles, the
     * paretic heel strike one step later rising 0.2 m/s^2 above its own minimum, and the deep minimum {@code deep}
     * below g {@code deepAfter} ticks after the strong heel strike.
     */
    private static void stride(List<Extremum> c, int t, int stride, int deepAfter, double top, double deep) {
        c.add(ext(true, t, Extremum.G + top));
        c.add(ext(false, t + 3, Extremum.G));
        c.add(ext(true, t + 5, Extremum.G + 0.05));
        c.add(ext(false, t + 8, Extremum.G - 0.1));
        c.add(ext(true, t + stride / 2, Extremum.G + 0.1));
        c.add(ext(false, t + deepAfter, Extremum.G - deep));
    }

    /** 12 steps, {@code strides} strides as above, 10 steps; standing before and after. */
    private static List<Extremum> walk(int strides, int stride, int deepAfter, double top, double deep) {
        List<Extremum> c = new ArrayList<>(standing(0, 60, 3));
        int t = steps(c, 66, 12);
        for (int i = 0; i < strides; i++, t += stride) {
            stride(c, t, stride, deepAfter, top, deep);
        }
        t = steps(c, t, 10);
        c.addAll(standing(t, t + 120, 4));
        return c;
    }

    private static DetectedSteps detect(List<Extremum> c) {
        return new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
    }

    /** Maxima ticks of the detected steps. */
    private static List<Integer> heelStrikes(DetectedSteps s) {
        List<Integer> out = new ArrayList<>();
        s.maxima().forEach(x -> out.add(x.tick()));
        return out;
    }

    @Test
    void aStrideWhoseMinimumComesAfterTheNextHeelStrikeIsTwoSteps() {
        // 12 strides, the deep minimum 1.17 s after the strong heel strike: before, 29 steps of 46
        DetectedSteps s = detect(walk(12, 2 * PERIOD, 35, 1.0, 1.3));
        List<Integer> found = heelStrikes(s);
        int first = 66 + 12 * PERIOD;
        // the bout edges judge the last two strides, where the walk's strong steps resume, as the next bout's start
        for (int i = 0; i < 20; i++) {
            assertThat(found).as("step " + i + " of the strides").contains(first + i * PERIOD);
        }
        assertThat(s.count()).isEqualTo(42);
        assertThat(s.candidates()).isEqualTo(2L * s.count() + s.rejectedTotal());
    }

    @Test
    void aSlowedStepIsOneStep() {
        // each stride lasts 1.5 step periods: a slowed single step (into a turn, a hesitation), not two at the beat
        DetectedSteps s = detect(walk(12, 39, 35, 1.0, 1.3));
        assertThat(heelStrikes(s)).doesNotContain(66 + 12 * PERIOD + 19 + 3 * 39);
    }

    @Test
    void aStrideSwingingUnderTheWalksStepsIsNoWalking() {
        // a sway of 0.9 m/s^2 peak to peak against the walk's 2.4 (a fidget, a weight shift): no steps split from it
        DetectedSteps s = detect(walk(12, 2 * PERIOD, 35, 0.4, 0.5));
        assertThat(heelStrikes(s)).doesNotContain(66 + 12 * PERIOD + PERIOD + 3 * 2 * PERIOD);
    }
}
