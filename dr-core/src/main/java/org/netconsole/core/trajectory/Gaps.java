package org.netconsole.core.trajectory;

import java.util.Arrays;
import java.util.List;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.step.Extremum;

/** Missing lineSeq ranges with the ticks of the received lines around each, for quick queries. */
final class Gaps {
    /** Extremum lines behind the standing level at a bout's edge: about a second of standing noise. */
    private static final int STANDING_LINES = 8;

    final long[] first;
    final long[] last;
    final double[] tickBefore;
    final double[] tickAfter;
    final long[] cumMissing; // missing lines in ranges [0, i)

    final SessionLines session;
    final double standingWander;
    /** A maximum after a bout's last step rising less over the standing level is the body settling, m/s^2. */
    final double settle;

    private final StandEdges stands;

    Gaps(SessionLines session, double standingWander, double settle) {
        this.session = session;
        this.standingWander = standingWander;
        this.settle = settle;
        this.stands = new StandEdges(session, standingWander);
        List<SeqRange> r = session.report().missingRanges();
        int g = r.size();
        first = new long[g];
        last = new long[g];
        tickBefore = new double[g];
        tickAfter = new double[g];
        cumMissing = new long[g + 1];
        long[] seq = session.seq();
        for (int i = 0; i < g; i++) {
            first[i] = r.get(i).first();
            last[i] = r.get(i).last();
            cumMissing[i + 1] = cumMissing[i] + r.get(i).count();
            int before = Arrays.binarySearch(seq, first[i] - 1);
            int after = Arrays.binarySearch(seq, last[i] + 1);
            tickBefore[i] = before >= 0 ? session.tick(before) : 0;
            tickAfter[i] = after >= 0 ? session.tick(after) : tickBefore[i];
        }
    }

    /** Index of the first range whose first > seq. */
    private int upper(long seq) {
        int lo = 0;
        int hi = first.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (first[mid] > seq) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }

    /** Missing lines with lineSeq strictly between a and b (a, b received). */
    long missingBetween(long a, long b) {
        return cumMissing[upper(b)] - cumMissing[upper(a)];
    }

    /**
     * The holes strictly between two received lines, counting only what may have been walked: from
     * {@code startTick} (the received line before the first hole) to {@code endTick} (the one after the
     * last), {@code walkedLines} lost lines and {@code walkedTime} ticks of them walked, and the least
     * walked share of any one hole ({@code leastShare}, 1 when every hole was walked all through), and the side that
     * hole was walked on ({@code walkSide}: -1 before it, +1 after it, 0 both or neither).
     */
    record WalkingWindow(
            double startTick, double endTick, double walkedLines, double walkedTime, double leastShare, int walkSide) {}

    /**
     * For the holes strictly between received lines a and b: their {@link WalkingWindow}. A hole whose received neighbours both
     * show the subject standing (no step extremum near them) is taken as standing: the NavMote
     * makes noise extrema while the subject stands, and losing some of them loses no step. A hole
     * with walking on one side only (a start or a stop inside it) counts half.
     */
    WalkingWindow walkingWindow(long a, long b, WalkingTest walking) {
        int i = upper(a);
        int j = upper(b) - 1;
        double lines = 0;
        double time = 0;
        double least = 1;
        int side = 0;
        for (int h = i; h <= j; h++) {
            double share = walkedShare(h, walking);
            lines += (last[h] - first[h] + 1) * share;
            time += (tickAfter[h] - tickBefore[h]) * share;
            if (share < least) {
                least = share;
                int sd = walkingSide(h, walking);
                side = sd == 2 ? 0 : sd;
            }
        }
        return new WalkingWindow(tickBefore[i], tickAfter[j], lines, time, least, side);
    }

