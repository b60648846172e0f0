package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.stream.IntStream;
import org.netconsole.core.stats.Medians;

/**
 * Issue 12 section 3: a stride read as one half step. A step's minimum (mid-stance) comes before the next heel
 * strike, so a maximum whose minimum lies more than the walk's step period after it has the other foot's heel strike
 * between them, too weak for rule (a) (a real post-stroke lower back: maxima 1.1-1.3 s before their minima at a 0.85
 * s step period, the paretic heel strike 30-40 mg above its own minimum). Where that maximum, the minimum and the
 * next maximum span two step periods of the walk's own beat, and the stride swings like the walk's steps, the highest
 * maximum between them that keeps the beat and has a minimum of its own before it splits the stride into its two
 * steps (docs/DEAD_RECKONING.md section 2, "Strides read as one half step"). A slowed single step spans under two
 * periods and stays as it was; so does a small sway or fidget away from walking. After {@link BoutEdges}, whose
 * medians its small steps must not move; before {@link SwaySteps}.
 */
final class StrideSteps {
    /**
     * The stride is two steps when it spans 2P / SHORTER .. 2P x LONGER of the walk's beat P: over 1.74 P, longer than
     * one step slowed into a turn ({@code turnPeriodRatio} 1.7), and under 2.6 P, short of three steps.
     */
    static final double SHORTER = 1.15;

    static final double LONGER = 1.3;
    /** The walk's beat: from the strides of up to this many paired steps on each side. */
    static final int BEAT_STEPS = 8;
    /** ... within this many seconds of the stride (a pass of a 10 m walk and the turn at its end). */
    static final double BEAT_WINDOW_S = 15;

    private StrideSteps() {}

    /** The pairs with the strides split, in time order. */
    static List<StepPair> fill(Candidates s, List<StepPair> paired) {
        // the extrema of walking strength no pass discarded: the pairs' and those rules (a)-(c) accepted unpaired
        boolean[] isStrong = new boolean[s.size()];
        int[] pairOfMax = new int[s.size()];
        Arrays.fill(pairOfMax, -1);
        // the day-long loops as methods over CHUNK items a call: compiled by invocation, not interpreted until OSR
        for (int k = 0; k < paired.size(); k += CHUNK) {
            strongPairs(paired, isStrong, pairOfMax, k, Math.min(paired.size(), k + CHUNK));
        }
        for (int j = 0; j < s.accepted.size(); j += CHUNK) {
            strongUnpaired(s, isStrong, j, Math.min(s.accepted.size(), j + CHUNK));
        }
        int[] strong =
                IntStream.range(0, isStrong.length).filter(e -> isStrong[e]).toArray();
        int[] maxTicks = new int[paired.size()];
        for (int k = 0; k < paired.size(); k += CHUNK) {
            maxTicks(s, paired, maxTicks, k, Math.min(paired.size(), k + CHUNK));
        }
        List<StepPair> out = new ArrayList<>(paired);
        double[][] work = {new double[2 * BEAT_STEPS], new double[2 * BEAT_STEPS]}; // beat's, reused each stride
        boolean[] drop = new boolean[paired.size()];
        // the stride's body is a method of its own, called once a stride: compiled by invocation rather than
        // interpreted until this day-long loop's OSR compile
        int i = 0;
        while (i < strong.length) {
            i = strideAt(s, paired, strong, pairOfMax, maxTicks, work, drop, out, i);
        }
        boolean added = out.size() > paired.size(); // out holds the pairs, then two per split stride
        if (!added) {
            return paired;
        }
        List<StepPair> kept = new ArrayList<>(out.size());
        for (int k = 0; k < out.size(); k++) {
            if (k >= paired.size() || !drop[k]) {
                kept.add(out.get(k));
            }
        }
        kept.sort(Comparator.comparingInt(StepPair::max));
        return kept;
    }

    /** Pairs or extrema a light loop's method takes at a time. */
    private static final int CHUNK = 64;

