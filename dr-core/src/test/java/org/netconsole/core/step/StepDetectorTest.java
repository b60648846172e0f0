package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class StepDetectorTest {
    private static final double RATE = 30;

    /** Candidate extrema of a sinusoid of the given half-swing around g, plus small double peaks. */
    private static List<Extremum> walk(int steps, double stepHz, double halfSwing, double startS, boolean doublePeaks) {
        List<Extremum> out = new ArrayList<>();
        double period = RATE / stepHz;
        for (int i = 0; i < steps; i++) {
            int t = (int) Math.round(startS * RATE + i * period);
            out.add(ext(true, t, Extremum.G + halfSwing));
            if (doublePeaks) {
                out.add(ext(false, t + 1, Extremum.G + 0.8 * halfSwing));
                out.add(ext(true, t + 2, Extremum.G + 0.9 * halfSwing));
            }
            out.add(ext(false, (int) Math.round(t + period / 2), Extremum.G - halfSwing));
        }
        return out;
    }

    private static Extremum ext(boolean max, int tick, double az) {
        return new Extremum(max, tick, tick, 0, 0, az, 20, 0, 45);
    }

    private static List<Extremum> standing(double fromS, double toS, double noise, long seed) {
        Random rnd = new Random(seed);
        List<Extremum> out = new ArrayList<>();
        boolean max = true;
        for (int t = (int) (fromS * RATE); t < toS * RATE; t += 2 + rnd.nextInt(3)) {
            out.add(ext(max, t, Extremum.G + (max ? 1 : -1) * Math.abs(noise * rnd.nextGaussian())));
            max = !max;
        }
        return out;
    }

    @Test
    void slowLowAmplitudeAndFastHighAmplitudeWalkersAreBothCounted() {
        StepDetector d = new StepDetector(DetectorSettings.DEFAULTS);
        assertThat(d.detect(walk(40, 1.2, 0.3, 0, false), RATE).count()).isEqualTo(40);
        assertThat(d.detect(walk(40, 2.4, 4.0, 0, true), RATE).count()).isEqualTo(40);
    }

    @Test
    void doublePeaksAreRejectedByAlternation() {
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(walk(30, 2.0, 2.5, 0, true), RATE);
        assertThat(s.count()).isEqualTo(30);
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 60);
        assertThat(s.rejected().get(RejectReason.THRESHOLD) + s.rejected().get(RejectReason.ALTERNATION)).isEqualTo(60);
    }

    @Test
    void noiseWhileStandingMakesNoSteps() {
        List<Extremum> c = new ArrayList<>(walk(20, 1.8, 2.0, 0, false));
        c.addAll(standing(12, 60, 0.04, 2));
        c.addAll(walk(20, 1.8, 2.0, 61, false));
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
        assertThat(s.count()).isEqualTo(40);
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 80); // every standing candidate
        assertThat(new StepDetector(DetectorSettings.DEFAULTS).detect(standing(0, 120, 0.04, 3), RATE).count()).isZero();
    }

    @Test
    void minimumPeriodStopsOneStepCountingTwice() {
        List<Extremum> c = walk(20, 1.5, 2.0, 0, false);
        // a second, equally strong, max/min pair 3 samples after each real one
        List<Extremum> noisy = new ArrayList<>();
        for (int i = 0; i < c.size(); i += 2) {
            Extremum mx = c.get(i);
            Extremum mn = c.get(i + 1);
            noisy.add(mx);
            noisy.add(ext(false, mx.tick() + 2, mn.az()));
            noisy.add(ext(true, mx.tick() + 4, mx.az()));
            noisy.add(mn);
        }
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(noisy, RATE);
        assertThat(s.count()).isBetween(19, 21);
        assertThat(s.rejected().get(RejectReason.MIN_PERIOD) + s.rejected().get(RejectReason.ALTERNATION)).isGreaterThan(15);
    }

    @Test
    void aBoutStartsAfreshAfterAStop() {
        // the first bout ends on a strong maximum with no minimum; the second starts with a weaker one
        List<Extremum> c = new ArrayList<>(walk(10, 1.8, 2.5, 0, false));
        c.add(ext(true, (int) (6.0 * RATE), Extremum.G + 3.0));
        c.addAll(standing(6.5, 20, 0.03, 5));
        c.addAll(walk(10, 1.8, 0.6, 21, false));
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
        assertThat(s.count()).isEqualTo(20);
        assertThat(s.rejected().get(RejectReason.UNPAIRED)).isEqualTo(1);
    }

    @Test
    void lostLinesDoNotTeachTheDetectorHalfTheCadence() {
        // a harsh link loses both lines of every other step for a while: each such hole looks like one step
        // period twice as long. Learnt as the cadence, half of it becomes rule (b)'s minimum and, with the
        // usual step-time jitter, rejects every other real step from then on (a lock-in seen on a 3-lap
        // harsh capture: 24 steps lost over 30 s with all lines received).
        Random rnd = new Random(7);
        double period = RATE / 1.85;
        List<Extremum> out = new ArrayList<>();
        for (int i = 0; i < 80; i++) {
            if (i >= 10 && i < 24 && i % 2 == 0) {
                continue; // both lines of this step lost
            }
            int t = (int) Math.round(i * period + rnd.nextGaussian());
            out.add(ext(true, t, Extremum.G + 1.8));
            out.add(ext(false, (int) Math.round(t + period / 2 + 0.5 * rnd.nextGaussian()), Extremum.G - 1.8));
        }
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(out, RATE);
        long after = s.maxima().stream().filter(e -> e.tick() > 24.5 * period).count();
        assertThat(after).isEqualTo(55);
        assertThat(s.count()).isEqualTo(73);
    }
}
