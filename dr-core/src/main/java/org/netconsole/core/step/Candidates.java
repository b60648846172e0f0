package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The candidate extrema and what the detector's passes have decided about them so far: each pass
 * ({@link Rules}, {@link TurnBridge}, {@link BoutEnds}, {@link BoutEdges}) reads and rewrites this state, and the
 * cadence helpers they share live here.
 */
final class Candidates {
    final List<Extremum> c;
    final DetectorSettings settings;
    final double rate;
    /** Per candidate, why it is not part of a step; null: accepted. */
    final RejectReason[] reason;
    /** Per candidate: dropped by rule (b) or (c) while reaching walking strength ({@link Rules#ORPHAN_SWING}). */
    final boolean[] orphan;
    /** Running count of places where extremum lines were lost ({@link #lineBreaks}). */
    final int[] breaks;
    /** Of each candidate rules (a)-(c) accepted: the learnt step period then, ticks. */
    final double[] periodAt;
    /** And rule (a)'s threshold then, m/s^2. */
    final double[] deltaAt;
    /** Indices of the accepted candidates, in time order. */
    IntList accepted;
    /**
     * Each candidate's tick, kind, az and ay, what the passes read of it, as columns: no record per read (a day's walk
     * has 262,000 candidates, which the extractor hands over as {@link ExtremumColumns}, not as records).
     */
    private final int[] ticks;

    private final boolean[] maxima;
    private final double[] azs;
    private final double[] ays;

    Candidates(List<Extremum> candidates, DetectorSettings settings, double rate) {
        int n = candidates.size();
        this.c = candidates;
        this.settings = settings;
        this.rate = rate;
        accepted = new IntList(n); // rules (a)-(c) accept most of a walk's candidates
        reason = new RejectReason[n];
        orphan = new boolean[n];
        breaks = lineBreaks(candidates);
        periodAt = new double[n];
        deltaAt = new double[n];
        ticks = new int[n];
        maxima = new boolean[n];
        azs = new double[n];
        ays = new double[n];
        if (candidates instanceof ExtremumColumns cols) {
            for (int i = 0; i < n; i += CHUNK) {
                read(cols, i, Math.min(n, i + CHUNK));
            }
        } else {
            for (int i = 0; i < n; i++) {
                Extremum e = candidates.get(i);
                ticks[i] = e.tick();
                maxima[i] = e.max();
                azs[i] = e.az();
                ays[i] = e.ay();
            }
        }
    }

    /**
     * Candidates {@code from} to {@code to} (exclusive) read in from their columns. A method over {@link #CHUNK} of
     * them a call: a loop inside a method called once runs interpreted for its first 60,000 or more iterations (until
     * the JIT's on-stack replacement), this one is compiled by invocation after a hundred calls.
     */
    private void read(ExtremumColumns cols, int from, int to) {
        for (int i = from; i < to; i++) {
            ticks[i] = cols.tick(i);
            maxima[i] = cols.max(i);
            azs[i] = cols.az(i);
            ays[i] = cols.ay(i);
        }
    }

    int size() {
        return c.size();
    }

    /** Candidate {@code i} as a record (made anew when the candidates are columns: for what reads more than below). */
    Extremum at(int i) {
        return c.get(i);
    }

    int tick(int i) {
        return ticks[i];
    }

    boolean isMax(int i) {
        return maxima[i];
    }

    double az(int i) {
        return azs[i];
    }

    double ay(int i) {
        return ays[i];
    }

    /** Appends candidate {@code i} to {@code b} as it is, from the columns when they are (no record). */
    void addTo(ExtremumColumns.Builder b, int i) {
        if (c instanceof ExtremumColumns cols) {
            b.add(
                    cols.max(i),
                    cols.tick(i),
                    cols.seq(i),
                    cols.ax(i),
                    cols.ay(i),
                    cols.az(i),
                    cols.mx(i),
                    cols.my(i),
                    cols.mz(i));
        } else {
            b.add(c.get(i));
        }
    }

    /** A pair's swing: its maximum's az above its minimum's. */
    double swing(StepPair p) {
        return azs[p.max()] - azs[p.min()];
    }

    double maxHalfTicks() {
        return settings.maxHalfStepS() * rate;
    }

    /**
     * Steps from the accepted extrema in time order: a maximum and the minimum right after it, within
     * maxHalfStepS; with {@code mark}, any other accepted extremum is marked {@link RejectReason#UNPAIRED}.
     */
    List<StepPair> pairs(boolean mark) {
        double maxHalfTicks = maxHalfTicks();
        List<StepPair> steps = new ArrayList<>(accepted.size() / 2 + 1);
        int j = 0;
        int n = accepted.size();
        while (j < n) {
            j = pairs(j, Math.min(n, j + CHUNK), steps, mark, maxHalfTicks);
        }
        return steps;
    }

