package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.netconsole.core.stats.Medians;

/**
 * Issue 12 section 3: steps at a walking bout's edges that real lower-back recordings show are not
 * steps, recognised by what every walking step carries and they lack (docs/DEAD_RECKONING.md section 2,
 * "Bout edges"). The last pass of {@link StepDetector}: runs on the final pairs.
 *
 * <ul>
 *   <li>Before the first heel strike the pelvis drops as the weight shifts onto the stance leg (gait
 *       initiation): a minimum of walking depth, but its maximum does not rise above the standing level,
 *       where every heel strike's impact does by a good part of the bout's typical rise: a dip without a peak
 *       (measured on a real lower back: +27 mg up, -75 mg down; a heel strike +115 / -170). At a bout's start,
 *       up to {@link #START_MAX} pairs whose maximum rises less than {@link #IMPACT} of the bout's median rise
 *       above the standing level before it, and less than {@link #DIP_RATIO} of their own dip below it, are no
 *       step (a short first step of the walk is a small heel strike, not a dip).</li>
 *   <li>After the last heel strike the body settles (0.3-0.4 s later, 10-20 mg peak to peak on a real lower
 *       back) without the alternating lateral sway of walking (+-50-116 mg at the step extrema). At a bout's
 *       end, up to {@link #END_MAX} pairs swinging under {@link #SETTLE_SWING} of the walking median (and under
 *       {@link #SETTLE_MAX}), the first of them late ({@link #LATE}), and
 *       swaying under {@link #SETTLE_SWAY} of its median are no step.</li>
 * </ul>
 * The walking medians are those of the session's steps away from bout edges; without enough of them (under
 * {@link #MIN_STEPS}) nothing is trimmed.
 */
final class BoutEdges {
    static final int START_MAX = 2;
    static final int END_MAX = 3;
    static final double IMPACT = 0.3;
    /** The weight shift is a dip without a peak: its rise under this share of its dip (a heel strike's is over 0.6). */
    static final double DIP_RATIO = 0.5;

    static final double SETTLE_SWING = 0.15;
    static final double SETTLE_SWAY = 0.5;
    /**
     * Settling's first bump comes late, over this many step periods after the last heel strike (measured 1.28 on
     * a real lower back); a closing step, the trailing foot brought alongside, keeps the walk's beat.
     */
    static final double LATE = 1.2;
    /** And never above 40 mg peak to peak (m/s^2): the settling measured on real lower backs is 10-36 mg. */
    static final double SETTLE_MAX = 0.4;

    static final int MIN_STEPS = 6;
    /** A pair of walking size swings at least this share of its bout's median (a weight-shift dip can reach half). */
    static final double WALKING = 0.6;

    /**
     * Pairs before the walk's first of walking size that the beat judges: a Parkinsonian walk (UNISS S020) takes 5
     * steps to reach it (swings 38, 51, 70, 92, 111 mg against 160), behind a weight shift in front of them.
     */
    static final int BEAT_MAX = 8;
    /**
     * A bout of at most this many pairs before the walk (no pair kept before it), the stop after it seen (no line
     * lost), is standing: a walk does not stop after one or two steps, a weight shift or standing up before it does (UNISS S011: a 53 mg pair 2 s before the walk's first heel strike; mobgap HA001 and HA002 daily
     * activities: a 620 mg pair, rising from a chair, 2 s before the walk).
     */
    static final int LONE_MAX = 2;
    /** A faint heel strike (real gait initiation: 0.28 of the walk's rise) counts when it comes within FAINT_BEAT periods. */
    static final double FAINT = 0.2;

    static final double FAINT_BEAT = 1.2;
    /** The beat before a walk's first pair of walking size: at most this many of the bout's step periods apart. */
    static final double START_BEAT = 1.35;
    /** A pair this late after the last heel strike ({@link #LATE_FAR} periods) and under this share of its bout's swing is settling. */
    static final double LATE_SMALL = 0.35;

    static final double LATE_FAR = 1.3;
    static final int STAND_MAX = 4;
    /** A standing bout's pairs all swing under this share of the session's walking median (real weight shifts: 0.13-0.2). */
    static final double STAND_SWING = 0.3;
    /** Pivot steps the turn bridge left alone lie within this many seconds of walking on both sides (the bridge's 8 s). */
    static final double TURN_S = 8.0;
    /** Seconds of candidates after a walk's last pair that show the body standing (a recording cut mid-walk shows none). */
    static final double STANDS_S = 1.0;
    /** Standing before a bout: candidates this long before its first maximum, ticks (2 s at 30 Hz). */
    private static final int STANDING_TICKS = 60;

