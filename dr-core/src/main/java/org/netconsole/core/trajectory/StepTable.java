package org.netconsole.core.trajectory;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.netconsole.core.disturbance.DisturbanceCheck;
import org.netconsole.core.disturbance.DisturbanceReport;
import org.netconsole.core.disturbance.FieldTrack;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.step.DetectedSteps;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.ExtremumColumns;
import org.netconsole.core.step.StepDetector;
import org.netconsole.core.step.Weinberg;

/**
 * The cached result of the expensive stages and of gap compensation ({@link #build}), laid out so
 * that steps 3-6 (length, heading, positions: {@link TrajectoryIntegration}) are a few passes over
 * primitive arrays: {@link #compute} allocates nothing per step, and {@link #computeInto} nothing at
 * all. Immutable once built; safe to share between threads.
 *
 * <p>Slots are the received steps plus the steps inferred over gaps of lost lines (ALGORITHM.md
 * section 5). Between two received steps a and b (times of their minima, Δ apart) with lines
 * missing between their minima, the number of lost steps is
 * {@code min(round(Δ/P) - 1, ceil((missing + orphans)/2), round(W/P))}: P the local cadence
 * (median step period of up to 5 gap-free neighbours on each side), each lost step had two
 * extrema, each either lost or received as an orphan beside a hole ({@link DetectedSteps#orphans()};
 * {@code Gaps.orphansBeside}: an orphan between received lines is no half of a lost step), and W the
 * time span the holes cover, so a stop next to a hole is not filled with steps. Holes whose
 * received neighbours both show standing (no step or orphan extremum near) count for nothing,
 * half if one side does (see {@code Gaps.walkingWindow}); a short hole with evidence of standing on one side holds at
 * most the steps its own extrema can pair ({@code Gaps.stepsAtMost}). The inferred steps are spread over the
 * holes' walking time ({@code Gaps.place}), not over the whole interval between a and b.
 *
 * <p>Where there is no received step on one side to bound them by cadence - before a session's
 * first received step, after its last, and on both sides of a stop - the lost steps are counted
 * from the walking stretch at the bout's edge instead ({@code Gaps.edgeStretch}): its lost lines
 * and walking extrema, paired maximum-then-minimum by alternation. A calibration walk's end mark
 * usually falls in the stop after it, so a step lost at the end of the circle stays inside its
 * span and does not count into the K walk.
 *
 * <p>Inferred steps get the median Weinberg factor of the neighbouring received steps and, at
 * re-run, headings interpolated along the shorter arc, or on turning the way both sides turn steadily (a
 * circle walked through a hole), or the one received neighbour's heading at a session's edge.
 */
public final class StepTable {
    /** Lost lines from which walked holes and their survivors count as one stretch (a 40-line EEPROM gap; bursts of the radio are a few lines). */
    private static final int LONG_HOLE_LINES = 12;

    final int n;
    final int received;
    final double sampleRateHz;
    final double headerEast;
    final double headerNorth;
    final double[] timeS;
    final double[] factor; // (Amax - Amin)^(1/4); length = K * factor
    final boolean[] interpolated;
    final double[] hx; // per step extremum (2g the maximum, 2g+1 the minimum of received step g), the caller's
    final double[] hy;
    final int[] receivedStep; // per slot: its received step g, -1 for inferred slots
    final boolean[] stride; // received slot whose neighbours on both sides are contiguous received steps
    final byte[] side; // beside a hole or at a bout's edge, not a stride slot: -1 (+1) its previous (next) step is a
    // contiguous received one, -2 (+2) the two before (after) it too, else 0
    final boolean[] onCircle; // slot inside the calibration walk (a circle): its lost steps keep turning with it
    final int[] prev; // for inferred slots: the received slots around the gap
    final int[] next;
    final double[] frac;
    final List<Stop> stops;
    final DisturbanceCheck.Slots fieldSlots; // null: no disturbance check

    private StepTable(
            int n,
            int received,
            double rate,
            double e,
            double no,
            double[] timeS,
            double[] factor,
            boolean[] interpolated,
            double[] hx,
            double[] hy,
            int[] receivedStep,
            boolean[] stride,
            byte[] side,
            boolean[] onCircle,
            int[] prev,
            int[] next,
            double[] frac,
            List<Stop> stops) {
        this.n = n;
        this.received = received;
        this.sampleRateHz = rate;
        this.headerEast = e;
        this.headerNorth = no;
        this.timeS = timeS;
        this.factor = factor;
        this.interpolated = interpolated;
        this.hx = hx;
        this.hy = hy;
        this.receivedStep = receivedStep;
        this.stride = stride;
        this.side = side;
        this.onCircle = onCircle;
        this.prev = prev;
        this.next = next;
        this.frac = frac;
        this.stops = List.copyOf(stops);
        this.fieldSlots = null;
    }