    /** {@link #pairs}' accepted candidates from {@code j} on while before {@code until}; the next one's place. */
    private int pairs(int j, int until, List<StepPair> steps, boolean mark, double maxHalfTicks) {
        while (j < until) {
            j += pairAt(j, steps, mark, maxHalfTicks);
        }
        return j;
    }

    /**
     * {@link #pairs}' accepted candidate {@code j}: its pair added to {@code steps} (2: both taken) or, unpaired,
     * marked when asked (1). A method of its own, called once a candidate: the loop runs once a pass over a day's
     * 262,000, which inside a method called a few times runs interpreted until the JIT's on-stack replacement.
     */
    private int pairAt(int j, List<StepPair> steps, boolean mark, double maxHalfTicks) {
        int e = accepted.get(j);
        if (maxima[e]
                && j + 1 < accepted.size()
                && !maxima[accepted.get(j + 1)]
                && ticks[accepted.get(j + 1)] - ticks[e] <= maxHalfTicks) {
            steps.add(new StepPair(e, accepted.get(j + 1)));
            return 2;
        }
        if (mark) {
            reason[e] = RejectReason.UNPAIRED;
        }
        return 1;
    }

    /** Bout index of each pair: a new bout after a stop (max-to-max over the stop time of the median period). */
    int[] bouts(List<StepPair> paired) {
        int n = paired.size();
        int[] out = new int[n];
        int[] gaps = new int[Math.max(0, n - 1)]; // whole ticks: the middle one is the sorted doubles' middle one
        int g = 0;
        // both passes over CHUNK pairs a call: compiled by invocation, where one loop over a day's 135,000 pairs ran
        // interpreted until its OSR compile
        for (int k = 1; k < n; k += CHUNK) {
            g = gaps(paired, k, Math.min(n, k + CHUNK), gaps, g);
        }
        double p = g == 0 ? 0 : kth(gaps, g, g / 2);
        double stop = Math.max(settings.stopMinS() * rate, settings.stopFactor() * p);
        for (int k = 1; k < n; k += CHUNK) {
            boutsFrom(paired, k, Math.min(n, k + CHUNK), stop, out);
        }
        return out;
    }

    private static final int CHUNK = 64;

    /** The spacings up to a stop before pairs {@code from} to {@code to} (exclusive), from {@code gaps[g]}; the new g. */
    private int gaps(List<StepPair> paired, int from, int to, int[] gaps, int g) {
        for (int k = from; k < to; k++) {
            int d = tick(paired.get(k).max()) - tick(paired.get(k - 1).max());
            if (d <= settings.stopMinS() * rate) {
                gaps[g++] = d;
            }
        }
        return g;
    }

    /** {@link #bouts}' index of pairs {@code from} to {@code to} (exclusive), each from the one before it. */
    private void boutsFrom(List<StepPair> paired, int from, int to, double stop, int[] out) {
        for (int k = from; k < to; k++) {
            double d = tick(paired.get(k).max()) - tick(paired.get(k - 1).max());
            out[k] = out[k - 1] + (d > stop ? 1 : 0);
        }
    }

    /**
     * The {@code k}-th smallest (from 0) of the first {@code n} values, as {@code Arrays.sort} would place it: counted
     * when they span a few seconds of ticks (a bout's step spacings: a day's walk has 135,000), else sorted in place.
     */
    static int kth(int[] v, int n, int k) {
        int lo = Integer.MAX_VALUE;
        int hi = Integer.MIN_VALUE;
        for (int i = 0; i < n; i++) {
            lo = Math.min(lo, v[i]);
            hi = Math.max(hi, v[i]);
        }
        if ((long) hi - lo >= 1 << 16) {
            Arrays.sort(v, 0, n);
            return v[k];
        }
        int[] count = new int[hi - lo + 1];
        for (int i = 0; i < n; i++) {
            count[v[i] - lo]++;
        }
        for (int x = 0, seen = 0; ; x++) {
            seen += count[x];
            if (seen > k) {
                return lo + x;
            }
        }
    }

    /** Median max-to-max spacing of up to {@code swingWindow} contiguous steps from step k going {@code dir}; NaN if none. */
    double boutPeriod(List<StepPair> steps, int k, int dir) {
        double stopTicks = settings.stopMinS() * rate;
        Ring r = new Ring(settings.swingWindow());
        for (int j = k; j + dir >= 0 && j + dir < steps.size() && r.size() < settings.swingWindow(); j += dir) {
            int d = Math.abs(tick(steps.get(j + dir).max()) - tick(steps.get(j).max()));
            if (d > stopTicks) {
                break;
            }
            r.add(d);
        }
        return r.size() == 0 ? Double.NaN : r.median();
    }