    private BoutEdges() {}

    /** The pairs kept; those dropped get {@link RejectReason#STANDING}. {@code bout[k]}: the bout index of pair k. */
    static List<StepPair> trim(Candidates s, List<StepPair> paired, int[] bout) {
        Candidates c = s;
        double rate = s.rate;
        int n = paired.size();
        if (n < MIN_STEPS) {
            return paired;
        }
        boolean[] edge = new boolean[n];
        for (int k = 0; k < n; k++) {
            for (int d = -2; d <= 2; d++) {
                int q = k + d;
                edge[k] |= q < 0 || q >= n || bout[q] != bout[k];
            }
        }
        double[] swing = new double[n];
        double[] sway = new double[n];
        // primitive: a day's walk has 150,000 steps, and a boxed list costs a Double each
        double[] pick = new double[n]; // the values a median is taken of, in turn
        int m = 0;
        for (int k = 0; k < n; k++) {
            swing[k] = az(c, paired.get(k).max()) - az(c, paired.get(k).min());
            sway[k] = sway(c, paired, bout, k);
            if (!edge[k]) {
                pick[m++] = swing[k];
            }
        }
        if (m < MIN_STEPS) {
            return paired;
        }
        double swingMed = Medians.select(pick, m); // the whole session's: pick is refilled after each
        m = 0;
        for (int k = 1; k < n; k++) {
            if (!edge[k] && bout[k - 1] == bout[k]) {
                pick[m++] = (double) c.tick(paired.get(k).max())
                        - c.tick(paired.get(k - 1).max());
            }
        }
        double period = m == 0 ? 0 : Medians.select(pick, m);
        m = 0;
        for (int k = 0; k < n; k++) {
            if (!edge[k] && !Double.isNaN(sway[k])) {
                pick[m++] = sway[k];
            }
        }
        double swayMed = m == 0 ? Double.NaN : Medians.select(pick, m);
        boolean[] drop = new boolean[n];
        int k = 0;
        while (k < n) {
            int e = k;
            while (e + 1 < n && bout[e + 1] == bout[k]) {
                e++;
            }
            trimStart(c, paired, k, e, drop);
            int own = 0;
            for (int q = k; q <= e; q++) {
                if (!edge[q]) {
                    pick[own++] = swing[q];
                }
            }
            double boutSwing = own >= 3 ? Medians.ofFirst(pick, own) : swingMed;
            offBeatStart(c, paired, k, e, swing, boutSwing, period, drop);
            if (standingBout(c, paired, bout, k, e, swing, swingMed, rate, s.breaks, walked(drop, k))) {
                for (int q = k; q <= e; q++) {
                    drop[q] = true;
                }
            }
            // settling: from the first small pair without sway that comes late after the last heel strike (over
            // LATE step periods after the last pair swinging half as much as walking: a closing step keeps the
            // beat), all small pairs
            for (int q = Math.max(k + 1, e - END_MAX + 1); q <= e; q++) {
                int strike = q - 1; // the last heel strike: the last pair before q swinging like this bout's walking
                while (strike > k && swing[strike] < 0.5 * boutSwing) {
                    strike--;
                }
                double spacing =
                        c.tick(paired.get(q).max()) - c.tick(paired.get(strike).max());
                boolean all = !(spacing <= LATE * period);
                // so late after the step before and so small it is no walking step, sway or not (the pelvis coming back
                // over both feet sways too: a real lower back, 76 mg, 1.4 periods late)
                boolean small =
                        !(c.tick(paired.get(q).max()) - c.tick(paired.get(q - 1).max()) <= LATE_FAR * period);
                for (int r = q; r <= e && (all || small); r++) {
                    all &= swing[r] < Math.min(SETTLE_SWING * swingMed, SETTLE_MAX)
                            && (r > q || Double.isNaN(sway[r]) || !(sway[r] >= SETTLE_SWAY * swayMed));
                    small &= swing[r] < LATE_SMALL * boutSwing;
                }
                if (all || small) {
                    for (int r = q; r <= e; r++) {
                        drop[r] = true;
                    }
                    break;
                }
            }
            if (settlesInBeat(c, paired, e, swing, sway, swingMed, swayMed, rate)
                    || settlesAtStop(s, paired, k, e, swing, boutSwing)) {
                drop[e] = true;
            }
            k = e + 1;
        }
        StepPair[] strike = new StepPair[n];
        for (int q = 1; q < n; q++) {
            if (drop[q - 1] && !drop[q] && bout[q - 1] == bout[q]) {
                strike[q] =
                        firstStrike(s, paired.get(q - 1).max(), paired.get(q).max(), period, swingMed);
            }
        }
        List<StepPair> out = new ArrayList<>(n);
        for (int q = 0; q < n; q++) {
            if (drop[q]) {
                for (int x : new int[] {paired.get(q).max(), paired.get(q).min()}) {
                    s.reason[x] = RejectReason.STANDING;
                    s.orphan[x] = false;
                }
            }
        }
        for (int q = 0; q < n; q++) {
            if (strike[q] != null) {
                for (int x : new int[] {strike[q].max(), strike[q].min()}) {
                    s.reason[x] = null;
                    s.orphan[x] = false;
                }
                out.add(strike[q]);
            }
            if (!drop[q]) {
                out.add(paired.get(q));
            }
        }
        return out; // a first strike can take a dropped pair's place: the count alone does not tell a change
    }