    private static void strongPairs(List<StepPair> paired, boolean[] isStrong, int[] pairOfMax, int from, int to) {
        for (int k = from; k < to; k++) {
            isStrong[paired.get(k).max()] = true;
            isStrong[paired.get(k).min()] = true;
            pairOfMax[paired.get(k).max()] = k;
        }
    }

    private static void strongUnpaired(Candidates s, boolean[] isStrong, int from, int to) {
        for (int j = from; j < to; j++) {
            int e = s.accepted.get(j);
            if (s.reason[e] == RejectReason.UNPAIRED) {
                isStrong[e] = true;
            }
        }
    }

    private static void maxTicks(Candidates s, List<StepPair> paired, int[] maxTicks, int from, int to) {
        for (int k = from; k < to; k++) {
            maxTicks[k] = s.tick(paired.get(k).max());
        }
    }

    /**
     * The stride from strong[i] (a maximum) to the next strong maximum, split into two steps (into out, its pair
     * dropped) when the beat shows two; the index of that next maximum, or strong.length without one.
     */
    private static int strideAt(
            Candidates s,
            List<StepPair> paired,
            int[] strong,
            int[] pairOfMax,
            int[] maxTicks,
            double[][] work,
            boolean[] drop,
            List<StepPair> out,
            int i) {
        int m1 = strong[i];
        int j = i + 1;
        while (j < strong.length && !s.isMax(strong[j])) {
            j++;
        }
        if (j == strong.length) {
            return j;
        }
        int m3 = strong[j];
        int m2 = strong[j - 1];
        int k = s.isMax(m1) ? pairOfMax[m1] : -1;
        // the stride's last minimum closes the first maximum's step, or no step (rules (a)-(c) left it unpaired)
        boolean open = m2 > m1
                && (k >= 0 || s.reason[m1] == RejectReason.UNPAIRED)
                && (k >= 0 && paired.get(k).min() == m2 || s.reason[m2] == RejectReason.UNPAIRED);
        StepPair[] split = s.isMax(m1) && open
                ? split(s, m1, m2, m3, beat(s, paired, maxTicks, s.tick(m1), s.tick(m3), s.tick(m2), work))
                : null;
        if (split != null) {
            if (k >= 0) {
                drop[k] = true;
                int own = paired.get(k).min();
                if (own != split[0].min() && own != split[1].min()) {
                    s.reason[own] = RejectReason.ALTERNATION; // rule (c): a deeper minimum took its place
                }
            }
            out.add(split[0]);
            out.add(split[1]);
        }
        return j;
    }

    /** The two steps of the stride m1 (maximum), m2 (minimum), m3 (next maximum), or null when it is one step. */
    private static StepPair[] split(Candidates s, int m1, int m2, int m3, Beat beat) {
        double p = beat.period();
        int t1 = s.tick(m1);
        int t2 = s.tick(m2);
        int t3 = s.tick(m3);
        if (Double.isNaN(p)
                || t2 - t1 <= p // the minimum before the next heel strike: one step
                || t3 - t1 < 2 * p / SHORTER
                || t3 - t1 > 2 * p * LONGER
                || s.breaks[m1] != s.breaks[m3]
                || s.az(m1) - s.az(m2) < BoutEdges.WALKING * beat.swing()) {
            return null;
        }
        double floor = s.settings.endMinSwing();
        double minP = Math.max(s.settings.minPeriodS() * s.rate, s.settings.periodFraction() * p);
        double tilt = (SwaySteps.pitchDeg(s.at(m1)) + SwaySteps.pitchDeg(s.at(m3))) / 2;
        double maxHalf = s.maxHalfTicks();
        int best = -1;
        for (int e = m1 + 1; e < m2; e++) {
            if (!s.isMax(e)
                    || s.tick(e) - t1 < minP
                    || t3 - s.tick(e) < minP
                    || t2 - s.tick(e) > maxHalf
                    || s.az(e) - s.az(m2) < floor
                    || Math.abs(SwaySteps.pitchDeg(s.at(e)) - tilt) > SwaySteps.MAX_TILT_CHANGE_DEG
                    || (best >= 0 && s.az(e) <= s.az(best))) {
                continue;
            }
            int before = s.deepestBetween(m1, e, floor);
            if (before >= 0 && s.tick(before) - t1 <= maxHalf) {
                best = e;
            }
        }
        if (best < 0) {
            return null;
        }
        int before = s.deepestBetween(m1, best, floor);
        for (int e : new int[] {m1, before, best, m2}) {
            s.reason[e] = null;
            s.orphan[e] = false;
        }
        return new StepPair[] {new StepPair(m1, before), new StepPair(best, m2)};
    }

