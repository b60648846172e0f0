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

    private final DetectorSettings settings;

    public StepDetector(DetectorSettings settings) {
        this.settings = settings;
    }

    public DetectedSteps detect(List<Extremum> candidates, double sampleRateHz) {
        DetectorSettings s = settings;
        long[] rejected = new long[RejectReason.values().length];
        // Baseline: midway between the typical maximum and the typical minimum of the last candidates,
        // a level that tracks g*cos(tilt) whether the subject walks (clusters apart) or stands (together).
        Ring maxLevels = new Ring(Math.max(1, s.baselineWindow() / 2));
        Ring minLevels = new Ring(Math.max(1, s.baselineWindow() / 2));
        Ring swing = new Ring(s.swingWindow());
        Ring period = new Ring(s.swingWindow());
        double minPeriodTicks = s.minPeriodS() * sampleRateHz;
        double maxHalfTicks = s.maxHalfStepS() * sampleRateHz;
        double stopMinTicks = s.stopMinS() * sampleRateHz;
        List<Extremum> accepted = new ArrayList<>();
        List<Extremum> orphans = new ArrayList<>();
        int lastStepMaxTick = Integer.MIN_VALUE;
        int lastStepMaxAt = -1;
        List<Integer> acceptedAt = new ArrayList<>(); // candidate index of each accepted extremum
        List<Double> acceptedPeriod = new ArrayList<>(); // the median step period when it was accepted
        List<Double> acceptedDelta = new ArrayList<>(); // rule (a)'s threshold when it was accepted
        int[] breaks = lineBreaks(candidates);
        byte[] why = new byte[candidates.size()]; // reject reason (ordinal) of each rejected candidate
        for (int ci = 0; ci < candidates.size(); ci++) {
            Extremum c = candidates.get(ci);
            (c.max() ? maxLevels : minLevels).add(c.az());
            double b;
            if (maxLevels.size() > 0 && minLevels.size() > 0) {
                b = (maxLevels.median() + minLevels.median()) / 2;
            } else {
                // first candidates: the acceleration's direction is roughly gravity's, so g*cos(tilt)
                double norm = Math.sqrt(c.ax() * c.ax() + c.ay() * c.ay() + c.az() * c.az());
                b = norm > 0 ? Extremum.G * c.az() / norm : Extremum.G;
            }
            Extremum last = accepted.isEmpty() ? null : accepted.get(accepted.size() - 1);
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
                inc(rejected, RejectReason.THRESHOLD);
                why[ci] = (byte) RejectReason.THRESHOLD.ordinal();
                continue;
            }
            if (last != null && last.max() == c.max()) {
                boolean moreExtreme = c.max() ? c.az() > last.az() : c.az() < last.az();
                why[moreExtreme ? acceptedAt.get(acceptedAt.size() - 1) : ci] = (byte) RejectReason.ALTERNATION.ordinal();
                if (moreExtreme) {
                    accepted.set(accepted.size() - 1, c);
                    acceptedAt.set(acceptedAt.size() - 1, ci);
                }
                Extremum weaker = moreExtreme ? last : c;
                if (!Double.isNaN(sw) && Math.abs(weaker.az() - b) >= ORPHAN_SWING * sw) {
                    orphans.add(weaker);
                }
                inc(rejected, RejectReason.ALTERNATION);
                continue;
            }
            Extremum prevSame = last == null ? null : accepted.size() >= 2 ? accepted.get(accepted.size() - 2) : null;
            double minP = Math.max(minPeriodTicks, Double.isNaN(medPeriod) ? 0 : s.periodFraction() * medPeriod);
            if (prevSame != null && c.tick() - prevSame.tick() < minP) {
                if (!Double.isNaN(sw) && Math.abs(c.az() - b) >= ORPHAN_SWING * sw) {
                    orphans.add(c);
                }
                inc(rejected, RejectReason.MIN_PERIOD);
                why[ci] = (byte) RejectReason.MIN_PERIOD.ordinal();
                continue;
            }
            accepted.add(c);
            acceptedAt.add(ci);
            acceptedPeriod.add(medPeriod);
            acceptedDelta.add(d);
            if (!c.max() && last != null && c.tick() - last.tick() <= maxHalfTicks) {
                swing.add((last.az() - c.az()) / 2);
                int p = last.tick() - lastStepMaxTick;
                int lastAt = acceptedAt.get(acceptedAt.size() - 2);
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
        List<Extremum> maxima = new ArrayList<>();
        List<Extremum> minima = new ArrayList<>();
        int j = 0;
        int at;
        while (j < accepted.size()) {
            Extremum e = accepted.get(j);
            if (e.max() && j + 1 < accepted.size() && accepted.get(j + 1).tick() - e.tick() <= maxHalfTicks) {
                maxima.add(e);
                minima.add(accepted.get(j + 1));
                j += 2;
            } else if (e.max() && (at = closingMin(candidates, breaks, accepted, acceptedAt, acceptedPeriod, acceptedDelta,
                    j, maxHalfTicks)) >= 0) {
                maxima.add(e);
                minima.add(candidates.get(at));
                rejected[why[at]]--; // counted as rejected when it was a candidate
                j++;
            } else {
                inc(rejected, RejectReason.UNPAIRED);
                orphans.add(e);
                j++;
            }
        }
        Map<RejectReason, Long> byReason = new EnumMap<>(RejectReason.class);
        for (RejectReason r : RejectReason.values()) {
            byReason.put(r, rejected[r.ordinal()]);
        }
        orphans.sort(java.util.Comparator.comparingInt(Extremum::tick));
        return new DetectedSteps(maxima, minima, candidates.size(), byReason, orphans);
    }

    /**
     * The closing step. Accepted maximum {@code j} has no accepted minimum within maxHalfStepS: the
     * body has stopped. Gait termination ends on a heel strike, after which the trailing foot is
     * brought alongside and the body settles at g; no trough of another stride follows and the
     * settling minima usually fail rule (a), so that last peak stayed unpaired and the closing step
     * counted only when noise let a minimum through. When the maximum came in the walk's rhythm
     * (within one learnt step period of the accepted minimum before it), it is paired with the
     * lowest candidate minimum within one step period after it (where its step's trough would be;
     * the lowest, not the first, so that sub-mg wiggles of the settling, which raw and extremum
     * mode resolve differently, do not matter), provided the pair swings by rule (a)'s threshold
     * (a wiggle of the standing does not) and no extremum line was lost since that minimum (across
     * a loss the step's own trough may be what was lost: gap compensation infers it, {@code
     * StepTable}). Returns the candidate index of that minimum, or -1: a peak out of rhythm (a bump
     * of the settling, a fidget) stays unpaired, as before.
     */
    private static int closingMin(List<Extremum> candidates, int[] breaks, List<Extremum> accepted,
                                  List<Integer> acceptedAt, List<Double> acceptedPeriod, List<Double> acceptedDelta,
                                  int j, double maxHalfTicks) {
        Extremum peak = accepted.get(j);
        double period = acceptedPeriod.get(j);
        if (j == 0 || accepted.get(j - 1).max() || Double.isNaN(period)
                || peak.tick() - accepted.get(j - 1).tick() > period) {
            return -1;
        }
        int until = j + 1 < accepted.size() ? acceptedAt.get(j + 1) : candidates.size();
        double window = Math.min(period, maxHalfTicks);
        int best = -1;
        for (int ci = acceptedAt.get(j) + 1; ci < until && candidates.get(ci).tick() - peak.tick() <= window; ci++) {
            Extremum c = candidates.get(ci);
            if (!c.max() && (best < 0 || c.az() < candidates.get(best).az())) {
                best = ci;
            }
        }
        if (best < 0 || breaks[best] != breaks[acceptedAt.get(j - 1)]
                || peak.az() - candidates.get(best).az() < acceptedDelta.get(j)) {
            return -1;
        }
        return best;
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

    private static void inc(long[] counts, RejectReason r) {
        counts[r.ordinal()]++;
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
