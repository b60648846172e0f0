package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * Step detection (ALGORITHM.md section 2, paper eq. 7 and its three rules) over candidate
 * extrema in time order. See {@link DetectorSettings} for how the thresholds adapt. Rule (c) is
 * applied as "keep the more extreme": of two maxima with no accepted minimum between, the higher
 * stays, so a double peak or a lost line costs the weaker extremum, not the step. Pure function.
 *
 * <p>A step period (maximum to maximum) enters the running median behind the minimum period only
 * when no extremum line was lost between the two maxima: across a lost line it spans two steps,
 * and at the start of a bout (median just reset) one such value sets the minimum period to a whole
 * step period, so every other step is rejected and the periods measured then keep it there.
 *
 * <p>After rules (a)-(c), the turn bridge and the bout ends (docs/DEAD_RECKONING.md section 2) take
 * the short, low-swing steps of a turn and of a bout's start and end that rule (a) rejected.
 */
public final class StepDetector {
    /**
     * A candidate dropped by rule (b) or (c) is still evidence of walking (an extremum whose partner
     * line was lost, or a double peak) when it reaches half the typical step excursion from the
     * baseline during a walking bout; standing noise after a stop (swing reset) never qualifies.
     */
    private static final double ORPHAN_SWING = 0.5;
    /** Largest step period, relative to the learnt median, taken as cadence rather than as a lost step. */
    private static final double MAX_PERIOD_JUMP = 1.6;
    /**
     * A step swinging this many times the running median of its bout (half-swings) starts the walk afresh: the
     * pairs before were standing (weight shifts 30-70 mg peak to peak against 270-300 mg of walking on a real lower
     * back), so their period and swing are forgotten. A walk's own first steps swing at least half as much.
     */
    private static final double SWING_JUMP = 2.5;

    private final DetectorSettings settings;

    public StepDetector(DetectorSettings settings) {
        this.settings = settings;
    }

