package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.stats.Medians;

/**
 * Issue 12 section 3: a step rules (a)-(c) missed inside a walk, found by the pelvis's lateral sway. Walking
 * alternates the feet and the pelvis sways over each stance foot, so the lateral acceleration at consecutive heel
 * strikes alternates side (+-50-180 mg on real lower backs). Two steps in a row on the same side, two step periods
 * apart, had a step of the other foot between them: a paretic step, whose heel strike swings too little for rule
 * (a)'s threshold but keeps the stride's rhythm (a real post-stroke lower back: 920-940 mg maxima against 1,000-1,180
 * mg for the other foot, every other step lost for a whole pass). That step is the highest maximum between them a
 * step period from both, swaying to the other side, with a minimum of its own on each side (docs/DEAD_RECKONING.md
 * section 2, "Sway steps"). The last pass: on the pairs {@link BoutEdges} kept, whose medians its small steps must
 * not move.
 */
final class SwaySteps {
    /** Periods within P / RATIO .. P x RATIO of the bout's median step period P (one 30 % change of cadence). */
    static final double RATIO = 1.3;
    /** Same side: the two heel strikes' ay differ by under this share of the bout's median alternation. */
    static final double SAME_SIDE = 0.35;
    /** The missed step sways to the other side: its ay this share of the alternation from theirs. */
    static final double OTHER_SIDE = 0.5;
    /**
     * The sway's scale is the bout's median alternation, but at least this (m/s^2, 30 mg): a walk whose heel strikes
     * sway little (a real post-stroke lower back: 24 mg) still shows a bump swaying 15 mg or more to the other side.
     */
    static final double MIN_ALTERNATION = 0.3;
    /**
     * The trunk keeps its sagittal tilt through a stride (the missed heel strikes on a real lower back: within 7.5 deg
     * of their neighbours'); a candidate tilted farther is the trunk bending (sitting down, reaching: 39 deg on a real
     * lower back), not a step.
     */
    static final double MAX_TILT_CHANGE_DEG = 15;
    /** Pairs a bout needs for its median period and alternation. */
    static final int MIN_PAIRS = 6;

    private SwaySteps() {}

    /** The pairs with the sway steps added, in time order; {@code bout[k]}: the bout index of pair k. */
    static List<StepPair> fill(Candidates s, List<StepPair> paired, int[] bout) {
        List<StepPair> out = new ArrayList<>(paired.size());
        int n = paired.size();
        int from = 0;
        while (from < n) {
            int to = from;
            while (to + 1 < n && bout[to + 1] == bout[from]) {
                to++;
            }
            fillBout(s, paired, from, to, out);
            from = to + 1;
        }
        return out;
    }

    private static void fillBout(Candidates s, List<StepPair> paired, int from, int to, List<StepPair> out) {
        int m = to - from;
        if (m + 1 < MIN_PAIRS) {
            out.addAll(paired.subList(from, to + 1));
            return;
        }
        double[] periods = new double[m];
        double[] alternation = new double[m];
        // each loop's body is a method of its own, called once a pair: compiled by invocation rather than
        // interpreted until the loop's OSR compile (a day's walk has bouts of thousands of pairs)
        for (int k = from + 1; k <= to; k++) {
            periodAt(s, paired, from, k, periods, alternation);
        }
        // a selection, not a sort: a day's walk has bouts of thousands of steps (the arrays are not read after)
        double p = Medians.select(periods, m);
        double alt = Math.max(Medians.select(alternation, m), MIN_ALTERNATION);
        out.add(paired.get(from));
        for (int k = from + 1; k <= to; k++) {
            pairAt(s, paired.get(k), p, alt, out);
        }
    }

    /** Pair k's period and sway change since pair k - 1, into the bout's arrays. */
    private static void periodAt(
            Candidates s, List<StepPair> paired, int from, int k, double[] periods, double[] alternation) {
        periods[k - from - 1] =
                s.tick(paired.get(k).max()) - s.tick(paired.get(k - 1).max());
        alternation[k - from - 1] = Math.abs(ay(s, paired.get(k)) - ay(s, paired.get(k - 1)));
    }

    /** Pair b after out's last, with the step the sway shows missed between them (the last re-paired). */
    private static void pairAt(Candidates s, StepPair b, double p, double alt, List<StepPair> out) {
        StepPair a = out.get(out.size() - 1);
        StepPair[] split = split(s, a, b, p, alt);
        if (split == null) {
            out.add(b);
        } else {
            out.set(out.size() - 1, split[0]);
            out.add(split[1]);
            out.add(b);
        }
    }

    /** Steps a (re-paired) and the missed one between a and b, or null when the sway shows none. */
    private static StepPair[] split(Candidates s, StepPair a, StepPair b, double p, double alt) {
        int ta = s.tick(a.max());
        int tb = s.tick(b.max());
        double d = tb - ta;
        if (d < 2 * p / RATIO
                || d > 2 * p * RATIO
                || s.breaks[a.max()] != s.breaks[b.max()]
                || Math.abs(ay(s, a) - ay(s, b)) > SAME_SIDE * alt) {
            return null;
        }
        double side = (ay(s, a) + ay(s, b)) / 2;
        double tilt = (pitchDeg(s.at(a.max())) + pitchDeg(s.at(b.max()))) / 2;
        double floor = s.settings.endMinSwing();
        int best = -1;
        for (int e = a.max() + 1; e < b.max(); e++) {
            if (!s.isMax(e)
                    || s.tick(e) - ta < p / RATIO
                    || tb - s.tick(e) < p / RATIO
                    || Math.abs(s.ay(e) - side) < OTHER_SIDE * alt
                    || Math.abs(pitchDeg(s.at(e)) - tilt) > MAX_TILT_CHANGE_DEG
                    || (best >= 0 && s.az(e) <= s.az(best))) {
                continue;
            }
            if (s.deepestBetween(a.max(), e, floor) >= 0 && s.deepestBetween(e, b.max(), floor) >= 0) {
                best = e;
            }
        }
        if (best < 0) {
            return null;
        }
        int before = s.deepestBetween(a.max(), best, floor);
        int after = s.deepestBetween(best, b.max(), floor);
        double maxHalf = s.maxHalfTicks();
        if (s.tick(after) - s.tick(best) > maxHalf || s.tick(before) - ta > maxHalf) {
            return null;
        }
        for (int e : new int[] {a.min(), before, best, after}) {
            s.reason[e] = null;
            s.orphan[e] = false;
        }
        if (a.min() != before && a.min() != after) {
            s.reason[a.min()] = RejectReason.ALTERNATION; // rule (c): a deeper minimum took its place
        }
        return new StepPair[] {new StepPair(a.max(), before), new StepPair(best, after)};
    }

    /** Sagittal tilt of the 8-sample mean acceleration, deg (X forward, Z down: gravity along +Z when upright). */
    static double pitchDeg(Extremum x) {
        return Math.toDegrees(Math.atan2(x.ax(), x.az()));
    }

    private static double ay(Candidates s, StepPair st) {
        return s.ay(st.max());
    }
}