    /**
     * The most steps the holes strictly between received lines a and b can hold by their extrema alone, where each
     * is short (under {@link #RATE_HOLE_TICKS}: too short for the line rates to weigh) and has evidence of standing on
     * one side ({@link #walkingSide}): a lost step is a maximum and a minimum of walking size, each lost or received
     * as an orphan, and the line on the standing side is neither. So one such hole holds at most half its lost lines
     * and the walking side's neighbour if that is an orphan (a neighbour that is half of a received step is taken):
     * a single line lost where a stand meets a bout (the weight shift's dip before the first heel strike, the
     * standing level before the dip) is no step. {@link Long#MAX_VALUE} when a hole is walked on both sides, long, or
     * beside a line that is no extremum.
     */
    long stepsAtMost(long a, long b, WalkingTest walking) {
        long[] seq = session.seq();
        long most = 0;
        for (int h = upper(a), j = upper(b) - 1; h <= j; h++) {
            int side = walkingSide(h, walking);
            if (tickAfter[h] - tickBefore[h] >= RATE_HOLE_TICKS || side == 0) {
                return Long.MAX_VALUE;
            }
            if (side == 2) {
                continue; // standing on both sides: walkedShare counts none of it either
            }
            int i = Arrays.binarySearch(seq, side < 0 ? first[h] - 1 : last[h] + 1);
            char k = i >= 0 ? session.kind(i) : 'R';
            if (k != 'M' && k != 'm') {
                return Long.MAX_VALUE;
            }
            most += (last[h] - first[h] + 1 + (walking.orphanAt(session.tick(i)) ? 1 : 0)) / 2;
        }
        return most;
    }

    /**
     * Orphans beside the holes strictly between received lines a and b: a lost step's extremum that got through lies
     * next to the hole its other half was lost in (a step's maximum and minimum are consecutive extremum lines), so an
     * orphan whose neighbouring extrema were both received (the weight shift's dip before a first heel strike after a
     * stop, a settling bump) is no half of a lost step. Each orphan counted once, also when it lies between two holes.
     */
    int orphansBeside(long a, long b, WalkingTest walking) {
        long[] seq = session.seq();
        int n = 0;
        long counted = Long.MIN_VALUE;
        for (int h = upper(a), j = upper(b) - 1; h <= j; h++) {
            for (int dir = -1; dir <= 1; dir += 2) {
                int i = Arrays.binarySearch(seq, dir < 0 ? first[h] - 1 : last[h] + 1);
                // header and event lines between a step's two extrema are neither
                while (i >= 0 && seq[i] > a && seq[i] < b && !extremum(session.kind(i))) {
                    int next = i + dir; // a hole beyond: that hole's own neighbours are judged with it
                    i = next >= 0 && next < seq.length && seq[next] == seq[i] + dir ? next : -1;
                }
                if (i >= 0 && seq[i] > a && seq[i] < b && seq[i] != counted && walking.orphanAt(session.tick(i))) {
                    n++;
                    counted = seq[i];
                }
            }
        }
        return n;
    }

    private static boolean extremum(char kind) {
        return kind == 'M' || kind == 'm';
    }

    /**
     * What {@link #edgeStretch} finds: the {@code steps} lost in the stretch, the tick where the subject
     * stands ({@code edgeTick}), and whether the scan ran into a received step beyond instead
     * ({@code reachedLimit}: no standing in between).
     */
    record EdgeStretch(int steps, double edgeTick, boolean reachedLimit) {}

