package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.stats.Medians;

/**
 * The passes of {@link StepDetector} at the ends of walking bouts where rule (a) ended them early: steps added
 * while they keep the bout's cadence ({@link #extend}) and the closing step of a bout ({@link #close}).
 */
final class BoutEnds {
    private BoutEnds() {}

    /**
     * Bout ends (docs/DEAD_RECKONING.md section 2): a walk slows into a stop and starts out of one over a step or
     * two whose swing fails rule (a). Up to {@code endMaxSteps} such steps are added at each end of a bout of at
     * least two steps when they keep its cadence (the chain of maxima of the turn bridge) and swing at least
     * {@code endMinSwing} peak-to-peak; with no heading cue here, that floor is what keeps standing noise out. At a
     * bout's end each added step also needs a walking cue ({@link #walkingCues}).
     * Rewrites {@code s.accepted}.
     */
    static void extend(Candidates s) {
        DetectorSettings set = s.settings;
        double rate = s.rate;
        List<StepPair> steps = s.pairs(false);
        boolean[] acc = s.acceptedFlags();
        // one cadence change only (into the slow-down, about 30%): without the turn's heading cue, the wide
        // window of the bridge would let the first standing wiggle after a bout pass for a step
        double ratio = Math.sqrt(set.turnPeriodRatio());
        double floor = set.endMinSwing();
        boolean changed = false;
        for (int k = 0; k < steps.size(); k++) {
            changed |= extendAt(s, set, rate, steps, acc, ratio, floor, k);
        }
        if (changed) {
            s.accepted = Candidates.indices(acc);
        }
    }

    /**
     * {@link #extend}'s step {@code k}: the steps it adds at a bout's end accepted in {@code acc}; whether it added
     * any. A method of its own, called once a step: a loop inside a method called once runs interpreted for its
     * first 60,000 or more iterations (until the JIT's on-stack replacement), a day's walk has 135,000 steps.
     */
    private static boolean extendAt(
            Candidates s,
            DetectorSettings set,
            double rate,
            List<StepPair> steps,
            boolean[] acc,
            double ratio,
            double floor,
            int k) {
        double stop = set.stopMinS() * rate;
        boolean startsBout =
                k == 0 || s.tick(steps.get(k).max()) - s.tick(steps.get(k - 1).max()) > stop;
        boolean endsBout = k + 1 == steps.size()
                || s.tick(steps.get(k + 1).max()) - s.tick(steps.get(k).max()) > stop;
        if (startsBout == endsBout) {
            return false; // inside a bout, or a lone step: no cadence to follow
        }
        double p = s.boutPeriod(steps, k, endsBout ? -1 : +1);
        if (Double.isNaN(p)) {
            return false;
        }
        StepPair st = steps.get(k);
        List<Integer> add = new ArrayList<>();
        if (endsBout) {
            int hi = k + 1 < steps.size() ? steps.get(k + 1).max() : s.size();
            List<Integer> max = s.chain(st.max(), hi, st.max(), p, ratio, true, floor, set.endMaxSteps(), Lost.NONE);
            int prev = st.max();
            for (int m : max) {
                add.add(s.deepestBetween(prev, m, floor));
                add.add(m);
                prev = m;
            }
            // the last maximum's own minimum: the deepest within half a (tolerant) period after it
            int last = -1;
            for (int q = prev + 1; q < hi && s.tick(q) - s.tick(prev) <= 0.5 * ratio * p; q++) {
                if (!s.isMax(q) && (last < 0 || s.az(q) < s.az(last))) {
                    last = q;
                }
            }
            if (max.isEmpty()) {
                return false;
            }
            if (last >= 0 && s.az(last) <= s.az(prev) - floor) {
                add.add(last);
            } else {
                add.remove(add.size() - 1); // a maximum with no minimum is no step
            }
            int keep = walkingCues(s, steps, k, add);
            if (keep == 0) {
                return false;
            }
            add.subList(keep, add.size()).clear();
            s.unpairExcept(acc, st.max() + 1, add.get(add.size() - 1), add);
        } else {
            int lo = k > 0 ? steps.get(k - 1).min() : -1;
            List<Integer> max = new ArrayList<>(
                    s.chain(lo, st.max(), st.max(), p, ratio, false, floor, set.endMaxSteps(), Lost.NONE));
            // the earliest maximum must rise from a minimum of its own, within half a (wide) period before it:
            // else it is a standing wiggle in front of the first step's deep onset minimum
            if (!max.isEmpty()) {
                int first = max.get(max.size() - 1);
                boolean rises = false;
                for (int q = first - 1; q > lo && s.tick(first) - s.tick(q) <= 0.5 * ratio * p; q--) {
                    rises |= !s.isMax(q) && s.az(q) <= s.az(first) - floor;
                }
                if (!rises) {
                    max.remove(max.size() - 1);
                }
            }
            int next = st.max();
            for (int m : max) {
                add.add(s.deepestBetween(m, next, floor));
                add.add(m);
                next = m;
            }
            if (max.isEmpty()) {
                return false;
            }
            s.unpairExcept(acc, max.get(max.size() - 1), st.max() - 1, add);
        }
        s.accept(acc, add);
        return !add.isEmpty();
    }