    private StepTable(StepTable t, FieldTrack perStep) {
        this.n = t.n;
        this.received = t.received;
        this.sampleRateHz = t.sampleRateHz;
        this.headerEast = t.headerEast;
        this.headerNorth = t.headerNorth;
        this.timeS = t.timeS;
        this.factor = t.factor;
        this.interpolated = t.interpolated;
        this.hx = t.hx;
        this.hy = t.hy;
        this.receivedStep = t.receivedStep;
        this.stride = t.stride;
        this.side = t.side;
        this.onCircle = t.onCircle;
        this.prev = t.prev;
        this.next = t.next;
        this.frac = t.frac;
        this.stops = t.stops;
        this.fieldSlots =
                new DisturbanceCheck.Slots(n, interpolated, stride, timeS, perStep.bySlot(interpolated, n), stops);
    }

    /**
     * This table with the magnetic disturbance check ({@link DisturbanceCheck}) in its steps 3-6:
     * {@code perStep} holds the received steps' vertical field and lateral force, in step order.
     */
    public StepTable withFieldTrack(FieldTrack perStep) {
        if (perStep.steps() != received) {
            throw new IllegalArgumentException("field track of " + perStep.steps() + " steps for " + received);
        }
        return new StepTable(this, perStep);
    }

    /**
     * @param steps   detected steps
     * @param hx      tilt-compensated Hx per step extremum: index 2i for step i's maximum, 2i+1 for its minimum
     * @param hy      likewise Hy
     * @param session the reassembled lines (for the gaps)
     */
    public static StepTable build(
            DetectedSteps steps,
            double[] hx,
            double[] hy,
            SessionLines session,
            DetectorSettings settings,
            double sampleRateHz,
            double startEast,
            double startNorth) {
        return build(steps, hx, hy, session, settings, sampleRateHz, startEast, startNorth, Double.NaN, Double.NaN);
    }