    /**
     * Steps lost in the walking stretch beyond a bout's outermost received step: from the
     * received line {@code fromSeq} (the edge step's minimum) over the lost lines and the received extremum lines that are that step's or stand
     * out from the standing level on their own side ({@link #walkingLine}), up to the first that
     * does not (the subject stands there). Extremum lines alternate maximum/minimum, which gives
     * the lost lines' kinds; the stretch's steps are its maximum-then-minimum pairs after the
     * bout's last step (dir +1), or before the first step's minimum less the first step itself
     * (dir -1: a pair too, or two when it was paired across a lost pair, two minima in a row
     * keeping the deeper one: no gap inference covers a step lost inside the first step). A lone maximum is the heel-strike peak that ends a
     * walk (or a wiggle of the lead-out): no step. The edge tick is the standing line's (or the
     * session's last/first line's); the limit is reached at {@code limitSeq} (a received step
     * beyond). Raw lines end the stretch: lost raw samples are not extrema.
     */
    EdgeStretch edgeStretch(long fromSeq, int dir, long limitSeq, int stepMax, int stepMin, WalkingTest walking) {
        long[] seq = session.seq();
        SessionLines lines = session;
        int i = Arrays.binarySearch(seq, fromSeq);
        // kinds in scan order: 1 maximum, -1 minimum, 0 a lost line (kind from alternation below)
        int[] kind = new int[16];
        int n = 0;
        long lost = 0;
        kind[n++] = lines.kind(i) == 'M' ? 1 : -1;
        long prevSeq = fromSeq;
        // n and lost as of the last extremum line taken: an event line (the walk's start or end mark) between it and
        // the standing line is neither walking nor standing, so the lines lost on either side of it are one hole
        int nAtExtremum = n;
        long lostAtExtremum = 0;
        long seqAtExtremum = fromSeq;
        int j = i + dir;
        boolean reachedLimit = false;
        for (; j >= 0 && j < seq.length; j += dir) {
            if (dir > 0 ? seq[j] >= limitSeq : seq[j] <= limitSeq) {
                reachedLimit = true; // the next bout's first step: no standing line in between
                break;
            }
            char k = lines.kind(j);
            if (k == 'R') {
                break;
            }
            boolean sample = extremum(k);
            if (sample && !walkingLine(lines, j, dir, stepMax, stepMin)) {
                break;
            }
            long gap = Math.abs(seq[j] - prevSeq) - 1;
            // the first maximum after the bout's last step is its closing step's heel strike, however faint (26 mg:
            // independent N both ways seed 1); a faint one with two lines or more (received or lost) between it and
            // the edge step's minimum is the settling
            if (dir > 0 && k == 'M' && n - 1 + gap >= 2 && settles(lines, j)) {
                break; // the body settling after the closing step: the stand begins (its lost lines no step)
            }
            for (long q = 0; q < gap; q++) {
                kind = push(kind, n++, 0);
            }
            lost += gap;
            prevSeq = seq[j];
            if (sample) { // header and event lines: neither walking nor standing
                kind = push(kind, n++, k == 'M' ? 1 : -1);
                nAtExtremum = n;
                lostAtExtremum = lost;
                seqAtExtremum = seq[j];
            }
        }
        boolean inside = j >= 0 && j < seq.length;
        int end = inside ? j : j - dir;
        double edgeTick = lines.tick(end);
        // A hole between the stretch's last walking line and the standing line holds the walk's end (or
        // start) and the beginning of the stand: the line counts tell how much of it was walked
        // (walkedLines). Lines lost there are not all steps, nor all standing.
        if (inside && !reachedLimit) {
            n = nAtExtremum;
            lost = lostAtExtremum;
            prevSeq = seqAtExtremum;
            int near = Arrays.binarySearch(seq, prevSeq);
            long gap = Math.abs(seq[j] - prevSeq) - Math.abs(j - near); // lost lines only, not the event lines between
            double span = Math.abs(lines.tick(j) - lines.tick(near));
            if (gap > 0 && span < RATE_HOLE_TICKS) {
                // too short to weigh: at a walk's end the last step's trough may be lost just before the
                // subject settles, so these lines count; at its start they are the stand's
                if (dir > 0) {
                    for (long q = 0; q < gap; q++) {
                        kind = push(kind, n++, 0);
                    }
                    lost += gap;
                }
            } else if (gap > 0) {
                double walked = walkedTicks(upper(Math.min(prevSeq, seq[j])), dir > 0 ? -1 : +1, walking);
                walked = Double.isNaN(walked) ? span / 2 : walked;
                long w = Math.min(gap, Math.round(walked * lineRate(near, -dir)));
                for (long q = 0; q < w; q++) {
                    kind = push(kind, n++, 0);
                }
                lost += w;
                edgeTick = lines.tick(near) + dir * walked;
            }
        }
        if (dir < 0) {
            for (int a = 0, b = n - 1; a < b; a++, b--) {
                int t = kind[a];
                kind[a] = kind[b];
                kind[b] = t;
            }
        }
        for (int q = 1; q < n; q++) {
            if (kind[q] == 0 && kind[q - 1] != 0) {
                kind[q] = -kind[q - 1];
            }
        }
        for (int q = n - 2; q >= 0; q--) {
            if (kind[q] == 0) {
                kind[q] = -kind[q + 1];
            }
        }
        int pairs = 0;
        for (int q = 0; q + 1 < n; q++) {
            if (kind[q] == 1 && kind[q + 1] == -1) {
                pairs++;
                q++;
            }
        }
        int steps = lost == 0 ? 0 : dir > 0 ? pairs : Math.max(0, pairs - 1);
        return new EdgeStretch(steps, edgeTick, reachedLimit);
    }