    /**
     * The walk's first heel strike, which rule (b) rejected as too soon after a weight shift's maximum ({@code
     * shift}) that the bout edges have since dropped (a real post-stroke lower back: 0.37 s after it, at a 0.6 s
     * cadence): the highest maximum between the weight shift and the bout's first kept step ({@code next}) that
     * rule (b) alone rejected, in the walk's beat before that step (within {@link #START_BEAT} periods), swinging
     * {@link #IMPACT} of the walking median down to the deepest minimum before that step; null if none.
     */
    private static StepPair firstStrike(Candidates s, int shift, int next, double period, double swingMed) {
        int best = -1;
        for (int i = shift + 1; i < next; i++) {
            if (s.isMax(i) && s.reason[i] == RejectReason.MIN_PERIOD && (best < 0 || s.az(i) > s.az(best))) {
                best = i;
            }
        }
        if (best < 0 || !(period > 0)) {
            return null;
        }
        double d = s.tick(next) - s.tick(best);
        int min = s.deepestBetween(best, next, s.settings.endMinSwing());
        boolean strike = min >= 0
                && d <= START_BEAT * period
                && d >= period / START_BEAT
                && s.tick(min) - s.tick(best) <= s.maxHalfTicks()
                && s.az(best) - s.az(min) >= IMPACT * swingMed;
        return strike ? new StepPair(best, min) : null;
    }

    /**
     * Before the first pair of walking size (half the bout's swing) of bout [k, e], up to {@link #BEAT_MAX} earlier
     * pairs are steps only while they keep the walk's beat: from the first that comes more than {@link #START_BEAT}
     * step periods, or less than one over it, before the pair after it, or whose maximum rises less than {@link #IMPACT}
     * of the walk's heel strikes above the walk's mean level (no heel strike: weight shifts, the acquisition's start),
     * it and all before it are standing (weight shifts and fidgets come at their own
     * slow pace, 1.2 s apart on a real lower back walking 0.57 s steps; gait initiation keeps the beat).
     */
    private static void offBeatStart(
            Candidates c,
            List<StepPair> paired,
            int k,
            int e,
            double[] swing,
            double boutSwing,
            double period,
            boolean[] drop) {
        if (!(period > 0)) {
            return;
        }
        int first = k;
        while (first <= e && swing[first] < WALKING * boutSwing) {
            first++;
        }
        if (first > e || first - k > BEAT_MAX) {
            return;
        }
        List<Double> beat = new ArrayList<>(); // the walk's own beat and levels from its first pair of walking size
        List<Double> tops = new ArrayList<>();
        List<Double> bottoms = new ArrayList<>();
        for (int q = first; q <= e && tops.size() < 16; q++) {
            tops.add(az(c, paired.get(q).max()));
            bottoms.add(az(c, paired.get(q).min()));
            if (q > first) {
                beat.add((double) c.tick(paired.get(q).max())
                        - c.tick(paired.get(q - 1).max()));
            }
        }
        if (beat.size() >= 3) {
            period = median(beat);
        }
        double top = median(tops);
        double mid = (top + median(bottoms)) / 2; // g cos(tilt): the walk's mean az, the standing level
        for (int q = first - 1; q >= k; q--) {
            double d = c.tick(paired.get(q + 1).max()) - c.tick(paired.get(q).max());
            // a heel strike rises over IMPACT of the walk's; a weaker one (gait initiation) must come right in the beat
            double rise = (az(c, paired.get(q).max()) - mid) / (top - mid);
            boolean strike = rise >= IMPACT || rise >= FAINT && d <= FAINT_BEAT * period && q + 1 == first;
            if (d > START_BEAT * period || d < period / START_BEAT || !strike) {
                for (int r = k; r <= q; r++) {
                    drop[r] = true;
                }
                return;
            }
        }
    }