    /**
     * {@link #build(DetectedSteps, double[], double[], SessionLines, DetectorSettings, double, double, double)} with
     * the calibration walk from {@code circleFromS} to {@code circleToS} (NaN: none): steps lost inside it with
     * received steps on one side only (the circle's start or end in a hole) walked the circle, so they keep turning
     * at the circle's own rate; so do those with both sides ({@link LostStepTurns#continuedArc}) when no stand lies in the hole.
     */
    public static StepTable build(
            DetectedSteps steps,
            double[] hx,
            double[] hy,
            SessionLines session,
            DetectorSettings settings,
            double sampleRateHz,
            double startEast,
            double startNorth,
            double circleFromS,
            double circleToS) {
        int m = steps.count();
        long[] minSeq = new long[m];
        double[] minTick = new double[m];
        ExtremumColumns minima = ExtremumColumns.copyOf(steps.minima()); // read in place, no record per step
        for (int i = 0; i < m; i++) {
            minSeq[i] = minima.seq(i);
            minTick[i] = minima.tick(i);
        }
        double[] f = Weinberg.factors(steps, hx, hy, settings.stopMinS() * sampleRateHz);
        Gaps gaps = new Gaps(session, settings.minDelta(), settleBound(steps));
        WalkingTest walking = new WalkingTest(steps, settings.maxHalfStepS() * sampleRateHz);
        double stopMinTicks = settings.stopMinS() * sampleRateHz;
        // gap-free step periods, for the local cadence
        double[] delta = new double[m];
        boolean[] clean = new boolean[m];
        for (int i = 1; i < m; i += CHUNK) { // CHUNK steps a call: compiled by invocation, not interpreted until OSR
            clean(gaps, minSeq, minTick, stopMinTicks, delta, clean, i, Math.min(m, i + CHUNK));
        }
        double globalP = NeighbourMedians.medianOf(delta, clean, 1, m);
        if (Double.isNaN(globalP)) {
            globalP = 0.55 * sampleRateHz; // no two consecutive steps: a typical walking step period
        }
        // gap g lies between step g-1 and step g; gap 0 is before the first step, gap m after the last
        int[] inferred = new int[m + 1];
        double[][] inferredTicks = new double[m + 1][];
        List<Stop> stops = new ArrayList<>();
        int total = m;
        for (int g = 0; g <= m; g++) {
            boolean inner = g > 0 && g < m;
            if (m == 0 || (inner && clean[g])) {
                continue; // consecutive steps, nothing lost, no pause: the common case
            }
            // the rest of the body is a method of its own, called once a hole or stop: compiled by invocation rather
            // than interpreted until this day-long loop's OSR compile
            double[] ticks = gapTicks(
                    steps,
                    settings,
                    sampleRateHz,
                    m,
                    g,
                    minSeq,
                    minTick,
                    delta,
                    clean,
                    globalP,
                    stopMinTicks,
                    gaps,
                    walking,
                    stops);
            int k = ticks == null ? 0 : ticks.length;
            inferredTicks[g] = ticks;
            inferred[g] = k;
            total += k;
        }
        double[] timeS = new double[total];
        double[] factor = new double[total];
        boolean[] interp = new boolean[total];
        int[] receivedStep = new int[total]; // the extrema's (Hx, Hy) stay in hx, hy: a day's walk has 700,000
        boolean[] stride = new boolean[total];
        byte[] side = new byte[total];
        boolean[] onCircle = new boolean[total];
        int[] prev = new int[total];
        int[] next = new int[total];
        double[] frac = new double[total];
        Arrays.fill(prev, -1);
        Arrays.fill(next, -1);
        int s = 0;
        int lastReceivedSlot = -1;
        for (int g = 0; g <= m; g++) {
            int k = inferred[g];
            if (k > 0) {
                double med = NeighbourMedians.neighbourMedian(f, g - 1, g);
                for (int j = 1; j <= k; j++) {
                    timeS[s] = inferredTicks[g][j - 1] / sampleRateHz;
                    factor[s] = med;
                    interp[s] = true;
                    prev[s] = lastReceivedSlot;
                    next[s] = g < m ? s + (k - j) + 1 : -1; // the received slot that follows the run
                    frac[s] = (double) j / (k + 1);
                    receivedStep[s] = -1;
                    onCircle[s] = timeS[s] >= circleFromS && timeS[s] <= circleToS;
                    s++;
                }
            }
            if (g == m) {
                break;
            }
            receivedAt(
                    minTick,
                    f,
                    clean,
                    sampleRateHz,
                    circleFromS,
                    circleToS,
                    m,
                    g,
                    s,
                    timeS,
                    onCircle,
                    factor,
                    receivedStep,
                    stride,
                    side);
            lastReceivedSlot = s;
            s++;
        }
        return new StepTable(
                total,
                m,
                sampleRateHz,
                startEast,
                startNorth,
                timeS,
                factor,
                interp,
                hx,
                hy,
                receivedStep,
                stride,
                side,
                onCircle,
                prev,
                next,
                frac,
                stops);
    }

    /** Steps a method takes at a time. */
    private static final int CHUNK = 64;

    private static void clean(
            Gaps gaps,
            long[] minSeq,
            double[] minTick,
            double stopMinTicks,
            double[] delta,
            boolean[] clean,
            int from,
            int to) {
        for (int i = from; i < to; i++) {
            cleanAt(gaps, minSeq, minTick, stopMinTicks, delta, clean, i);
        }
    }

    /** Step i's period since step i-1, and whether nothing was lost and no pause lies between them. */
    private static void cleanAt(
            Gaps gaps, long[] minSeq, double[] minTick, double stopMinTicks, double[] delta, boolean[] clean, int i) {
        delta[i] = minTick[i] - minTick[i - 1];
        clean[i] = gaps.missingBetween(minSeq[i - 1], minSeq[i]) == 0 && delta[i] <= stopMinTicks;
    }

    /** Slot s: received step g. */
    private static void receivedAt(
            double[] minTick,
            double[] f,
            boolean[] clean,
            double sampleRateHz,
            double circleFromS,
            double circleToS,
            int m,
            int g,
            int s,
            double[] timeS,
            boolean[] onCircle,
            double[] factor,
            int[] receivedStep,
            boolean[] stride,
            byte[] side) {
        timeS[s] = minTick[g] / sampleRateHz;
        onCircle[s] = timeS[s] >= circleFromS && timeS[s] <= circleToS;
        factor[s] = f[g];
        receivedStep[s] = g;
        stride[s] = g > 0 && g + 1 < m && clean[g] && clean[g + 1];
        // beside a hole, or a bout's first or last step: its own two extrema swing with the pelvis'
        // stride-frequency yaw and roll (4-5 deg); the contiguous steps on its other side take that out
        side[s] = stride[s]
                ? 0
                : (g + 1 == m || !clean[g + 1]) && g > 0 && clean[g]
                        ? (byte) (g > 1 && clean[g - 1] ? -2 : -1)
                        : (g == 0 || !clean[g]) && g + 1 < m && clean[g + 1]
                                ? (byte) (g + 2 < m && clean[g + 2] ? 2 : 1)
                                : 0;
    }