    /** The walk's step period P (ticks) and its steps' median swing (maximum to minimum, m/s^2) around a stride. */
    record Beat(double period, double swing) {}

    /** What {@link #split} reads as one step without the beat's medians (NaN, as without a beat). */
    private static final Beat ONE_STEP = new Beat(Double.NaN, Double.NaN);

    /**
     * The walk around ticks from..to, from up to {@link #BEAT_STEPS} paired steps on each side that walk on (both
     * spacings to the next two under the stop time): P their median half stride (max to max over two steps; a
     * hemiplegic walker's steps alternate long and short), and their median swing. NaN without any, and
     * {@link #ONE_STEP} when the stride's minimum at {@code minTick} comes no later after {@code from} than the
     * shortest half stride: the median P is no shorter, so {@link #split} reads one step. {@code work}: two arrays of
     * 2 x {@link #BEAT_STEPS}, overwritten.
     */
    private static Beat beat(
            Candidates s, List<StepPair> paired, int[] maxTicks, int from, int to, int minTick, double[][] work) {
        double stop = s.settings.stopMinS() * s.rate;
        double window = BEAT_WINDOW_S * s.rate;
        double[] halves = work[0];
        double[] swings = work[1];
        int n = 0;
        int at = firstFrom(maxTicks, from);
        for (int k = at - 1, taken = 0; k >= 2 && taken < BEAT_STEPS && from - maxTicks[k] <= window; k--) {
            if (maxTicks[k] - maxTicks[k - 1] <= stop && maxTicks[k - 1] - maxTicks[k - 2] <= stop) {
                swings[n] = s.swing(paired.get(k));
                halves[n++] = (maxTicks[k] - maxTicks[k - 2]) / 2.0;
                taken++;
            }
        }
        at = firstFrom(maxTicks, to + 1);
        for (int k = at, taken = 0; k + 2 < maxTicks.length && taken < BEAT_STEPS && maxTicks[k] - to <= window; k++) {
            if (maxTicks[k + 1] - maxTicks[k] <= stop && maxTicks[k + 2] - maxTicks[k + 1] <= stop) {
                swings[n] = s.swing(paired.get(k));
                halves[n++] = (maxTicks[k + 2] - maxTicks[k]) / 2.0;
                taken++;
            }
        }
        if (n == 0) {
            return ONE_STEP;
        }
        double shortest = halves[0];
        for (int i = 1; i < n; i++) {
            // Math.min's own value: halves of tick differences are neither NaN nor -0.0, and Math.min(double) is a
            // call C1 does not inline (its NaN and signed-zero cases make it too large)
            shortest = halves[i] < shortest ? halves[i] : shortest;
        }
        return minTick - from <= shortest
                ? ONE_STEP // the usual step: most strides end here, a day's walk 135,000 times
                : new Beat(Medians.ofFirst(halves, n), Medians.ofFirst(swings, n));
    }

    /** The first index of {@code ticks} (distinct, ascending) at or after {@code tick}. */
    private static int firstFrom(int[] ticks, int tick) {
        int at = Arrays.binarySearch(ticks, tick);
        return at >= 0 ? at : -at - 1;
    }
}