    /**
     * The closing step. An accepted maximum left unpaired because no accepted minimum follows it
     * within maxHalfStepS: the body has stopped. Gait termination ends on a heel strike, after which
     * the trailing foot is brought alongside and the body settles at g; no trough of another stride
     * follows and the settling minima usually fail rule (a), so that last peak stayed unpaired and
     * the closing step counted only when noise let a minimum through. When the maximum came in the
     * walk's rhythm (within one learnt step period of the paired minimum before it), it is paired
     * with the lowest candidate minimum within one step period after it (where its step's trough
     * would be; the lowest, not the first, so that sub-mg wiggles of the settling, which raw and
     * extremum mode resolve differently, do not matter), provided the pair swings by rule (a)'s
     * threshold (a wiggle of the standing does not) and no extremum line was lost since that
     * minimum (across a loss the step's own trough may be what was lost: gap compensation infers
     * it, {@code StepTable}). A peak out of rhythm (a bump of the settling, a fidget) stays
     * unpaired, as before. Adds the steps to {@code paired}; true if it added any.
     */
    static boolean close(Candidates s, List<StepPair> paired) {
        IntList accepted = s.accepted;
        double maxHalfTicks = s.maxHalfTicks();
        boolean added = false;
        for (int j = 1; j < accepted.size(); j++) {
            int e = accepted.get(j);
            int before = accepted.get(j - 1);
            double period = s.periodAt[e];
            if (s.reason[e] != RejectReason.UNPAIRED
                    || !s.isMax(e)
                    || s.isMax(before)
                    || s.reason[before] != null
                    || Double.isNaN(period)
                    || period <= 0
                    || s.tick(e) - s.tick(before) > period) {
                continue;
            }
            int until = j + 1 < accepted.size() ? accepted.get(j + 1) : s.size();
            double window = Math.min(period, maxHalfTicks);
            int best = -1;
            for (int ci = e + 1; ci < until && s.tick(ci) - s.tick(e) <= window; ci++) {
                if (!s.isMax(ci) && (best < 0 || s.az(ci) < s.az(best))) {
                    best = ci;
                }
            }
            if (best < 0 || s.az(e) - s.az(best) < s.deltaAt[e]) {
                continue;
            }
            if (s.breaks[best] != s.breaks[before]) {
                continue;
            }
            paired.add(new StepPair(e, best));
            s.reason[e] = null;
            s.reason[best] = null;
            added = true;
        }
        return added;
    }

    /** The bout's last steps that set the walking cues' scale (up to this many, at least three). */
    static final int CUE_STEPS = 5;
    /**
     * An added end step swinging under this share of its bout's median swing is settling-sized: real lower backs'
     * extra pairs after the walk 0.05-0.29, their real last steps 0.27-0.74 (the independent generator's bump 0.05-0.08).
     */
    static final double CUE_SMALL = 0.2;
    /** Lateral sway comparable to the bout's: from this share of its median sway ... */
    static final double CUE_SWAY = 0.5;
    /** ... to this many times it (beyond, ay has shifted as the body comes to rest over both feet: no alternation). */
    static final double CUE_SWAY_MAX = 3.0;

    /**
     * Issue 12 section 3: keeps of the end steps {@code add} (step k's minimum, then each added step's maximum and
     * minimum) those before the first with no walking cue, and returns how many entries of {@code add} stay (0: none
     * of the added steps). The body settling after the last heel strike keeps the walk's beat but is small and does
     * not sway: a walking step takes the pelvis over the other foot, so its minimum's ay lies on the other side of
     * the two before it, by a share of the bout's sway. A small pair without that sway is no step. The forward pulse
     * (ax) is no cue here: real lower backs' extra pairs after the walk carry as much of it as their steps.
     */
    static int walkingCues(Candidates s, List<StepPair> steps, int k, List<Integer> add) {
        double stop = s.settings.stopMinS() * s.rate;
        int from = k;
        while (from > 0
                && k - from + 1 < CUE_STEPS
                && s.tick(steps.get(from).max()) - s.tick(steps.get(from - 1).max()) <= stop) {
            from--;
        }
        int n = k - from + 1;
        if (n < 3) {
            return add.size();
        }
        List<Integer> mins = new ArrayList<>();
        for (int j = from; j < k; j++) {
            mins.add(steps.get(j).min());
        }
        mins.add(add.get(0)); // step k's minimum as the added steps have it
        double[] sway = new double[n - 2];
        double[] swing = new double[n];
        for (int j = 2; j < n; j++) {
            sway[j - 2] = sway(s, mins.get(j), mins.get(j - 1), mins.get(j - 2));
        }
        for (int j = from; j <= k; j++) {
            swing[j - from] = s.az(steps.get(j).max()) - s.az(steps.get(j).min());
        }
        double swayMed = Medians.ofFirst(sway, n - 2);
        double swingMed = Medians.ofFirst(swing, n);
        if (!(swayMed > 0)) {
            return add.size(); // a bout without alternating sway (a shuffle) gives no scale
        }
        for (int j = 1; j + 1 < add.size(); j += 2) {
            int mn = add.get(j + 1);
            double ratio = sway(s, mn, mins.get(mins.size() - 1), mins.get(mins.size() - 2)) / swayMed;
            mins.add(mn);
            boolean small = s.az(add.get(j)) - s.az(mn) < CUE_SMALL * swingMed;
            if (small && !(ratio >= CUE_SWAY && ratio <= CUE_SWAY_MAX)) {
                return j == 1 ? 0 : j;
            }
        }
        return add.size();
    }

    /** Sway at candidate minimum a after b and d ({@link BoutEdges#alternatingSway}). */
    private static double sway(Candidates s, int a, int b, int d) {
        return BoutEdges.alternatingSway(s.ay(a), s.ay(b), s.ay(d));
    }
}