    /**
     * The most a maximum after a bout's last step rises over the standing level when it is the body settling, not a
     * heel strike: what settling swings peak to peak ({@link StepDetector#SETTLE_SWING} of the walking median, at
     * most {@link StepDetector#SETTLE_MAX_MS2}); 0 without steps.
     */
    private static double settleBound(DetectedSteps steps) {
        int n = steps.count();
        if (n == 0) {
            return 0;
        }
        ExtremumColumns mx = ExtremumColumns.copyOf(steps.maxima());
        ExtremumColumns mn = ExtremumColumns.copyOf(steps.minima());
        double[] swing = new double[n];
        for (int i = 0; i < n; i++) {
            swing[i] = mx.az(i) - mn.az(i);
        }
        return Math.min(StepDetector.SETTLE_SWING * Medians.select(swing, n), StepDetector.SETTLE_MAX_MS2);
    }

    /** The ticks of the steps inferred in gap g (between step g-1 and step g), null for none; a stop into stops. */
    private static double[] gapTicks(
            DetectedSteps steps,
            DetectorSettings settings,
            double sampleRateHz,
            int m,
            int g,
            long[] minSeq,
            double[] minTick,
            double[] delta,
            boolean[] clean,
            double globalP,
            double stopMinTicks,
            Gaps gaps,
            WalkingTest walking,
            List<Stop> stops) {
        boolean inner = g > 0 && g < m;
        long a = g > 0 ? minSeq[g - 1] : Long.MIN_VALUE;
        long b = g < m ? minSeq[g] : Long.MAX_VALUE;
        double lo = g > 0 ? minTick[g - 1] : Double.NEGATIVE_INFINITY;
        double hi = g < m ? minTick[g] : Double.POSITIVE_INFINITY;
        double p = NeighbourMedians.localPeriod(delta, clean, g, m, globalP);
        double stopTicks = Math.max(stopMinTicks, settings.stopFactor() * p);
        double[] ticks = null;
        if (inner) {
            long missing = gaps.missingBetween(a, b);
            int k = 0;
            if (missing > 0) {
                Gaps.WalkingWindow w = gaps.walkingWindow(a, b, walking);
                if (w.walkSide() != 0) { // a start or a stop in the hole: its steps at the walking side's cadence
                    p = NeighbourMedians.localPeriod(delta, clean, g, m, globalP, w.walkSide());
                }
                // each lost step has two extrema, each either lost or received as an orphan next to its hole
                double extrema = w.walkedLines() + gaps.orphansBeside(a, b, walking);
                // holes that were all walked (walking at both ends, as many lines as walking writes) are walked
                // from the first's start to the last's end, the walking lines surviving between them included (the
                // holes' own time misses the survivors' share); many lines lost there are one walked stretch whose
                // steps the cadence counts. Only where the link lost at least as many lines as got through: a
                // stand after a walk writes noise lines between single lost ones, and those are not walking
                long received = b - a - 1 - missing;
                long byTime = w.leastShare() < 1 || missing < received
                        ? Math.round(w.walkedTime() / p)
                        : missing >= LONG_HOLE_LINES ? Long.MAX_VALUE : Math.round((w.endTick() - w.startTick()) / p);
                k = (int) Math.max(
                        0,
                        Math.min(
                                Math.min(Math.round(delta[g] / p) - 1, (long) Math.ceil(extrema / 2)),
                                Math.min(byTime, gaps.stepsAtMost(a, b, walking))));
                ticks = gaps.place(a, b, walking, k, lo, hi);
            }
            if (delta[g] - (k + 1) * p > stopTicks) {
                stops.add(new Stop(minTick[g - 1] / sampleRateHz, minTick[g] / sampleRateHz));
                if (missing > 0) { // a stop between: the end of one bout and the start of the next
                    double[] end = edge(
                            gaps,
                            walking,
                            steps,
                            g - 1,
                            +1,
                            ExtremumColumns.copyOf(steps.maxima()).seq(g));
                    double[] start = edge(gaps, walking, steps, g, -1, minSeq[g - 1]);
                    if (end != null && start != null) {
                        ticks = concat(end, start);
                    }
                }
            }
        } else if (g == m) {
            ticks = edge(gaps, walking, steps, m - 1, +1, Long.MAX_VALUE);
        } else {
            ticks = edge(gaps, walking, steps, 0, -1, Long.MIN_VALUE);
        }
        return ticks;
    }