    /** Time over which {@link #lineRate} is measured, ticks: two seconds at 30 Hz, four steps. */
    private static final int RATE_TICKS = 60;

    /**
     * Lines the NavMote wrote per tick around received line i, over up to {@link #RATE_TICKS} in direction
     * dir: lineSeq counts every line written, lost ones too, so the rate is exact under loss. Walking writes
     * one maximum and one minimum per step (more with double peaks), about 4 a second; a standing subject's
     * 8-sample mean turns with the noise every few samples, 7-14 a second (measured on real lower-back
     * recordings and both generators, docs/DEAD_RECKONING.md section 5-6). NaN if nothing is there.
     */
    double lineRate(int i, int dir) {
        long[] seq = session.seq();
        int ti = session.tick(i);
        int j = i;
        while (j + dir >= 0 && j + dir < seq.length && Math.abs(session.tick(j + dir) - ti) <= RATE_TICKS) {
            j += dir;
        }
        double ticks = Math.abs(session.tick(j) - ti);
        return ticks < RATE_TICKS / 4.0 ? Double.NaN : Math.abs(seq[j] - seq[i]) / ticks;
    }

    /**
     * Ticks walked in hole h with walking on {@code side} of it (-1 before, +1 after, 0 both: a stop inside) and
     * standing in the rest: its lost lines are the walking side's own line rate ({@link #lineRate}) over the walked
     * time plus what a stand writes over the rest, at the session's standing rate less what a stand writes fewer
     * next to a bout's edge ({@link StandEdges#edgeDeficit}; the edge of the stand the hole cuts into counts for its part
     * in the hole). With the two rates within a quarter of each other, half the hole; NaN when a rate is unknown.
     */
    double walkedTicks(int h, int side, WalkingTest walking) {
        double tb = tickBefore[h];
        double ta = tickAfter[h];
        double span = ta - tb;
        long lost = last[h] - first[h] + 1;
        long[] seq = session.seq();
        int before = Arrays.binarySearch(seq, first[h] - 1);
        int after = Arrays.binarySearch(seq, last[h] + 1);
        double ra = side <= 0 && before >= 0 ? lineRate(before, -1) : Double.NaN;
        double rb = side >= 0 && after >= 0 ? lineRate(after, +1) : Double.NaN;
        double rw = Double.isNaN(ra) ? rb : Double.isNaN(rb) ? ra : Math.min(ra, rb);
        double rs = standingRate(walking);
        if (!(rw > 0) || !(rs > 0)) {
            return Double.NaN;
        }
        if (Math.abs(rw - rs) < 0.25 * Math.max(rw, rs)) {
            return span / 2;
        }
        // a stop wholly inside a hole walked on both sides is weighed at the plain rate: the half steps beside its
        // edges are in the edge windows as measured (before a first walking extremum), which such a hole splits
        // differently (DeadReckoningTest#anEndMarkLostInAHoleThatRunsIntoTheWalkEndsTheCircleInsideIt)
        double d = side == 0 ? 0 : stands.edgeDeficit(walking, rs);
        double e0 = side > 0 ? stands.settleStart(before) : Double.NaN; // where the stand the hole cuts into began
        double e1 = side < 0 ? stands.standEdge(after, +1, walking) : Double.NaN; // the bout that starts after it
        // the lines predicted fall (rise) with the walked time when standing writes more (fewer)
        boolean falls = rs > rw;
        double atSpan = rw * span - lost;
        double atZero = StandEdges.standLines(side, span, tb, ta, e0, e1, rs, d) - lost;
        if (falls ? atSpan >= 0 : atSpan <= 0) {
            return span; // as many lines as walking writes, or more: walked all through
        }
        if (falls ? atZero <= 0 : atZero >= 0) {
            return 0;
        }
        double lo = 0;
        double hi = span;
        for (int it = 0; it < 40; it++) {
            double w = (lo + hi) / 2;
            double f = rw * w + StandEdges.standLines(side, span - w, tb, ta, e0, e1, rs, d) - lost;
            if ((f > 0) == falls) {
                lo = w;
            } else {
                hi = w;
            }
        }
        return (lo + hi) / 2;
    }

