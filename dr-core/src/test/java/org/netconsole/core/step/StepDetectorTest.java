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

    /**
     * Issue 12 section 2: a step's minimum lost mid-walk leaves two maxima next to each other. The second is the next
     * step's heel strike even when it is the weaker: it pairs with its own minimum, the first is left unpaired (an
     * orphan for gap compensation). Before, alternation kept the stronger and the next step was lost with its
     * neighbour's minimum.
     */
    @Test
    void twoMaximaAcrossALostMinimumKeepTheSecondStep() {
        List<Extremum> c = new ArrayList<>(walk(20, 1.8, 1.5, 0, false));
        c.remove(2 * 9 + 1); // step 9's minimum
        Extremum next = c.get(2 * 9 + 1); // step 10's maximum, weaker than step 9's
        c.set(2 * 9 + 1, ext(true, next.tick(), Extremum.G + 1.2));
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
        assertThat(s.count()).isEqualTo(19);
        assertThat(s.maxima()).extracting(Extremum::tick).contains(next.tick());
        assertThat(s.orphans()).extracting(Extremum::tick).contains(c.get(2 * 9).tick());
    }

    @Test
    void doublePeaksAreRejectedByAlternation() {
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(walk(30, 2.0, 2.5, 0, true), RATE);
        assertThat(s.count()).isEqualTo(30);
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 60);
        assertThat(s.rejected().get(RejectReason.THRESHOLD) + s.rejected().get(RejectReason.ALTERNATION))
                .isEqualTo(60);
    }

    @Test
    void noiseWhileStandingMakesNoSteps() {
        List<Extremum> c = new ArrayList<>(walk(20, 1.8, 2.0, 0, false));
        c.addAll(standing(12, 60, 0.04, 2));
        c.addAll(walk(20, 1.8, 2.0, 61, false));
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
        assertThat(s.count()).isEqualTo(40);
        assertThat(s.rejectedTotal()).isEqualTo(s.candidates() - 80); // every standing candidate
        assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                        .detect(standing(0, 120, 0.04, 3), RATE)
                        .count())
                .isZero();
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
        assertThat(s.rejected().get(RejectReason.MIN_PERIOD) + s.rejected().get(RejectReason.ALTERNATION))
                .isGreaterThan(15);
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

    /**
     * Gait termination: the last heel strike's peak, half a step after the last trough, then the
     * body settles at g (no trough of another stride, the settling minima fail rule a). The closing
     * step is counted every time, paired with the settling's lowest minimum within a step period;
     * a bump of the settling out of the walk's rhythm, or a wiggle that swings less than rule (a)'s
     * threshold, is no step, and the standing that follows makes none.
     */
    @Test
    void theClosingStepOfABoutIsCountedWhenItsHeelStrikeComesInRhythm() {
        double period = RATE / 1.8;
        for (long seed = 1; seed <= 5; seed++) {
            List<Extremum> c = new ArrayList<>(walk(10, 1.8, 2.0, 0, false));
            int lastMin = c.get(c.size() - 1).tick();
            int peak = (int) Math.round(lastMin + period / 2);
            c.add(ext(true, peak, Extremum.G + 1.2));
            // the settling: two shallow minima around a flat maximum, then standing; no minimum gets
            // through rule (a) within maxHalfStepS of the peak (the old outcome: the peak unpaired)
            c.add(ext(false, peak + 3, Extremum.G - 0.01 * seed));
            c.add(ext(true, peak + 5, Extremum.G + 0.01));
            c.add(ext(false, peak + 8, Extremum.G - 0.02));
            c.addAll(standing((peak + 32) / RATE, 15, 0.02, seed));
            c.addAll(walk(10, 1.8, 2.0, 16, false));
            DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
            assertThat(s.count()).as("seed %d", seed).isEqualTo(21);
            assertThat(s.maxima().get(10).tick()).isEqualTo(peak);
            // the lowest settling minimum within a step period
            assertThat(s.minima().get(10).tick()).isEqualTo(seed >= 2 ? peak + 3 : peak + 8);
        }
        // a late bump (more than a step period after the last trough) stays unpaired
        assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                        .detect(settling(1.3 * period, 1.2), RATE)
                        .count())
                .isEqualTo(10);
        // a peak in rhythm whose settling swings less than rule (a)'s threshold (and the bout ends' floor,
        // DetectorSettings.endMinSwing): no step either
        assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                        .detect(settling(period / 2, 0.05), RATE)
                        .count())
                .isEqualTo(10);
        assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                        .detect(settling(period / 2, 1.2), RATE)
                        .count())
                .isEqualTo(11);
    }

    /** Ten steps, a peak {@code after} ticks after the last trough, its settling, then standing. */
    private static List<Extremum> settling(double after, double peakHeight) {
        List<Extremum> c = new ArrayList<>(walk(10, 1.8, 2.0, 0, false));
        int peak = (int) Math.round(c.get(c.size() - 1).tick() + after);
        c.add(ext(true, peak, Extremum.G + peakHeight));
        c.add(ext(false, peak + 3, Extremum.G - 0.01));
        c.add(ext(true, peak + 5, Extremum.G + 0.01));
        c.add(ext(false, peak + 8, Extremum.G - 0.02));
        c.addAll(standing((peak + 32) / RATE, 15, 0.02, 9));
        return c;
    }

    @Test
    void missedStepsDoNotTeachTheDetectorHalfTheCadence() {
        // every other step for a while swings too little for rule (a) (shuffling, or the extrema of a harsh
        // link's corrupted lines): each such step makes one period look twice as long. Learnt as the cadence,
        // half of it becomes rule (b)'s minimum and, with the usual step-time jitter, rejects every other
        // real step from then on (a lock-in seen on a 3-lap harsh capture: 24 steps over 30 s)
        Random rnd = new Random(7);
        double period = RATE / 1.85;
        List<Extremum> out = new ArrayList<>();
        long seq = 100;
        for (int i = 0; i < 80; i++) {
            double swing = i >= 10 && i < 24 && i % 2 == 0 ? 0.05 : 1.8;
            int t = (int) Math.round(i * period + rnd.nextGaussian());
            out.add(new Extremum(true, t, seq++, 0, 0, Extremum.G + swing, 20, 0, 45));
            out.add(new Extremum(
                    false,
                    (int) Math.round(t + period / 2 + 0.5 * rnd.nextGaussian()),
                    seq++,
                    0,
                    0,
                    Extremum.G - swing,
                    20,
                    0,
                    45));
        }
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(out, RATE);
        long after = s.maxima().stream().filter(e -> e.tick() > 24.5 * period).count();
        assertThat(after).isEqualTo(55);
        assertThat(s.count()).isEqualTo(73);
    }

    /**
     * With alternating left/right step durations, a step period measured across a lost maximum line
     * (two steps) right after a stop would set the minimum period to a whole step period and reject
     * every other step from then on; the period is only measured between maxima with no line lost.
     */
    @Test
    void aLostLineAtTheStartOfABoutDoesNotHalveTheCadence() {
        List<Extremum> c = new ArrayList<>(standing(0, 3, 0.01, 7));
        int t = 100;
        for (int i = 0; i < 30; i++) {
            if (i != 1) { // the second step's maximum line is lost
                c.add(new Extremum(true, t, 1000 + 2 * i, 0, 0, Extremum.G + 2.0, 20, 0, 45));
            }
            // the deeper minimum after the lost maximum is kept (rule c), as the firmware's would be
            double depth = i == 1 ? 2.3 : 1.8;
            c.add(new Extremum(false, t + 8, 1001 + 2 * i, 0, 0, Extremum.G - depth, 20, 0, 45));
            t += i % 2 == 0 ? 16 : 17;
        }
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
        assertThat(s.count()).isGreaterThanOrEqualTo(28);
        assertThat(s.rejected().get(RejectReason.MIN_PERIOD)).isZero();
    }

    private static Extremum extAy(boolean max, int tick, double az, double ay) {
        return new Extremum(max, tick, tick, 0, ay, az, 20, 0, 45);
    }

    /**
     * Issue 12 section 3, as the real lower-back recordings show it (docs/DEAD_RECKONING.md, bout edges): before
     * the first heel strike a dip whose maximum stays at the standing level (the weight shifting onto the
     * stance leg), after the last one the body settling, late (1.22 step periods), 15 mg peak to peak with no
     * lateral sway. Walking steps sway +-60 mg at their minima. Neither edge is a step.
     */
    @Test
    void gaitInitiationDipAndSettlingWithoutSwayAreNoSteps() {
        List<Extremum> c = new ArrayList<>(standing(0, 3, 0.01, 4));
        int t0 = 3 * (int) RATE;
        c.add(extAy(true, t0, Extremum.G + 0.02, 0));
        c.add(extAy(false, t0 + 6, Extremum.G - 0.7, 0.3)); // the dip of the weight shift
        int hs = t0 + 12;
        for (int i = 0; i < 12; i++) {
            c.add(extAy(true, hs + 18 * i, Extremum.G + 1.2, 0));
            c.add(extAy(false, hs + 18 * i + 9, Extremum.G - 1.3, (i % 2 == 0 ? 1 : -1) * 0.6));
        }
        int end = hs + 18 * 11 + 22; // the body settles 1.22 step periods after the last heel strike
        for (int i = 0; i < 2; i++) {
            c.add(extAy(true, end + 18 * i, Extremum.G + 0.08, 0.1));
            c.add(extAy(false, end + 18 * i + 9, Extremum.G - 0.07, 0.1));
        }
        for (Extremum x : standing((end + 40) / RATE, (end + 130) / RATE, 0.01, 5)) {
            c.add(x);
        }
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
        assertThat(s.count()).isEqualTo(12);
        assertThat(s.maxima().get(0).tick()).isEqualTo(hs);
    }

    /** A walk of {@code n} steps from tick t0: heel strikes every {@code period} ticks, minima swaying +-0.6 m/s^2. */
    private static void steps(List<Extremum> c, int t0, int n, int period, double half) {
        for (int i = 0; i < n; i++) {
            c.add(extAy(true, t0 + period * i, Extremum.G + half, 0));
            c.add(extAy(false, t0 + period * i + period / 2, Extremum.G - half, (i % 2 == 0 ? 1 : -1) * 0.6));
        }
    }

    /**
     * Issue 12 section 3, from a real lower back (mobgap HA001, docs/ACCURACY.md): three weight shifts 1.2 s apart, 30-60
     * mg peak to peak, before a walk of 0.57 s steps swinging 300 mg. Their slow beat must not become the cadence (rule
     * (b) would then take every other step of the walk), and they are no steps: out of the walk's beat, and their maxima
     * show no heel strike.
     */
    @Test
    void weightShiftsBeforeAWalkTeachItNoCadenceAndAreNoSteps() {
        List<Extremum> c = new ArrayList<>(standing(0, 1.5, 0.01, 6));
        int t = 45;
        for (double dip : new double[] {0.3, 0.45, 0.6}) {
            c.add(extAy(true, t, Extremum.G + 0.3, 0));
            c.add(extAy(false, t + 12, Extremum.G - dip, 0.1));
            t += 36;
        }
        int hs = t - 9;
        steps(c, hs, 14, 17, 1.5);
        c.addAll(standing((hs + 17 * 14 + 20) / RATE, (hs + 17 * 14 + 120) / RATE, 0.01, 7));
        DetectedSteps s = new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE);
        assertThat(s.count()).isEqualTo(14);
        assertThat(s.maxima().get(0).tick()).isEqualTo(hs);
    }

    /**
     * After a walk's last heel strike, a pair 1.4 step periods later swinging a quarter of the walk's (76 mg on a real
     * lower back) is the body settling even when the pelvis sways as it comes back over both feet; a last step in the
     * beat (a closing step) stays.
     */
    @Test
    void aSmallPairLateAfterTheLastHeelStrikeIsSettlingEvenWithSway() {
        List<Extremum> c = new ArrayList<>(standing(0, 2, 0.01, 8));
        steps(c, 60, 14, 18, 1.4);
        int last = 60 + 18 * 13;
        c.add(extAy(true, last + 25, Extremum.G + 0.35, 0));
        c.add(extAy(false, last + 31, Extremum.G - 0.35, -0.6)); // sways like a step
        c.addAll(standing((last + 45) / RATE, (last + 150) / RATE, 0.01, 9));
        assertThat(new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE).count())
                .isEqualTo(14);
        List<Extremum> inBeat = new ArrayList<>(standing(0, 2, 0.01, 8));
        steps(inBeat, 60, 14, 18, 1.4);
        inBeat.add(extAy(true, last + 18, Extremum.G + 0.35, 0));
        inBeat.add(extAy(false, last + 24, Extremum.G - 0.35, -0.6));
        inBeat.addAll(standing((last + 40) / RATE, (last + 150) / RATE, 0.01, 9));
        assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                        .detect(inBeat, RATE)
                        .count())
                .isEqualTo(15);
    }

    /**
     * A few small pairs on their own, long before or after any walking (weight shifts before the walk, turning in place
     * after it), are standing; the same pairs between two walks within a turn's time (pivot steps the turn bridge did
     * not join) stay.
     */
    @Test
    void aShortBoutOfSmallPairsAwayFromWalkingIsStanding() {
        List<Extremum> c = new ArrayList<>();
        steps(c, 30, 16, 17, 1.5);
        int after = 30 + 17 * 16 + 120; // 4 s after the walk
        steps(c, after, 3, 20, 0.3);
        c.addAll(standing((after + 90) / RATE, (after + 200) / RATE, 0.01, 10));
        assertThat(new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE).count())
                .isEqualTo(16);
        steps(c, after + 200, 16, 17, 1.5);
        c.sort(java.util.Comparator.comparingInt(Extremum::tick));
        assertThat(new StepDetector(DetectorSettings.DEFAULTS).detect(c, RATE).count())
                .isEqualTo(35);
    }

    /**
     * Issue 12 section 3: after a walk's last heel strike the body settles 0.3-0.4 s later, 10-20 mg peak to peak,
     * without the alternating lateral sway of the steps (+-60 mg at their minima here). It keeps the walk's cadence,
     * so the bout ends would take it for a slowing step: at cadences of 0.5-0.63 s and settling 0.3-0.43 s after
     * the last maximum it is no step. The same bump swaying like a step (the trailing foot brought alongside) stays.
     */
    @Test
    void settlingInTheCadenceWithoutLateralSwayIsNoStep() {
        for (int period : new int[] {15, 17, 19}) {
            for (int delay : new int[] {9, 11, 13}) {
                for (double pp : new double[] {0.1, 0.2, 0.3}) {
                    String what = "period " + period + " delay " + delay + " p-p " + pp;
                    assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                                    .detect(settlingAfter(period, delay, pp, 0), RATE)
                                    .count())
                            .as(what)
                            .isEqualTo(14);
                }
            }
        }
        // swaying to the other side like the next step would: the closing step, counted (by the bout ends)
        assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                        .detect(settlingAfter(15, 13, 0.2, 0.6), RATE)
                        .count())
                .isEqualTo(15);
    }

    /** 14 steps of {@code period} ticks, then a bump {@code delay} ticks after the last maximum, its minimum at lateral ay. */
    private static List<Extremum> settlingAfter(int period, int delay, double pp, double ay) {
        List<Extremum> c = new ArrayList<>(standing(0, 2, 0.02, 11));
        int t0 = 66;
        steps(c, t0, 14, period, 1.5);
        int last = t0 + period * 13;
        c.add(extAy(true, last + delay, Extremum.G + pp / 2, 0));
        c.add(extAy(false, last + delay + 4, Extremum.G - pp / 2, ay));
        c.addAll(standing((last + delay + 7) / RATE, (last + delay + 200) / RATE, 0.02, 12));
        return c;
    }

    /**
     * Issue 12 section 3, at a short stop (docs/ACCURACY.md "Branch ends5"): the body settling one step period after
     * the last heel strike, on the walk's beat, 20 mg peak to peak without lateral sway, then the walk goes on after
     * 2 s. The bout ends would take the bump for a slowing step; it has no walking cue (sway), so it is no step, nor
     * when it sways (of settling size). A bump swinging like a small last step and swaying stays.
     */
    @Test
    void aSettlingBumpInTheBeatWithoutSwayAtAStopIsNoStep() {
        for (int period : new int[] {15, 17, 19}) {
            assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                            .detect(bumpBeforeStop(period, 0), RATE)
                            .count())
                    .as("period %d", period)
                    .isEqualTo(28);
            // the last walking minimum sways to -0.6 (the 14th step): the other side is +0.6; a bump of settling size
            // (a fifteenth of the walk's swing) swaying so is still no step (settlesAtStop, branch dist12), one
            // swinging like a small last step (a fifth) is
            assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                            .detect(bumpBeforeStop(period, 0.6), RATE)
                            .count())
                    .as("period %d, swaying", period)
                    .isEqualTo(28);
            assertThat(new StepDetector(DetectorSettings.DEFAULTS)
                            .detect(bumpBeforeStop(period, 0.6, 0.3), RATE)
                            .count())
                    .as("period %d, a small last step", period)
                    .isEqualTo(29);
        }
    }

    /** 14 steps, a bump one period after the last maximum (its minimum at lateral ay), 2 s standing, 14 steps. */
    private static List<Extremum> bumpBeforeStop(int period, double ay) {
        return bumpBeforeStop(period, ay, 0.1);
    }

    /** {@link #bumpBeforeStop(int, double)} with the bump {@code half} m/s^2 either side of g. */
    private static List<Extremum> bumpBeforeStop(int period, double ay, double half) {
        List<Extremum> c = new ArrayList<>(standing(0, 2, 0.02, 11));
        int t0 = 66;
        steps(c, t0, 14, period, 1.5);
        int bump = t0 + period * 14;
        c.add(extAy(true, bump, Extremum.G + half, 0));
        c.add(extAy(false, bump + period / 2, Extremum.G - half, ay));
        int back = bump + period / 2 + 3 + 2 * (int) RATE;
        c.addAll(standing((bump + period / 2 + 3) / RATE, back / RATE, 0.02, 12));
        steps(c, back + 3, 14, period, 1.5);
        c.addAll(standing((back + 3 + period * 14) / RATE, (back + 3 + period * 14 + 200) / RATE, 0.02, 13));
        return c;
    }
}