    /**
     * Steps lost at the edge of a walking bout, after step {@code step} (dir +1, the bout's last
     * received step) or before it (dir -1, its first), where no received step on the far side
     * bounds them by cadence: counted from the walking stretch there ({@link Gaps#edgeStretch}),
     * placed over its holes, never before (after) that step's minimum. Null if the stretch runs
     * into the step at {@code limitSeq}: no standing in between, so not the edge of a bout.
     */
    private static double[] edge(
            Gaps gaps, WalkingTest walking, DetectedSteps steps, int step, int dir, long limitSeq) {
        ExtremumColumns mx = ExtremumColumns.copyOf(steps.maxima());
        ExtremumColumns mn = ExtremumColumns.copyOf(steps.minima());
        // a bout's end is scanned from its last step's minimum: when that step was paired across a lost
        // line pair (its maximum, a lost minimum, a maximum dropped by alternation, its minimum), the
        // step lost inside it is already inferred in the gap before it, bounded by cadence
        long fromSeq = mn.seq(step);
        int minTick = mn.tick(step);
        Gaps.EdgeStretch e = gaps.edgeStretch(fromSeq, dir, limitSeq, mx.tick(step), minTick, walking);
        if (e.reachedLimit()) {
            return null; // no standing line between two steps: not the edge of a bout
        }
        int k = e.steps();
        if (k == 0) {
            return new double[0];
        }
        return dir > 0
                ? gaps.place(fromSeq, Long.MAX_VALUE, walking, k, minTick, e.edgeTick())
                : gaps.place(Long.MIN_VALUE, fromSeq, walking, k, e.edgeTick(), minTick);
    }

    private static double[] concat(double[] x, double[] y) {
        double[] out = Arrays.copyOf(x, x.length + y.length);
        System.arraycopy(y, 0, out, x.length, y.length);
        return out;
    }

    /** Steps 3-6 into fresh arrays. */
    public Trajectory compute(TrajectoryParams p) {
        return computeInto(p, new TrajectoryBuffer());
    }

    /**
     * Steps 3-6 into a caller-owned buffer (grown if needed, never shrunk); no allocation once the
     * buffer is big enough. The time and interpolated arrays of the result are this table's own.
     * {@link TrajectoryIntegration} says how the headings are taken.
     */
    public Trajectory computeInto(TrajectoryParams p, TrajectoryBuffer buf) {
        return TrajectoryIntegration.run(this, p, buf);
    }

    /** The disturbed stretches for these knobs ({@link DisturbanceCheck}); none without field data. */
    public DisturbanceReport disturbances(TrajectoryParams p) {
        TrajectoryBuffer b = new TrajectoryBuffer();
        computeInto(p, b);
        return disturbances(b);
    }

    /** The disturbed stretches of the last {@link #computeInto} of this table into {@code b}. */
    public DisturbanceReport disturbances(TrajectoryBuffer b) {
        return DisturbanceReport.of(b.field, n, timeS);
    }

    /** Number of step slots, received and inferred. */
    public int size() {
        return n;
    }

    public int receivedSteps() {
        return received;
    }

    public int inferredSteps() {
        return n - received;
    }

    public double sampleRateHz() {
        return sampleRateHz;
    }

    public List<Stop> stops() {
        return stops;
    }

    /** Sum of Weinberg factors (Amax-Amin)^(1/4) over all slots: distance = K * this. */
    public double factorSum() {
        double s = 0;
        for (int i = 0; i < n; i++) {
            s += factor[i];
        }
        return s;
    }

    /** Like {@link #factorSum()} but leaving out the steps timed within [fromS, toS] (a calibration walk). */
    public double factorSumOutside(double fromS, double toS) {
        double s = 0;
        for (int i = 0; i < n; i++) {
            if (!(timeS[i] >= fromS && timeS[i] <= toS)) {
                s += factor[i];
            }
        }
        return s;
    }

    /** Step time of slot i, seconds. */
    public double timeS(int i) {
        return timeS[i];
    }

    public double headerEast() {
        return headerEast;
    }

    public double headerNorth() {
        return headerNorth;
    }
}