    private static int[] push(int[] a, int at, int v) {
        int[] out = at < a.length ? a : Arrays.copyOf(a, 2 * a.length);
        out[at] = v;
        return out;
    }

    /**
     * Whether extremum line j is part of the walk: the edge step's own maximum or minimum, or a
     * maximum at least {@code standingWander} above the standing level (a minimum as far below
     * it), the level being the median vertical acceleration of the extremum lines from j on
     * (further in {@code dir}), where the subject stands. A weak last step's trough, too
     * shallow to be an orphan, still dips below it; the standing noise does not.
     */
    private boolean walkingLine(SessionLines lines, int j, int dir, int stepMax, int stepMin) {
        int tick = lines.tick(j);
        if (tick == stepMax || tick == stepMin) {
            return true;
        }
        double level = standingLevel(lines, j, dir);
        double beyond = (lines.channel(j, 2) - level) * Extremum.MS2_PER_MG * (lines.kind(j) == 'M' ? 1 : -1);
        return beyond >= standingWander;
    }

    /**
     * Whether maximum line j after a bout's last step is the body settling: rising over the standing level after it
     * (the median az of the next {@link #STANDING_LINES} extrema) by less than {@link #settle}, what settling swings
     * peak to peak (a closing step's heel strike rises more: the trailing foot lands).
     */
    private boolean settles(SessionLines lines, int j) {
        double level = standingLevel(lines, j + 1, +1);
        return !Double.isNaN(level) && (lines.channel(j, 2) - level) * Extremum.MS2_PER_MG < settle;
    }

    /**
     * The standing level, mg: the median az of the first {@link #STANDING_LINES} extremum lines from line
     * {@code from} on (further in {@code dir}); NaN when there are none.
     */
    private static double standingLevel(SessionLines lines, int from, int dir) {
        double[] az = new double[STANDING_LINES];
        int c = 0;
        for (int q = from; q >= 0 && q < lines.size() && c < az.length; q += dir) {
            if (extremum(lines.kind(q))) {
                az[c++] = lines.channel(q, 2);
            }
        }
        return Medians.ofFirst(az, c);
    }

    /** Least hole, ticks, whose lost lines are weighed against the line rates (below it the ends decide). */
    private static final double RATE_HOLE_TICKS = 45;

    /**
     * The share of hole h that was walked. No walking near either end: none. Otherwise, for a hole of at least
     * {@link #RATE_HOLE_TICKS}, what its lost lines say against the line rates ({@link #walkedTicks}) with walking on
     * the side(s) {@link #walkingSide} finds: a hole that swallowed a stop or a start holds more lines per second than
     * walking writes, a walked one as many. For short holes (or rates unknown) half per walking end.
     */
    private double walkedShare(int h, WalkingTest walking) {
        boolean a = walking.near(tickBefore[h]);
        boolean b = walking.near(tickAfter[h]);
        if (!a && !b) {
            return 0;
        }
        double span = tickAfter[h] - tickBefore[h];
        if (span >= RATE_HOLE_TICKS) {
            int side = walkingSide(h, walking);
            double w = side == 2 ? 0 : walkedTicks(h, side, walking);
            if (!Double.isNaN(w)) {
                return w / span;
            }
        }
        return ((a ? 1 : 0) + (b ? 1 : 0)) / 2.0;
    }