    public DetectedSteps detect(List<Extremum> candidates, double sampleRateHz) {
        int n = candidates.size();
        RejectReason[] reason = new RejectReason[n]; // null: accepted
        boolean[] orphan = new boolean[n];
        int[] breaks = lineBreaks(candidates);
        double[] periodAt = new double[n]; // of each candidate rules (a)-(c) accepted: the learnt step period then
        double[] deltaAt = new double[n]; // and rule (a)'s threshold
        List<Integer> accepted = applyRules(candidates, sampleRateHz, reason, orphan, periodAt, deltaAt, breaks);
        double maxHalfTicks = settings.maxHalfStepS() * sampleRateHz;
        if (settings.turnMaxS() > 0) {
            accepted = bridgeTurns(candidates, accepted, sampleRateHz, reason, orphan, breaks);
        }
        if (settings.endMaxSteps() > 0) {
            accepted = extendBouts(candidates, accepted, sampleRateHz, reason, orphan);
        }
        List<int[]> paired = pair(candidates, accepted, maxHalfTicks, reason);
        if (closeBouts(candidates, accepted, maxHalfTicks, reason, periodAt, deltaAt, breaks, paired)) {
            paired.sort(java.util.Comparator.comparingInt(st -> candidates.get(st[0]).tick()));
        }
        paired = BoutEdges.trim(candidates, paired, bouts(candidates, paired, sampleRateHz), reason, orphan, sampleRateHz);
        ExtremumColumns.Builder pairs = new ExtremumColumns.Builder(2 * paired.size()); // a day's walk: 350,000 steps
        for (int[] st : paired) {
            pairs.add(candidates.get(st[0]));
            pairs.add(candidates.get(st[1]));
        }
        long[] rejected = new long[RejectReason.values().length];
        List<Extremum> orphans = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            if (reason[i] != null) {
                rejected[reason[i].ordinal()]++;
            }
            if (reason[i] == RejectReason.UNPAIRED || (orphan[i] && reason[i] != null)) {
                orphans.add(candidates.get(i));
            }
        }
        Map<RejectReason, Long> byReason = new EnumMap<>(RejectReason.class);
        for (RejectReason r : RejectReason.values()) {
            byReason.put(r, rejected[r.ordinal()]);
        }
        orphans.sort(java.util.Comparator.comparingInt(Extremum::tick));
        ExtremumColumns both = pairs.build();
        return new DetectedSteps(both.everyOther(0), both.everyOther(1), candidates.size(), byReason, orphans);
    }

    /** Bout index of each pair: a new bout after a stop (max-to-max over the stop time of the median period). */
    private int[] bouts(List<Extremum> c, List<int[]> paired, double rate) {
        int n = paired.size();
        int[] out = new int[n];
        double[] gaps = new double[Math.max(0, n - 1)];
        int g = 0;
        for (int k = 1; k < n; k++) {
            double d = c.get(paired.get(k)[0]).tick() - c.get(paired.get(k - 1)[0]).tick();
            if (d <= settings.stopMinS() * rate) {
                gaps[g++] = d;
            }
        }
        Arrays.sort(gaps, 0, g);
        double p = g == 0 ? 0 : gaps[g / 2];
        double stop = Math.max(settings.stopMinS() * rate, settings.stopFactor() * p);
        for (int k = 1; k < n; k++) {
            double d = c.get(paired.get(k)[0]).tick() - c.get(paired.get(k - 1)[0]).tick();
            out[k] = out[k - 1] + (d > stop ? 1 : 0);
        }
        return out;
    }

    /** Rules (a)-(c) with the adaptive threshold, in one pass; returns the accepted candidates' indices. */
    private List<Integer> applyRules(List<Extremum> candidates, double sampleRateHz, RejectReason[] reason,
                                     boolean[] orphan, double[] periodAt, double[] deltaAt, int[] breaks) {
        DetectorSettings s = settings;
        // Baseline: midway between the typical maximum and the typical minimum of the last candidates,
        // a level that tracks g*cos(tilt) whether the subject walks (clusters apart) or stands (together).
        Ring maxLevels = new Ring(Math.max(1, s.baselineWindow() / 2));
        Ring minLevels = new Ring(Math.max(1, s.baselineWindow() / 2));
        Ring swing = new Ring(s.swingWindow());
        Ring period = new Ring(s.swingWindow());
        double minPeriodTicks = s.minPeriodS() * sampleRateHz;
        double maxHalfTicks = s.maxHalfStepS() * sampleRateHz;
        double stopMinTicks = s.stopMinS() * sampleRateHz;
        List<Integer> accepted = new ArrayList<>();
        int lastStepMaxTick = Integer.MIN_VALUE;
        int lastStepMaxAt = -1;
        for (int i = 0; i < candidates.size(); i++) {
            Extremum c = candidates.get(i);
            (c.max() ? maxLevels : minLevels).add(c.az());
            double b;
            if (maxLevels.size() > 0 && minLevels.size() > 0) {
                b = (maxLevels.median() + minLevels.median()) / 2;
            } else {
                // first candidates: the acceleration's direction is roughly gravity's, so g*cos(tilt)
                double norm = Math.sqrt(c.ax() * c.ax() + c.ay() * c.ay() + c.az() * c.az());
                b = norm > 0 ? Extremum.G * c.az() / norm : Extremum.G;
            }
            Extremum last = accepted.isEmpty() ? null : candidates.get(accepted.get(accepted.size() - 1));
            double medPeriod = period.median();
            if (last != null && c.tick() - last.tick() > Math.max(stopMinTicks, s.stopFactor() * (Double.isNaN(medPeriod) ? 0 : medPeriod))) {
                swing.clear(); // a stop: the next bout may walk differently
                period.clear();
                medPeriod = Double.NaN;
                lastStepMaxTick = Integer.MIN_VALUE;
                lastStepMaxAt = -1;
                last = null; // and alternation starts afresh: what came before the stop cannot pair across it
            }
            double sw = swing.median();
            double d = Math.max(s.minDelta(), Double.isNaN(sw) ? 0 : s.relativeThreshold() * sw);
            if (c.max() ? c.az() < b + d : c.az() > b - d) {
                reason[i] = RejectReason.THRESHOLD;
                continue;
            }
            // the firmware's extrema alternate: two of a kind next to each other are a lost line between them
            boolean lostBetween = last != null && last.max() == c.max() && accepted.get(accepted.size() - 1) == i - 1
                    && breaks[i - 1] != breaks[i];
            if (last != null && last.max() == c.max() && !lostBetween) {
                boolean moreExtreme = c.max() ? c.az() > last.az() : c.az() < last.az();
                int weaker = i;
                if (moreExtreme) {
                    weaker = accepted.set(accepted.size() - 1, i);
                }
                if (!Double.isNaN(sw) && Math.abs(candidates.get(weaker).az() - b) >= ORPHAN_SWING * sw) {
                    orphan[weaker] = true;
                }
                reason[weaker] = RejectReason.ALTERNATION;
                continue;
            }
            // two of a kind across lost lines: the extremum between them was lost; the first stays accepted, left
            // unpaired (an orphan for gap compensation), and this one pairs with what follows
            Extremum prevSame = lostBetween ? last
                    : last == null ? null : accepted.size() >= 2 ? candidates.get(accepted.get(accepted.size() - 2)) : null;
            double minP = Math.max(minPeriodTicks, Double.isNaN(medPeriod) ? 0 : s.periodFraction() * medPeriod);
            if (prevSame != null && c.tick() - prevSame.tick() < minP) {
                if (swing.size() >= 2 && Math.abs(c.az() - b) > 2 * SWING_JUMP * sw) {
                    // far beyond the small pairs whose beat set the minimum period: the walk starts here (a period
                    // learnt on weight shifts is twice the walk's step, below)
                    swing.clear();
                    period.clear();
                    lastStepMaxTick = Integer.MIN_VALUE;
                } else {
                    if (!Double.isNaN(sw) && Math.abs(c.az() - b) >= ORPHAN_SWING * sw) {
                        orphan[i] = true;
                    }
                    reason[i] = RejectReason.MIN_PERIOD;
                    continue;
                }
            }
            accepted.add(i);
            periodAt[i] = medPeriod;
            deltaAt[i] = d;
            if (!c.max() && last != null && c.tick() - last.tick() <= maxHalfTicks) {
                double half = (last.az() - c.az()) / 2;
                if (swing.size() >= 2 && half > SWING_JUMP * swing.median()) {
                    // the walk starts here: the small pairs before were weight shifts, and their slow beat learnt as
                    // the cadence would make rule (b) reject every other step of the walk (a real lower back)
                    swing.clear();
                    period.clear();
                    lastStepMaxTick = Integer.MIN_VALUE;
                }
                swing.add(half);
                int p = last.tick() - lastStepMaxTick;
                int lastAt = accepted.get(accepted.size() - 2);
                // a period across a lost line, or well over the learnt one (a missed extremum), is a step lost
                // in between, not the cadence, which does not halve from one step to the next; learnt, it would
                // make rule (b) reject every other real step from then on
                if (lastStepMaxTick != Integer.MIN_VALUE && p <= stopMinTicks && breaks[lastAt] == breaks[lastStepMaxAt]
                        && (period.size() < 3 || p <= MAX_PERIOD_JUMP * period.median())) {
                    period.add(p);
                }
                lastStepMaxTick = last.tick();
                lastStepMaxAt = lastAt;
            }
        }
        return accepted;
    }

    /**
     * Steps from accepted extrema in time order: a maximum and the minimum right after it, within
     * {@code maxHalfTicks}; any other accepted extremum is marked {@link RejectReason#UNPAIRED}.
     */
    private static List<int[]> pair(List<Extremum> c, List<Integer> accepted, double maxHalfTicks, RejectReason[] reason) {
        List<int[]> steps = new ArrayList<>();
        int j = 0;
        while (j < accepted.size()) {
            int e = accepted.get(j);
            if (c.get(e).max() && j + 1 < accepted.size() && !c.get(accepted.get(j + 1)).max()
                    && c.get(accepted.get(j + 1)).tick() - c.get(e).tick() <= maxHalfTicks) {
                steps.add(new int[] {e, accepted.get(j + 1)});
                j += 2;
            } else {
                if (reason != null) {
                    reason[e] = RejectReason.UNPAIRED;
                }
                j++;
            }
        }
        return steps;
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
    private static boolean closeBouts(List<Extremum> c, List<Integer> accepted, double maxHalfTicks,
                                      RejectReason[] reason, double[] periodAt, double[] deltaAt, int[] breaks,
                                      List<int[]> paired) {
        boolean added = false;
        for (int j = 1; j < accepted.size(); j++) {
            int e = accepted.get(j);
            int before = accepted.get(j - 1);
            double period = periodAt[e];
            if (reason[e] != RejectReason.UNPAIRED || !c.get(e).max() || c.get(before).max() || reason[before] != null
                    || Double.isNaN(period) || period <= 0 || c.get(e).tick() - c.get(before).tick() > period) {
                continue;
            }
            int until = j + 1 < accepted.size() ? accepted.get(j + 1) : c.size();
            double window = Math.min(period, maxHalfTicks);
            int best = -1;
            for (int ci = e + 1; ci < until && c.get(ci).tick() - c.get(e).tick() <= window; ci++) {
                if (!c.get(ci).max() && (best < 0 || c.get(ci).az() < c.get(best).az())) {
                    best = ci;
                }
            }
            if (best < 0 || c.get(e).az() - c.get(best).az() < deltaAt[e]) {
                continue;
            }
            if (breaks[best] != breaks[before]) {
                continue;
            }
            paired.add(new int[] {e, best});
            reason[e] = null;
            reason[best] = null;
            added = true;
        }
        return added;
    }

    /**
     * The turn bridge (docs/DEAD_RECKONING.md section 2): a "stop" of at most {@code turnMaxS} between two
     * walking bouts is re-read as walking when (1) the magnetic heading turned by at least {@code turnMinDeg}
     * from the last stride before it to the first stride after it, and (2) chains of maxima that keep the
     * cadence cross it: forward from the bout before and backward from the bout after, each next maximum is
     * the highest one within the bout's period divided / multiplied by {@code turnPeriodRatio}, with a minimum
     * between the two at least {@code turnMinSwing} below both, and the two chains meet a step period apart.
     * Standing noise fails (1) unless the subject turned on the spot, and (2) always: its extrema sit at the
     * noise floor or off the cadence, and the chains must cross the whole stop. Extrema of the stop that the
     * bridge leaves out keep their rejection.
     */
    private List<Integer> bridgeTurns(List<Extremum> c, List<Integer> accepted, double rate, RejectReason[] reason,
                                      boolean[] orphan, int[] breaks) {
        DetectorSettings s = settings;
        Lost lost = new Lost(breaks, strong(c.size(), accepted, orphan));
        double maxHalfTicks = s.maxHalfStepS() * rate;
        List<int[]> steps = pair(c, accepted, maxHalfTicks, null);
        boolean[] acc = flags(c.size(), accepted);
        boolean changed = false;
        for (int k = 0; k + 1 < steps.size(); k++) {
            int[] a = steps.get(k);
            int[] b = steps.get(k + 1);
            if (c.get(b[0]).tick() - c.get(a[0]).tick() <= s.stopMinS() * rate) {
                continue; // within a bout (the cheap test first: most step pairs are)
            }
            double pa = boutPeriod(c, steps, k, -1, rate);
            if (Double.isNaN(pa)) {
                continue;
            }
            // a lone step inside the turn (one pivot step that passed rule (a), or a step whose neighbours' lines
            // were lost) has no cadence of its own: the next bout with one is the far side
            int kb = k + 1;
            double pb = boutPeriod(c, steps, kb, +1, rate);
            while (Double.isNaN(pb) && kb + 1 < steps.size()
                    && c.get(steps.get(kb + 1)[0]).tick() - c.get(a[1]).tick() <= s.turnMaxS() * rate) {
                pb = boutPeriod(c, steps, ++kb, +1, rate);
            }
            if (Double.isNaN(pb)) {
                continue;
            }
            b = steps.get(kb);
            int t0 = c.get(a[1]).tick();
            int t1 = c.get(b[0]).tick();
            double stop = Math.max(s.stopMinS() * rate, s.stopFactor() * pa);
            if (c.get(b[0]).tick() - c.get(a[0]).tick() <= stop || t1 - t0 > s.turnMaxS() * rate) {
                continue; // not a stop, or too long for a turn
            }
            if (headingTurnDeg(c, steps, k, kb) < s.turnMinDeg()) {
                continue;
            }
            List<Integer> fwd = chain(c, a, b, pa, true, lost);
            List<Integer> bwd = chain(c, a, b, pb, false, lost);
            List<Integer> span = join(c, a, b, fwd, bwd, Math.max(pa, pb), lost);
            if (span == null) {
                continue;
            }
            // the span's extrema are the chain's: what rules (a)-(c) accepted there and the chain left out goes
            for (int e = a[0] + 1; e < b[0]; e++) {
                if (acc[e] && !span.contains(e)) {
                    reason[e] = RejectReason.UNPAIRED;
                    acc[e] = false;
                }
            }
            for (int e : span) {
                reason[e] = null;
                orphan[e] = false;
                acc[e] = true;
            }
            changed = true;
        }
        return changed ? indices(acc) : accepted;
    }

    /** Extrema of walking strength: accepted by rules (a)-(c), or orphans (see {@link #ORPHAN_SWING}). */
    private static boolean[] strong(int n, List<Integer> accepted, boolean[] orphan) {
        boolean[] out = flags(n, accepted);
        for (int e = 0; e < n; e++) {
            out[e] |= orphan[e];
        }
        return out;
    }

    /**
     * Where extremum lines were lost ({@link #lineBreaks}), for the chains: a chain of maxima may cross a lost
     * minimum to a maximum of walking strength (its swing cannot be measured against a minimum that never
     * arrived, and standing noise does not reach walking strength), and the bridge may cross a hole of lost
     * heel strikes that keeps the cadence.
     */
    private record Lost(int[] breaks, boolean[] strong) {
        /** For the bout ends: with no heading cue there, a chain does not cross lost lines. */
        static final Lost NONE = new Lost(null, null);

        boolean between(int i, int j) {
            return breaks != null && breaks[Math.max(i, j)] != breaks[Math.min(i, j)];
        }

        boolean crossable(int from, int to) {
            return between(from, to) && strong[to];
        }
    }

    private static boolean[] flags(int n, List<Integer> accepted) {
        boolean[] acc = new boolean[n];
        for (int e : accepted) {
            acc[e] = true;
        }
        return acc;
    }

    private static List<Integer> indices(boolean[] acc) {
        List<Integer> out = new ArrayList<>();
        for (int e = 0; e < acc.length; e++) {
            if (acc[e]) {
                out.add(e);
            }
        }
        return out;
    }

    /**
     * Bout ends (docs/DEAD_RECKONING.md section 2): a walk slows into a stop and starts out of one over a step or
     * two whose swing fails rule (a). Up to {@code endMaxSteps} such steps are added at each end of a bout of at
     * least two steps when they keep its cadence (the chain of maxima of the turn bridge) and swing at least
     * {@code endMinSwing} peak-to-peak; with no heading cue here, that floor is what keeps standing noise out.
     */
    private List<Integer> extendBouts(List<Extremum> c, List<Integer> accepted, double rate, RejectReason[] reason,
                                      boolean[] orphan) {
        DetectorSettings s = settings;
        List<int[]> steps = pair(c, accepted, s.maxHalfStepS() * rate, null);
        boolean[] acc = flags(c.size(), accepted);
        // one cadence change only (into the slow-down, about 30%): without the turn's heading cue, the wide
        // window of the bridge would let the first standing wiggle after a bout pass for a step
        double ratio = Math.sqrt(s.turnPeriodRatio());
        boolean changed = false;
        for (int k = 0; k < steps.size(); k++) {
            double stop = s.stopMinS() * rate;
            boolean startsBout = k == 0 || c.get(steps.get(k)[0]).tick() - c.get(steps.get(k - 1)[0]).tick() > stop;
            boolean endsBout = k + 1 == steps.size() || c.get(steps.get(k + 1)[0]).tick() - c.get(steps.get(k)[0]).tick() > stop;
            if (startsBout == endsBout) {
                continue; // inside a bout, or a lone step: no cadence to follow
            }
            double p = boutPeriod(c, steps, k, endsBout ? -1 : +1, rate);
            if (Double.isNaN(p)) {
                continue;
            }
            int[] st = steps.get(k);
            List<Integer> add = new ArrayList<>();
            if (endsBout) {
                int hi = k + 1 < steps.size() ? steps.get(k + 1)[0] : c.size();
                List<Integer> max = chain(c, st[0], hi, st[0], p, ratio, true, s.endMinSwing(), s.endMaxSteps(), Lost.NONE);
                int prev = st[0];
                for (int m : max) {
                    add.add(deepestBetween(c, prev, m, s.endMinSwing()));
                    add.add(m);
                    prev = m;
                }
                // the last maximum's own minimum: the deepest within half a (tolerant) period after it
                int last = -1;
                for (int q = prev + 1; q < hi && c.get(q).tick() - c.get(prev).tick() <= 0.5 * ratio * p; q++) {
                    if (!c.get(q).max() && (last < 0 || c.get(q).az() < c.get(last).az())) {
                        last = q;
                    }
                }
                if (max.isEmpty()) {
                    continue;
                }
                if (last >= 0 && c.get(last).az() <= c.get(prev).az() - s.endMinSwing()) {
                    add.add(last);
                } else {
                    add.remove(add.size() - 1); // a maximum with no minimum is no step
                }
                for (int e = st[0] + 1; e <= add.get(add.size() - 1); e++) {
                    if (acc[e] && !add.contains(e)) {
                        reason[e] = RejectReason.UNPAIRED;
                        acc[e] = false;
                    }
                }
            } else {
                int lo = k > 0 ? steps.get(k - 1)[1] : -1;
                List<Integer> max = new ArrayList<>(chain(c, lo, st[0], st[0], p, ratio, false, s.endMinSwing(), s.endMaxSteps(),
                        Lost.NONE));
                // the earliest maximum must rise from a minimum of its own, within half a (wide) period before it:
                // else it is a standing wiggle in front of the first step's deep onset minimum
                if (!max.isEmpty()) {
                    int first = max.get(max.size() - 1);
                    boolean rises = false;
                    for (int q = first - 1; q > lo && c.get(first).tick() - c.get(q).tick() <= 0.5 * ratio * p; q--) {
                        rises |= !c.get(q).max() && c.get(q).az() <= c.get(first).az() - s.endMinSwing();
                    }
                    if (!rises) {
                        max.remove(max.size() - 1);
                    }
                }
                int next = st[0];
                for (int m : max) {
                    add.add(deepestBetween(c, m, next, s.endMinSwing()));
                    add.add(m);
                    next = m;
                }
                if (max.isEmpty()) {
                    continue;
                }
                for (int e = max.get(max.size() - 1); e < st[0]; e++) {
                    if (acc[e] && !add.contains(e)) {
                        reason[e] = RejectReason.UNPAIRED;
                        acc[e] = false;
                    }
                }
            }
            for (int e : add) {
                reason[e] = null;
                orphan[e] = false;
                acc[e] = true;
            }
            changed |= !add.isEmpty();
        }
        return changed ? indices(acc) : accepted;
    }

    /** Median max-to-max spacing of up to {@code swingWindow} contiguous steps from step k going {@code dir}; NaN if none. */
    private double boutPeriod(List<Extremum> c, List<int[]> steps, int k, int dir, double rate) {
        double stopTicks = settings.stopMinS() * rate;
        Ring r = new Ring(settings.swingWindow());
        for (int j = k; j + dir >= 0 && j + dir < steps.size() && r.size() < settings.swingWindow(); j += dir) {
            int d = Math.abs(c.get(steps.get(j + dir)[0]).tick() - c.get(steps.get(j)[0]).tick());
            if (d > stopTicks) {
                break;
            }
            r.add(d);
        }
        return r.size() == 0 ? Double.NaN : r.median();
    }

    /**
     * Magnetic heading change, deg, between the last stride (up to two steps) before the gap after step k and
     * the first stride after it: the mean field of each stride projected on the plane normal to the mean
     * acceleration of both (gravity; a stride's walking accelerations cancel in its mean). Uncalibrated, so hard
     * iron shrinks a turn rather than inventing one.
     */
    private static double headingTurnDeg(List<Extremum> c, List<int[]> steps, int k, int kb) {
        double[] g = new double[3];
        double[] ma = new double[3];
        double[] mb = new double[3];
        for (int j = Math.max(0, k - 1); j <= k; j++) {
            add(c, steps.get(j), g, ma);
        }
        for (int j = kb; j <= Math.min(steps.size() - 1, kb + 1); j++) {
            add(c, steps.get(j), g, mb);
        }
        double gn = Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        if (!(gn > 0)) {
            return 0;
        }
        for (int i = 0; i < 3; i++) {
            g[i] /= gn;
        }
        double[] ha = horizontal(ma, g);
        double[] hb = horizontal(mb, g);
        double na = Math.sqrt(ha[0] * ha[0] + ha[1] * ha[1] + ha[2] * ha[2]);
        double nb = Math.sqrt(hb[0] * hb[0] + hb[1] * hb[1] + hb[2] * hb[2]);
        if (!(na > 0) || !(nb > 0)) {
            return 0;
        }
        double cos = (ha[0] * hb[0] + ha[1] * hb[1] + ha[2] * hb[2]) / (na * nb);
        return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos))));
    }

    private static void add(List<Extremum> c, int[] step, double[] g, double[] m) {
        for (int e : step) {
            Extremum x = c.get(e);
            g[0] += x.ax();
            g[1] += x.ay();
            g[2] += x.az();
            m[0] += x.mx();
            m[1] += x.my();
            m[2] += x.mz();
        }
    }

    private static double[] horizontal(double[] m, double[] g) {
        double d = m[0] * g[0] + m[1] * g[1] + m[2] * g[2];
        return new double[] {m[0] - d * g[0], m[1] - d * g[1], m[2] - d * g[2]};
    }

    /**
     * Maxima keeping the cadence into the gap between steps a and b, forward from a's maximum or backward
     * from b's, in search order. Heel strikes make the sharp maxima; the broad mid-stance minima wander, so
     * the rhythm is followed on the maxima and each step's minimum is the deepest one between two maxima.
     */
    private List<Integer> chain(List<Extremum> c, int[] a, int[] b, double p0, boolean forward, Lost lost) {
        return chain(c, a[0], b[0], forward ? a[0] : b[0], p0, settings.turnPeriodRatio(), forward, settings.turnMinSwing(),
                Integer.MAX_VALUE, lost);
    }

    /** Maxima at the cadence (period within p0 / ratio .. p0 * ratio) from {@code ref} strictly between lo and hi, at most {@code cap}. */
    private List<Integer> chain(List<Extremum> c, int lo, int hi, int ref, double p0, double ratio, boolean forward,
                                double floor, int cap, Lost lost) {
        double dLo = p0 / ratio;
        double dHi = p0 * ratio;
        List<Integer> out = new ArrayList<>();
        while (out.size() < cap) {
            int best = -1;
            for (int j = forward ? ref + 1 : ref - 1; forward ? j < hi : j > lo; j += forward ? 1 : -1) {
                Extremum x = c.get(j);
                double d = Math.abs(x.tick() - c.get(ref).tick());
                if (d > dHi) {
                    break;
                }
                if (x.max() && d >= dLo && (best < 0 || x.az() > c.get(best).az())) {
                    best = j;
                }
            }
            if (best < 0 || (deepestBetween(c, Math.min(ref, best), Math.max(ref, best), floor) < 0
                    && !lost.crossable(ref, best))) {
                return out;
            }
            out.add(best);
            ref = best;
        }
        return out;
    }

    /** The deepest minimum strictly between candidates i and j standing {@code minSwing} below both; -1 if none. */
    private static int deepestBetween(List<Extremum> c, int i, int j, double minSwing) {
        int best = -1;
        for (int q = i + 1; q < j; q++) {
            if (!c.get(q).max() && (best < 0 || c.get(q).az() < c.get(best).az())) {
                best = q;
            }
        }
        double floor = Math.min(c.get(i).az(), c.get(j).az()) - minSwing;
        return best >= 0 && c.get(best).az() <= floor ? best : -1;
    }

    /**
     * The bridged span's extrema (time order, maximum-minimum pairs from a's maximum up to b's maximum,
     * exclusive of both): the forward and the backward chain of maxima joined where they meet, each step's
     * minimum the deepest between its maximum and the next. Null when the chains do not meet within the
     * cadence or a step lacks its minimum.
     */
    private List<Integer> join(List<Extremum> c, int[] a, int[] b, List<Integer> fwd, List<Integer> bwd, double p,
                               Lost lost) {
        double pLo = p / settings.turnPeriodRatio();
        double pHi = p * settings.turnPeriodRatio();
        List<Integer> back = new ArrayList<>(bwd);
        java.util.Collections.reverse(back); // time order
        back.add(b[0]);
        List<Integer> max = new ArrayList<>();
        max.add(a[0]);
        for (int e : fwd) {
            if (c.get(e).tick() < c.get(back.get(0)).tick()) {
                max.add(e);
            }
        }
        // both chains may have found the same heel strike, or two peaks of one step (double and triple peaks)
        // closer than any step period: one of the two goes, the one whose removal lets the chains meet
        int f = max.get(max.size() - 1);
        int g = back.get(0);
        if (f != a[0] && c.get(g).tick() - c.get(f).tick() < pLo) {
            boolean keepF = g != b[0] && c.get(f).az() > c.get(g).az();
            List<Integer> first = meet(c, without(max, keepF ? -1 : f), without(back, keepF ? g : -1), p, pLo, pHi, lost);
            return first != null || g == b[0] ? first
                    : meet(c, without(max, keepF ? f : -1), without(back, keepF ? -1 : g), p, pLo, pHi, lost);
        }
        return meet(c, max, back, p, pLo, pHi, lost);
    }

    private static List<Integer> without(List<Integer> l, int e) {
        List<Integer> out = new ArrayList<>(l);
        out.remove(Integer.valueOf(e));
        return out;
    }

    /** The span where the chain of maxima from a ({@code max}) meets the one from b ({@code back}); null if they do not. */
    private List<Integer> meet(List<Extremum> c, List<Integer> max, List<Integer> back, double p, double pLo, double pHi,
                               Lost lost) {
        max = new ArrayList<>(max);
        int f = max.get(max.size() - 1);
        int g = back.get(0);
        double d = c.get(g).tick() - c.get(f).tick();
        if (d > pHi) {
            // the chains stopped one heel strike apart (the last pivot step's peak moves in the turn): the
            // highest maximum that splits the hole into two periods within the bout's bounds closes it
            int best = -1;
            for (int q = f + 1; q < g; q++) {
                double d1 = c.get(q).tick() - c.get(f).tick();
                double d2 = c.get(g).tick() - c.get(q).tick();
                if (c.get(q).max() && d1 >= pLo && d1 <= pHi && d2 >= pLo && d2 <= pHi
                        && (best < 0 || c.get(q).az() > c.get(best).az())) {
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
            int m = deepestBetween(c, max.get(q), max.get(q + 1), meet ? 0 : settings.turnMinSwing());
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

    /**
     * Running count of places where extremum lines were lost: entry i counts them among candidates
     * 0..i. Extremum lines alternate maximum/minimum and have consecutive lineSeq, so two of a kind
     * in a row, or a lineSeq jump, means a lost line (or, rarely, an event line in between, which
     * only costs a period sample). In raw mode the candidates' lineSeq advances with their ticks.
     */
    private static int[] lineBreaks(List<Extremum> candidates) {
        int[] out = new int[candidates.size()];
        for (int i = 1; i < out.length; i++) {
            Extremum a = candidates.get(i - 1);
            Extremum c = candidates.get(i);
            long ds = c.seq() - a.seq();
            boolean lost = a.max() == c.max() || (ds != 1 && ds != (long) c.tick() - a.tick());
            out[i] = out[i - 1] + (lost ? 1 : 0);
        }
        return out;
    }

    /** Fixed-size window with a median; small windows, so sorting a copy is cheap. */
    private static final class Ring {
        private final double[] v;
        private final double[] scratch;
        private int n;
        private int next;
        private double cached = Double.NaN;
        private boolean dirty;

        Ring(int size) {
            v = new double[size];
            scratch = new double[size];
        }

        void add(double x) {
            v[next] = x;
            next = (next + 1) % v.length;
            n = Math.min(n + 1, v.length);
            dirty = true;
        }

        int size() {
            return n;
        }

        void clear() {
            n = 0;
            next = 0;
            cached = Double.NaN;
            dirty = false;
        }

        /** Median of the window; recomputed only after a change (most windows change once per step). */
        double median() {
            if (dirty) {
                System.arraycopy(v, 0, scratch, 0, n);
                Arrays.sort(scratch, 0, n);
                cached = n % 2 == 1 ? scratch[n / 2] : (scratch[n / 2 - 1] + scratch[n / 2]) / 2;
                dirty = false;
            }
            return cached;
        }
    }
}
