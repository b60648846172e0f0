package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The turn bridge (docs/DEAD_RECKONING.md section 2), the second pass of {@link StepDetector}: a "stop" of at most
 * {@code turnMaxS} between two walking bouts is re-read as walking when (1) the magnetic heading turned by at least
 * {@code turnMinDeg} from the last stride before it to the first stride after it ({@link StrideHeading}), and (2)
 * chains of maxima that keep the cadence cross it: forward from the bout before and backward from the bout after,
 * each next maximum is the highest one within the bout's period divided / multiplied by {@code turnPeriodRatio},
 * with a minimum between the two at least {@code turnMinSwing} below both, and the two chains meet a step period
 * apart. Standing noise fails (1) unless the subject turned on the spot, and (2) always: its extrema sit at the
 * noise floor or off the cadence, and the chains must cross the whole stop. Extrema of the stop that the bridge
 * leaves out keep their rejection.
 */
final class TurnBridge {
    private final Candidates s;
    private final DetectorSettings set;
    private final Lost lost;

    private TurnBridge(Candidates s) {
        this.s = s;
        this.set = s.settings;
        this.lost = new Lost(s.breaks, s.strong());
    }

    /** Rewrites {@code s.accepted} with the bridged turns' extrema. */
    static void apply(Candidates s) {
        new TurnBridge(s).run();
    }

    private void run() {
        double rate = s.rate;
        List<StepPair> steps = s.pairs(false);
        boolean[] acc = s.acceptedFlags();
        boolean changed = false;
        for (int k = 0; k + 1 < steps.size(); k++) {
            changed |= bridgeAt(steps, acc, rate, k);
        }
        if (changed) {
            s.accepted = Candidates.indices(acc);
        }
    }

    /**
     * {@link #run}'s stop after step {@code k}: bridged in {@code acc} when it is a turn; whether it was. A method of
     * its own, called once a step: a loop inside a method called once runs interpreted for its first 60,000 or more
     * iterations (until the JIT's on-stack replacement), a day's walk has 135,000 steps.
     */
    private boolean bridgeAt(List<StepPair> steps, boolean[] acc, double rate, int k) {
        StepPair a = steps.get(k);
        StepPair b = steps.get(k + 1);
        if (s.tick(b.max()) - s.tick(a.max()) <= set.stopMinS() * rate) {
            return false; // within a bout (the cheap test first: most step pairs are)
        }
        double pa = s.boutPeriod(steps, k, -1);
        if (Double.isNaN(pa)) {
            return false;
        }
        // a lone step inside the turn (one pivot step that passed rule (a), or a step whose neighbours' lines
        // were lost) has no cadence of its own: the next bout with one is the far side
        int kb = k + 1;
        double pb = s.boutPeriod(steps, kb, +1);
        while (Double.isNaN(pb)
                && kb + 1 < steps.size()
                && s.tick(steps.get(kb + 1).max()) - s.tick(a.min()) <= set.turnMaxS() * rate) {
            pb = s.boutPeriod(steps, ++kb, +1);
        }
        if (Double.isNaN(pb)) {
            return false;
        }
        b = steps.get(kb);
        int t0 = s.tick(a.min());
        int t1 = s.tick(b.max());
        double stop = Math.max(set.stopMinS() * rate, set.stopFactor() * pa);
        if (s.tick(b.max()) - s.tick(a.max()) <= stop || t1 - t0 > set.turnMaxS() * rate) {
            return false; // not a stop, or too long for a turn
        }
        if (StrideHeading.turnDeg(s.c, steps, k, kb) < set.turnMinDeg()) {
            return false;
        }
        List<Integer> fwd = chain(a, b, pa, true);
        List<Integer> bwd = chain(a, b, pb, false);
        List<Integer> span = join(a, b, fwd, bwd, Math.max(pa, pb));
        if (span == null) {
            return false;
        }
        // the span's extrema are the chain's: what rules (a)-(c) accepted there and the chain left out goes
        s.unpairExcept(acc, a.max() + 1, b.max() - 1, span);
        s.accept(acc, span);
        return true;
    }

    /** Maxima keeping the cadence into the gap between steps a and b, forward from a's maximum or backward from b's. */
    private List<Integer> chain(StepPair a, StepPair b, double p0, boolean forward) {
        return s.chain(
                a.max(),
                b.max(),
                forward ? a.max() : b.max(),
                p0,
                set.turnPeriodRatio(),
                forward,
                set.turnMinSwing(),
                Integer.MAX_VALUE,
                lost);
    }