    /**
     * The body settling 0.3-0.4 s after the last heel strike, in the walk's cadence (issue 12: 10-20 mg peak to peak,
     * no lateral sway): the last pair {@code e} of a bout after which the walk has ended (no other pair within
     * {@link #TURN_S}, so no turn) and the recording goes on while the body stands, swinging like settling (under
     * {@link #SETTLE_SWING} of the walking median and {@link #SETTLE_MAX}) and swaying under {@link #SETTLE_SWAY} of
     * the walking median sway. A closing step sways the pelvis over the other foot and stays.
     */
    private static boolean settlesInBeat(
            Candidates c,
            List<StepPair> paired,
            int e,
            double[] swing,
            double[] sway,
            double swingMed,
            double swayMed,
            double rate) {
        int min = paired.get(e).min();
        boolean ended = e + 1 == paired.size() || c.tick(paired.get(e + 1).max()) - c.tick(min) > TURN_S * rate;
        return ended
                && c.tick(c.size() - 1) - c.tick(min) > STANDS_S * rate
                && swing[e] < Math.min(SETTLE_SWING * swingMed, SETTLE_MAX)
                && sway[e] < SETTLE_SWAY * swayMed;
    }

    /**
     * The body settling right after a closing step at a stop inside a session (issue 12 section 3: 10-20 mg peak to
     * peak): the last pair {@code e} of bout [k, e], right after a pair of walking size (half the bout's swing), the
     * body standing after it (no pair for {@link #STANDS_S}, and a walk after that: the walk's end is
     * {@link #settlesInBeat}'s), no line lost between its maximum and minimum (a lost line there may have held a
     * deeper minimum), swinging under {@link #SETTLE_SWING} of the bout's walking swing and {@link #SETTLE_MAX}, is no
     * step whatever its sway: at a stop the pelvis comes to rest over both feet and ay shifts with it, which the sway
     * measure cannot tell from alternation. Real bout ends' last steps swing 0.27-0.74 of their bout, real steps
     * inside walks at least 0.17; the settling after a closing step 0.11-0.26 (docs/ACCURACY.md "Branch ends2",
     * "Branch ends5", "Branch dist12").
     */
    private static boolean settlesAtStop(
            Candidates s, List<StepPair> paired, int k, int e, double[] swing, double boutSwing) {
        if (e - k < 3
                || !(swing[e] < Math.min(SETTLE_SWING * boutSwing, SETTLE_MAX))
                || !(swing[e - 1] >= 0.5 * boutSwing)) {
            return false; // a walk fading out over several small steps keeps them (the bout ends' chain)
        }
        if (e + 1 == paired.size()) {
            return false; // the walk's end: settlesInBeat judges it
        }
        int min = paired.get(e).min();
        return s.tick(paired.get(e + 1).max()) - s.tick(min) > STANDS_S * s.rate
                && s.breaks[paired.get(e).max()] == s.breaks[min];
    }

    /**
     * Bout [k, e] is standing when it has at most {@link #STAND_MAX} pairs, all swinging under {@link #STAND_SWING} of
     * the session's walking median, and it does not lie between two other bouts within {@link #TURN_S} of it on both
     * sides (pivot steps of a turn that the turn bridge could not join stay): weight shifts before a walk, turning in
     * place after it, fidgets during a long stop. And when it has at most {@link #LONE_MAX} pairs of any size, no pair
     * before it is kept (before the walk) and no line is lost until the next bout: one or two steps and a stand.
     */
    private static boolean standingBout(
            Candidates c,
            List<StepPair> paired,
            int[] bout,
            int k,
            int e,
            double[] swing,
            double swingMed,
            double rate,
            int[] breaks,
            boolean walked) {
        if (e - k + 1 > STAND_MAX) {
            return false;
        }
        boolean before =
                k > 0 && c.tick(paired.get(k).max()) - c.tick(paired.get(k - 1).min()) <= TURN_S * rate;
        boolean after = e + 1 < paired.size()
                && c.tick(paired.get(e + 1).max()) - c.tick(paired.get(e).min()) <= TURN_S * rate;
        // no line lost up to the next bout's first heel strike: the stop after a lone bout is seen standing
        int next = e + 1 < paired.size() ? paired.get(e + 1).max() : c.size() - 1;
        boolean seen = breaks[next] == breaks[paired.get(k).max()];
        return !(before && after) && all(swing, k, e, STAND_SWING * swingMed)
                || !walked && e - k + 1 <= LONE_MAX && seen;
    }

