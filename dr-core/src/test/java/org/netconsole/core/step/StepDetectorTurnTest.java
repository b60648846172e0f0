package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The turn bridge and the bout ends (docs/DEAD_RECKONING.md section 2). */
class StepDetectorTurnTest {
    private static final double RATE = 30;
    /** Horizontal and vertical geomagnetic field, microtesla (about 66 deg inclination). */
    private static final double H = 20;

    private static final double V = 45;
    /**
     * Standing: sigma of the 8-sample mean, m/s^2 (1.7 mg): a 5 mg rms accelerometer; the independent generator's
     * 4 mg sensor gives 1.4 mg. The floors are set for this (docs/DEAD_RECKONING.md section 2).
     */
    private static final double NOISE = 0.017;

    /** A sensor held level, heading h: the horizontal field turns the other way in the body frame. */
    private static Extremum ext(boolean max, double tS, double az, double headingDeg) {
        int tick = (int) Math.round(tS * RATE);
        double h = Math.toRadians(headingDeg);
        return new Extremum(max, tick, tick, 0, 0, az, H * Math.cos(h), -H * Math.sin(h), V);
    }

    /** Steps at a cadence and half-swing; heading going linearly from h0 to h1 over them. Returns the end time. */
    private static double walk(
            List<Extremum> out, double t, int steps, double stepHz, double halfSwing, double h0, double h1) {
        double p = 1 / stepHz;
        for (int i = 0; i < steps; i++) {
            double h = h0 + (h1 - h0) * (i + 0.5) / steps;
            out.add(ext(true, t, Extremum.G + halfSwing, h));
            out.add(ext(false, t + p / 2, Extremum.G - halfSwing, h));
            t += p;
        }
        return t;
    }

    /** Standing: extrema every 2-4 samples at the 8-sample-mean noise of a few-mg sensor. */
    private static double stand(List<Extremum> out, double t, double seconds, double noise, double heading, long seed) {
        Random rnd = new Random(seed);
        boolean max = true;
        double end = t + seconds;
        for (t += 0.1; t < end; t += (2 + rnd.nextInt(3)) / RATE) {
            out.add(ext(max, t, Extremum.G + (max ? 1 : -1) * Math.abs(noise * rnd.nextGaussian()), heading));
            max = !max;
        }
        return end;
    }

    private static final DetectorSettings RULES_ONLY = DetectorSettings.builder()
            .turnBridge(0, 60, 1.7, 0.02)
            .boutEnds(0, 0.08)
            .build();
    private static final DetectorSettings BRIDGE_ONLY =
            DetectorSettings.builder().boutEnds(0, 0.08).build();

    /** 12 steps, a U-turn of 4 short slow steps (12 mg half-swing, below the 15 mg floor), 12 steps back. */
    private static List<Extremum> uTurn(double turnHeadingDeg) {
        List<Extremum> c = new ArrayList<>();
        double t = walk(c, 1.0, 12, 2.0, 2.0, 0, 0);
        t = walk(c, t, 4, 1.6, 0.12, 0, turnHeadingDeg);
        walk(c, t, 12, 2.0, 2.0, turnHeadingDeg, turnHeadingDeg);
        return c;
    }