    /**
     * The side(s) of hole h with walking: -1 only before it, +1 only after it, 0 both, 2 neither. A side walks when
     * its received line next to the hole is a walking extremum, or lies near one ({@link WalkingTest#near}) with no
     * evidence of standing there ({@link StandEdges#standsAt}): a stop needs that evidence, not just missing lines.
     */
    int walkingSide(int h, WalkingTest walking) {
        long[] seq = session.seq();
        boolean a = walksAt(Arrays.binarySearch(seq, first[h] - 1), -1, tickBefore[h], walking);
        boolean b = walksAt(Arrays.binarySearch(seq, last[h] + 1), +1, tickAfter[h], walking);
        return a && b ? 0 : a ? -1 : b ? 1 : 2;
    }

    private boolean walksAt(int i, int dir, double tick, WalkingTest walking) {
        if (i < 0) {
            return walking.near(tick);
        }
        if (stands.standsAt(i, dir) >= 0) {
            return false; // a line next to a hole pairs with the far side's into an orphan: the swings decide
        }
        char k = session.kind(i);
        return (extremum(k) && walking.at(session.tick(i))) || walking.near(tick);
    }

    private double standingRate = -1;

    /**
     * Lines written per tick while the subject stands: over the received stretches of the session with no
     * walking extremum within {@code 1.5} of the detector's reach; NaN with under two seconds of them.
     */
    private double standingRate(WalkingTest walking) {
        if (standingRate < 0) {
            long[] seq = session.seq();
            double lines0 = 0;
            double ticks = 0;
            for (int i = 1; i < seq.length; i++) {
                double t0 = session.tick(i - 1);
                double t1 = session.tick(i);
                if (t1 > t0 && !walking.near(t0, 1.5) && !walking.near(t1, 1.5) && !walking.near((t0 + t1) / 2, 1.5)) {
                    lines0 += seq[i] - seq[i - 1];
                    ticks += t1 - t0;
                }
            }
            standingRate = ticks >= 60 ? lines0 / ticks : Double.NaN;
        }
        return standingRate;
    }

    /**
     * Ticks for k steps lost in the holes strictly between received lines a and b, within
     * (lo, hi): the steps were lost where the lines were, so they are spread evenly over the
     * holes' walking time (weighted as in {@link #walkingWindow}), not over the whole interval:
     * a hole at the end of one walking bout and one at the start of the next put their steps
     * on their own side of the stop between (and of a calibration walk's end mark).
     */
    double[] place(long a, long b, WalkingTest walking, int k, double lo, double hi) {
        int i = upper(a);
        int j = upper(b) - 1;
        double[] from = new double[j - i + 1];
        double[] weight = new double[j - i + 1];
        double total = 0;
        double[] to = new double[j - i + 1];
        for (int h = i; h <= j; h++) {
            // a hole walked on one side only was walked next to it: its steps go there, not over the stand
            double share = walkedShare(h, walking);
            int side = share > 0 && share < 1 ? walkingSide(h, walking) : 0;
            double w = share * (tickAfter[h] - tickBefore[h]);
            double f = side == 1 ? tickAfter[h] - w : tickBefore[h];
            double t = side == -1 ? tickBefore[h] + w : tickAfter[h];
            double factor = side == 1 || side == -1 ? 1 : share;
            from[h - i] = Math.max(lo, f);
            to[h - i] = Math.min(hi, t);
            weight[h - i] = Math.max(0, to[h - i] - from[h - i]) * factor;
            total += weight[h - i];
        }
        double[] out = new double[k];
        double start = Math.max(lo, tickBefore[i]);
        double end = Math.min(hi, tickAfter[j]);
        int h = 0;
        double before = 0; // weight of the holes before h
        for (int q = 1; q <= k; q++) {
            if (!(total > 0)) {
                out[q - 1] = start + q * (end - start) / (k + 1);
                continue;
            }
            double target = q * total / (k + 1);
            while (h < weight.length - 1 && before + weight[h] < target) {
                before += weight[h];
                h++;
            }
            double share = weight[h] > 0 ? (target - before) / weight[h] : 0.5;
            out[q - 1] = from[h] + share * (to[h] - from[h]);
        }
        return out;
    }
}