    /**
     * The bridged span's extrema (time order, maximum-minimum pairs from a's maximum up to b's maximum,
     * exclusive of both): the forward and the backward chain of maxima joined where they meet, each step's
     * minimum the deepest between its maximum and the next. Null when the chains do not meet within the
     * cadence or a step lacks its minimum.
     */
    private List<Integer> join(StepPair a, StepPair b, List<Integer> fwd, List<Integer> bwd, double p) {
        double pLo = p / set.turnPeriodRatio();
        double pHi = p * set.turnPeriodRatio();
        List<Integer> back = new ArrayList<>(bwd);
        Collections.reverse(back); // time order
        back.add(b.max());
        List<Integer> max = new ArrayList<>();
        max.add(a.max());
        for (int e : fwd) {
            if (s.tick(e) < s.tick(back.get(0))) {
                max.add(e);
            }
        }
        // both chains may have found the same heel strike, or two peaks of one step (double and triple peaks)
        // closer than any step period: one of the two goes, the one whose removal lets the chains meet
        int f = max.get(max.size() - 1);
        int g = back.get(0);
        if (f != a.max() && s.tick(g) - s.tick(f) < pLo) {
            boolean keepF = g != b.max() && s.az(f) > s.az(g);
            List<Integer> first = meet(without(max, keepF ? -1 : f), without(back, keepF ? g : -1), p, pLo, pHi);
            return first != null || g == b.max()
                    ? first
                    : meet(without(max, keepF ? f : -1), without(back, keepF ? -1 : g), p, pLo, pHi);
        }
        return meet(max, back, p, pLo, pHi);
    }

    private static List<Integer> without(List<Integer> l, int e) {
        List<Integer> out = new ArrayList<>(l);
        out.remove(Integer.valueOf(e));
        return out;
    }

    /** The span where the chain of maxima from a ({@code max}) meets the one from b ({@code back}); null if they do not. */
    private List<Integer> meet(List<Integer> max, List<Integer> back, double p, double pLo, double pHi) {
        max = new ArrayList<>(max);
        int f = max.get(max.size() - 1);
        int g = back.get(0);
        double d = s.tick(g) - s.tick(f);
        if (d > pHi) {
            // the chains stopped one heel strike apart (the last pivot step's peak moves in the turn): the
            // highest maximum that splits the hole into two periods within the bout's bounds closes it
            int best = -1;
            for (int q = f + 1; q < g; q++) {
                double d1 = s.tick(q) - s.tick(f);
                double d2 = s.tick(g) - s.tick(q);
                if (s.isMax(q)
                        && d1 >= pLo
                        && d1 <= pHi
                        && d2 >= pLo
                        && d2 <= pHi
                        && (best < 0 || s.az(q) > s.az(best))) {
                    best = q;
                }
            }
            if (best >= 0) {
                max.add(best);
            } else if (!lostHeelStrikes(g - f - 1, d, p, pLo, pHi) || !lost.between(f, g)) {
                return null;
            } // else the heel strikes between were lost: gap compensation infers their steps from the cadence
        } else if (d < pLo) {
            return null;
        }
        int junction = max.indexOf(f); // from here to the first of the backward chain: where the chains met
        max.addAll(back);
        List<Integer> span = new ArrayList<>();
        for (int q = 0; q + 1 < max.size(); q++) {
            // where the chains meet the spacing is the evidence, not the swing: the last pivot steps of a turn
            // can swing at the noise floor, and a chain from each side had to reach them through stronger ones
            boolean meet = q >= junction && max.get(q + 1) <= g;
            int m = s.deepestBetween(max.get(q), max.get(q + 1), meet ? 0 : set.turnMinSwing());
            if (m < 0 && !lost.between(max.get(q), max.get(q + 1))) {
                return null;
            }
            if (q > 0) {
                span.add(max.get(q));
            }
            if (m >= 0) { // else its minimum was lost: the maximum stays an orphan for gap compensation
                span.add(m);
            }
        }
        return span;
    }

    /**
     * Whether a hole of d ticks between two heel strikes of the chains, with {@code received} extrema inside,
     * can be n >= 2 step periods of the cadence p whose heel strikes in between were lost (the caller checks
     * that lines were): each period within pLo .. pHi, and no more received extrema than those n steps have
     * (the n - 1 maxima and n minima). Standing noise makes several extrema per step period.
     */
    private static boolean lostHeelStrikes(int received, double d, double p, double pLo, double pHi) {
        long n = Math.round(d / p);
        return n >= 2 && d / n >= pLo && d / n <= pHi && received <= 2 * n - 1;
    }
}