    @Test
    void aUTurnWalkedInShortStepsIsCountedNotReadAsAStop() {
        List<Extremum> c = uTurn(180);
        assertThat(new StepDetector(RULES_ONLY).detect(c, RATE).count())
                .as("rules (a)-(c) alone")
                .isEqualTo(24);
        DetectedSteps s = new StepDetector(BRIDGE_ONLY).detect(c, RATE);
        assertThat(s.count()).isEqualTo(28);
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 2L * s.count());
        assertThat(new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE).count())
                .isEqualTo(28);
    }

    @Test
    void lowSwingRhythmWithoutAHeadingTurnIsNotBridged() {
        assertThat(new StepDetector(BRIDGE_ONLY).detect(uTurn(0), RATE).count()).isEqualTo(24);
        assertThat(new StepDetector(BRIDGE_ONLY).detect(uTurn(40), RATE).count())
                .isEqualTo(24);
    }

    @Test
    void aTurnOffTheCadenceIsNotBridged() {
        List<Extremum> c = new ArrayList<>();
        double t = walk(c, 1.0, 12, 2.0, 2.0, 0, 0);
        t = walk(c, t, 2, 0.9, 0.12, 0, 180); // 1.1 s periods: more than twice the walking's 0.5 s
        walk(c, t, 12, 2.0, 2.0, 180, 180);
        assertThat(new StepDetector(BRIDGE_ONLY).detect(c, RATE).count()).isEqualTo(24);
    }

    @Test
    void standingWhileTurningBetweenBoutsAddsNoSteps() {
        for (long seed = 1; seed <= 20; seed++) {
            List<Extremum> c = new ArrayList<>();
            double t = walk(c, 1.0, 12, 2.0, 2.0, 0, 0);
            t = stand(c, t, 3.0, NOISE, 0, seed);
            t = stand(c, t, 3.0, NOISE, 180, seed + 100); // turned on the spot between two noise spans
            walk(c, t, 12, 2.0, 2.0, 180, 180);
            assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                            .detect(c, RATE)
                            .count())
                    .as("seed %d", seed)
                    .isEqualTo(24);
        }
    }

    @Test
    void slowingIntoAStopCountsTheLastShortSteps() {
        List<Extremum> c = new ArrayList<>();
        double t = walk(c, 1.0, 12, 2.0, 2.0, 0, 0);
        t = walk(c, t, 2, 1.8, 0.08, 0, 0); // gait termination: 16 mg peak-to-peak, below rule (a)
        stand(c, t, 5.0, NOISE, 0, 7);
        assertThat(new StepDetector(RULES_ONLY).detect(c, RATE).count()).isEqualTo(12);
        assertThat(new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE).count())
                .isEqualTo(14);
    }

    @Test
    void boutEndsDoNotFollowStandingNoise() {
        for (long seed = 1; seed <= 20; seed++) {
            List<Extremum> c = new ArrayList<>();
            double t = stand(c, 0, 5.0, NOISE, 0, seed);
            t = walk(c, t, 12, 2.0, 2.0, 0, 0);
            stand(c, t, 10.0, NOISE, 0, seed + 50);
            assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                            .detect(c, RATE)
                            .count())
                    .as("seed %d", seed)
                    .isEqualTo(12);
        }
    }

    /** Gait initiation: the pelvis drops before the first heel strike; that deep minimum has no maximum of its own. */
    @Test
    void theOnsetMinimumBeforeTheFirstHeelStrikeIsNoStep() {
        for (long seed = 1; seed <= 20; seed++) {
            List<Extremum> c = new ArrayList<>();
            double t = stand(c, 0, 5.0, NOISE, 0, seed);
            if (c.get(c.size() - 1).max()) {
                c.remove(c.size() - 1);
            }
            c.add(ext(false, t - 0.2, Extremum.G - 1.0, 0));
            c.add(ext(true, t, Extremum.G + 2.0, 0));
            c.add(ext(false, t + 0.25, Extremum.G - 2.0, 0));
            t = walk(c, t + 0.5, 11, 2.0, 2.0, 0, 0);
            stand(c, t, 5.0, NOISE, 0, seed + 50);
            assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                            .detect(c, RATE)
                            .count())
                    .as("seed %d", seed)
                    .isEqualTo(12);
        }
    }

    /**
     * A line lost inside the U-turn: the second pivot step's heel strike. Neither chain reaches across the hole by
     * itself; the hole is two periods of the cadence with lines lost and no more extrema than two steps have, so
     * the bridge crosses it and leaves the lost step to gap compensation (27 of 28 steps here).
     */
    @Test
    void aTurnWithALostHeelStrikeIsStillBridged() {
        List<Extremum> c = uTurn(180);
        c.remove(2 * 12 + 2); // the maximum of the second turn step
        DetectedSteps s = new StepDetector(BRIDGE_ONLY).detect(c, RATE);
        assertThat(s.count()).isEqualTo(27);
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 2L * s.count());
    }

    /** The same with the second pivot step's minimum lost: the chain crosses it to the next heel strike. */
    @Test
    void aTurnWithALostMinimumIsStillBridged() {
        List<Extremum> c = uTurn(180);
        c.remove(2 * 12 + 3); // the minimum of the second turn step
        DetectedSteps s = new StepDetector(BRIDGE_ONLY).detect(c, RATE);
        assertThat(s.count()).isEqualTo(27); // the second turn step's maximum is left an orphan
        assertThat(s.orphans())
                .extracting(Extremum::tick)
                .contains(c.get(2 * 12 + 2).tick());
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 2L * s.count());
    }

    /**
     * A U-turn of 8 pivot steps whose fourth swings like a straight step: rules (a)-(c) make it a lone step with
     * a stop on each side and no cadence of its own, so the bridge takes the far side's bout past it.
     */
    @Test
    void aLoneStepInsideTheTurnDoesNotBlockTheBridge() {
        List<Extremum> c = new ArrayList<>();
        double t = walk(c, 1.0, 12, 2.0, 2.0, 0, 0);
        t = walk(c, t, 3, 1.6, 0.12, 0, 67.5);
        t = walk(c, t, 1, 1.6, 2.0, 67.5, 90);
        t = walk(c, t, 4, 1.6, 0.12, 90, 180);
        walk(c, t, 12, 2.0, 2.0, 180, 180);
        assertThat(new StepDetector(RULES_ONLY).detect(c, RATE).count())
                .as("rules (a)-(c) alone")
                .isEqualTo(25);
        DetectedSteps s = new StepDetector(BRIDGE_ONLY).detect(c, RATE);
        assertThat(s.count()).isEqualTo(32);
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 2L * s.count());
    }
}