    /** Whether a pair before k is kept: the walk has begun. */
    private static boolean walked(boolean[] drop, int k) {
        for (int q = 0; q < k; q++) {
            if (!drop[q]) {
                return true;
            }
        }
        return false;
    }

    /** Whether pairs k..e all swing under {@code limit}. */
    private static boolean all(double[] swing, int k, int e, double limit) {
        for (int q = k; q <= e; q++) {
            if (!(swing[q] < limit)) {
                return false;
            }
        }
        return true;
    }

    /** Drops up to START_MAX pairs at the start of bout [k, e] whose maximum shows no heel-strike impact. */
    private static void trimStart(Candidates c, List<StepPair> paired, int k, int e, boolean[] drop) {
        int first = paired.get(k).max();
        double level = standingLevel(c, first);
        if (Double.isNaN(level) || e - k + 1 < 2 * START_MAX + 2) {
            return;
        }
        // unboxed, and a selection: a day's walk has bouts of thousands of steps
        double[] rise = new double[e - k - START_MAX + 1];
        for (int q = k + START_MAX; q <= e; q++) {
            rise[q - k - START_MAX] = riseAt(c, paired, level, q); // a method: compiled by invocation, not OSR
        }
        double med = Medians.select(rise, rise.length);
        if (!(med > 0)) {
            return;
        }
        for (int q = k; q < k + START_MAX; q++) {
            double up = az(c, paired.get(q).max()) - level;
            double dip = level - az(c, paired.get(q).min());
            if (!(up < IMPACT * med && up < DIP_RATIO * dip)) {
                break;
            }
            drop[q] = true;
        }
    }

    /** Pair q's maximum above the standing level. */
    private static double riseAt(Candidates c, List<StepPair> paired, double level, int q) {
        return az(c, paired.get(q).max()) - level;
    }

    /** Median az of the candidates in the {@link #STANDING_TICKS} before candidate {@code first}; NaN if under 4. */
    private static double standingLevel(Candidates c, int first) {
        int t = c.tick(first);
        double[] v = new double[64];
        int m = 0;
        for (int i = first - 1; i >= 0 && t - c.tick(i) <= STANDING_TICKS && m < v.length; i--) {
            v[m++] = c.az(i);
        }
        if (m < 4) {
            return Double.NaN;
        }
        Arrays.sort(v, 0, m);
        return m % 2 == 1 ? v[m / 2] : (v[m / 2 - 1] + v[m / 2]) / 2;
    }

    /**
     * Lateral sway at pair k: how far its minimum's ay lies from the mean of the two minima before it in its bout
     * when the three alternate (walking sways left and right, so it lies far on one side), 0 when they drift one
     * way; NaN without two such minima.
     */
    private static double sway(Candidates c, List<StepPair> paired, int[] bout, int k) {
        if (k < 2 || bout[k - 1] != bout[k] || bout[k - 2] != bout[k]) {
            return Double.NaN;
        }
        return alternatingSway(
                c.ay(paired.get(k).min()),
                c.ay(paired.get(k - 1).min()),
                c.ay(paired.get(k - 2).min()));
    }

    /**
     * How far a minimum's ay {@code a} lies from the mean of the two minima's before it ({@code b}, then {@code d})
     * when the three alternate, else 0: a drift to one side (the pelvis coming back over both feet) is no sway,
     * walking turns back.
     */
    static double alternatingSway(double a, double b, double d) {
        return Math.signum(a - b) == Math.signum(b - d) ? 0 : Math.abs(a - (b + d) / 2);
    }

    private static double az(Candidates c, int i) {
        return c.az(i);
    }

    private static double median(List<Double> v) {
        return Medians.ofFirst(v.stream().mapToDouble(Double::doubleValue).toArray(), v.size());
    }
}