    /**
     * Maxima at the cadence (period within p0 / ratio .. p0 * ratio) from {@code ref} strictly between lo and hi, at
     * most {@code cap}, in search order. Heel strikes make the sharp maxima; the broad mid-stance minima wander, so
     * the rhythm is followed on the maxima and each step's minimum is the deepest one between two maxima.
     */
    List<Integer> chain(
            int lo, int hi, int ref, double p0, double ratio, boolean forward, double floor, int cap, Lost lost) {
        double dLo = p0 / ratio;
        double dHi = p0 * ratio;
        List<Integer> out = new ArrayList<>();
        while (out.size() < cap) {
            int best = -1;
            for (int j = forward ? ref + 1 : ref - 1; forward ? j < hi : j > lo; j += forward ? 1 : -1) {
                double d = Math.abs(ticks[j] - ticks[ref]);
                if (d > dHi) {
                    break;
                }
                if (maxima[j] && d >= dLo && (best < 0 || azs[j] > azs[best])) {
                    best = j;
                }
            }
            if (best < 0
                    || (deepestBetween(Math.min(ref, best), Math.max(ref, best), floor) < 0
                            && !lost.crossable(ref, best))) {
                return out;
            }
            out.add(best);
            ref = best;
        }
        return out;
    }

    /** The deepest minimum strictly between candidates i and j standing {@code minSwing} below both; -1 if none. */
    int deepestBetween(int i, int j, double minSwing) {
        int best = -1;
        for (int q = i + 1; q < j; q++) {
            if (!maxima[q] && (best < 0 || azs[q] < azs[best])) {
                best = q;
            }
        }
        double floor = Math.min(azs[i], azs[j]) - minSwing;
        return best >= 0 && azs[best] <= floor ? best : -1;
    }

    /** The accepted candidates as flags. */
    boolean[] acceptedFlags() {
        boolean[] acc = new boolean[c.size()];
        for (int j = 0; j < accepted.size(); j++) {
            acc[accepted.get(j)] = true;
        }
        return acc;
    }

    /** Extrema of walking strength: accepted by rules (a)-(c), or orphans. */
    boolean[] strong() {
        boolean[] out = acceptedFlags();
        for (int e = 0; e < out.length; e++) {
            out[e] |= orphan[e];
        }
        return out;
    }

    /** Re-accepts {@code span}'s candidates (a pass found them to be steps): no rejection, no orphan. */
    void accept(boolean[] acc, Iterable<Integer> span) {
        for (int e : span) {
            reason[e] = null;
            orphan[e] = false;
            acc[e] = true;
        }
    }

    /** Un-accepts the accepted candidates from..to (inclusive) that {@code keep} does not hold: left unpaired. */
    void unpairExcept(boolean[] acc, int from, int to, List<Integer> keep) {
        for (int e = from; e <= to; e++) {
            if (acc[e] && !keep.contains(e)) {
                reason[e] = RejectReason.UNPAIRED;
                acc[e] = false;
            }
        }
    }

    static IntList indices(boolean[] acc) {
        int n = 0;
        for (boolean a : acc) {
            n += a ? 1 : 0;
        }
        IntList out = new IntList(n);
        for (int e = 0; e < acc.length; e++) {
            if (acc[e]) {
                out.add(e);
            }
        }
        return out;
    }

    /**
     * Running count of places where extremum lines were lost: entry i counts them among candidates
     * 0..i. Extremum lines alternate maximum/minimum and have consecutive lineSeq, so two of a kind
     * in a row, or a lineSeq jump, means a lost line (or, rarely, an event line in between, which
     * only costs a period sample). In raw mode the candidates' lineSeq advances with their ticks.
     */
    static int[] lineBreaks(List<Extremum> candidates) {
        int[] out = new int[candidates.size()];
        if (candidates instanceof ExtremumColumns cols) {
            for (int i = 1; i < out.length; i += CHUNK) {
                lineBreaks(cols, i, Math.min(out.length, i + CHUNK), out);
            }
            return out;
        }
        for (int i = 1; i < out.length; i++) { // a gap's few candidates: no columns
            Extremum a = candidates.get(i - 1);
            Extremum c = candidates.get(i);
            long ds = c.seq() - a.seq();
            boolean lost = a.max() == c.max() || (ds != 1 && ds != (long) c.tick() - a.tick());
            out[i] = out[i - 1] + (lost ? 1 : 0);
        }
        return out;
    }

    /** {@link #lineBreaks} of candidates {@code from} to {@code to} (exclusive), each from the one before it. */
    private static void lineBreaks(ExtremumColumns cols, int from, int to, int[] out) {
        for (int i = from; i < to; i++) {
            long ds = cols.seq(i) - cols.seq(i - 1);
            boolean lost = cols.max(i - 1) == cols.max(i) || (ds != 1 && ds != (long) cols.tick(i) - cols.tick(i - 1));
            out[i] = out[i - 1] + (lost ? 1 : 0);
        }
    }
}
