package org.netconsole.core.heading;

import java.util.Arrays;
import java.util.Locale;

/**
 * The calibration circle re-fitted for a walk that does not go round the compass, where the circle alone
 * decides the heading.
 *
 * <p>Shape and centre: a conic of any orientation (soft iron whose axes are not the sensor's) through the
 * stride means of the circle's extrema, undamped. The stride means cancel the gait's roll and pitch at each
 * extremum's phase (the same window as the gravity, {@link TiltCompensation#strideMeans}); on a circle walked
 * at a steady pace they only shrink the ring evenly, which moves neither its centre nor its axis ratio.
 *
 * <p>Attitude: the gravity of a stride mean is not quite the vertical. The forward accelerations of the gait
 * sampled at the extrema's phases do not cancel (the heel-strike braking and the push-off are not half a step
 * apart, and their size goes with the walking speed), so the estimate is pitched by a few tenths of a degree
 * that depend on how fast the subject walks; the circle is walked slower than the walk. A constant pitch
 * error p moves the ring's centre by {@code -Bv p} along the sensor's X axis, exactly like hard iron, and
 * makes Hz swing with heading, {@code Bh p cos(psi)}. Soft iron that couples the horizontal field into the
 * sensor's Z axis makes Hz swing as well, without any tilt, so the circle's own swing cannot tell the two
 * apart (removing it as a tilt doubles that soft iron's offset: 1-3 deg of heading). The walk can: it carries
 * the same soft iron and the walk's own attitude, so the circle's swing less the walk's, at the walk's
 * headings, is the circle's pitch relative to the walk's. Its X part is taken out of the circle's centre
 * ({@code Bv / Bh} times the swing, as for a tilt). The sideways (roll) part is left alone: walking a tight
 * circle the trunk leans into the turn, which turns the body's iron with it and moves Hz without tilting
 * the estimate, and the roll is the centripetal correction's business.
 */
public final class CircleRefit {
    /** Fewest stride means on the circle for a conic (five parameters). */
    public static final int MIN_POINTS = 12;
    /** Heading sectors for the walk's Hz, and the fewest stride means that make one count. */
    static final int SECTORS = 12;

    /**
     * One stride of stride means (a left and a right step's maximum and minimum) makes a sector count: a building's
     * cross legs between corners keep 1-5 that do not turn, and they are the only walking along the sensor's X there.
     */
    static final int MIN_PER_SECTOR = 4;
    /** Largest pitch shift taken, as a share of the ring's radius (1.5 deg of pitch is about 5%). */
    static final double MAX_SHIFT_OF_RADIUS = 0.10;
    /** Least spread of the walk's headings along the sensor's X axis (sector-weighted variance of cos psi). */
    static final double MIN_COS_SPREAD = 0.05;

    /**
     * The circle's pitch relative to the walk's.
     *
     * @param radians     the pitch to take out of the circle's extrema ({@link #apply})
     * @param shiftUt     what it moves the circle's centre by along X, uT
     * @param walkSectors the walk's heading sectors that took part
     * @param note        one line for the operator
     */
    public record Pitch(double radians, double shiftUt, int walkSectors, String note) {
        public static Pitch none(int sectors, String why) {
            return new Pitch(0, 0, sectors, why);
        }
    }

    private CircleRefit() {}

    /** The circle's ring through its stride means (first {@code n}; NaN: none) as a calibration; null if none fits. */
    public static CompassCalibration refit(double[] sx, double[] sy, int n) {
        double[][] p = finite(sx, sy, n);
        if (p[0].length < MIN_POINTS) {
            return null;
        }
        EllipseFit.Ring ring = robustConic(p[0], p[1]);
        if (ring == null) {
            return null;
        }
        BothWaysCircle.Fit both = BothWaysCircle.fit(p[0], p[1], ring);
        return both != null ? both.calibration() : ring.calibration("circle");
    }

    /** The circle's two-part fit when it was walked once each way ({@link BothWaysCircle}); null otherwise. */
    public static BothWaysCircle.Fit bothWays(double[] sx, double[] sy, int n) {
        double[][] p = finite(sx, sy, n);
        EllipseFit.Ring ring = p[0].length < MIN_POINTS ? null : robustConic(p[0], p[1]);
        return BothWaysCircle.fit(p[0], p[1], ring);
    }

    /**
     * The circle's pitch relative to the walk's, from the circle's stride means {@code (sx, sy)} (its ring) and
     * single extrema {@code (hx, hy, hz)} (its Hz swing and radius; first {@code nc} of each), and the walk's
     * stride means {@code (wx, wy, wz)} (first {@code nw}).
     */
    public static Pitch pitch(
            double[] sx,
            double[] sy,
            double[] hx,
            double[] hy,
            double[] hz,
            int nc,
            double[] wx,
            double[] wy,
            double[] wz,
            int nw) {
        return pitch(sx, sy, hx, hy, hz, nc, wx, wy, wz, new boolean[wx.length], null, 0, nw);
    }

    /** Most walking stride means the pitch is read from: a day's session has 700,000; an even sample suffices. */
    static final int WALK_SAMPLE = 60_000;

    /**
     * {@link #pitch(double[], double[], double[], double[], double[], int, double[], double[], double[], int)} with the
     * walk's stride means the first {@code nw} of {@code (wx, wy, wz)} not marked in {@code skip} (the circle's own),
     * evenly sampled down to {@link #WALK_SAMPLE}; and with the walk's extrema's ticks {@code tick} (null: not known)
     * and the longest gap between two of one walking bout, ticks: a steady turn's lap then reaches its bout's first and
     * last extrema across stride means a lost line left unreadable ({@link #steadyTurn}).
     */
    public static Pitch pitch(
            double[] sx,
            double[] sy,
            double[] hx,
            double[] hy,
            double[] hz,
            int nc,
            double[] wx,
            double[] wy,
            double[] wz,
            boolean[] skip,
            int[] tick,
            double maxGapTicks,
            int nw) {
        double[][] p = finite(sx, sy, nc);
        EllipseFit.Ring ring = p[0].length < MIN_POINTS ? null : robustConic(p[0], p[1]);
        if (ring == null) {
            return Pitch.none(0, "the calibration circle has too few strides for its pitch");
        }
        CompassCalibration cal = ring.calibration("circle");
        // the circle's Hz swing from its single extrema (a stride mean of Hz would shrink it with the ring)
        double[] cos = new double[nc];
        double[] sin = new double[nc];
        double radius = 0;
        for (int i = 0; i < nc; i++) {
            double a = Math.atan2(cal.y(hx[i], hy[i]), cal.x(hx[i], hy[i]));
            cos[i] = Math.cos(a);
            sin[i] = Math.sin(a);
            radius += Math.hypot(hx[i] - ring.cx(), hy[i] - ring.cy()) / nc;
        }
        boolean[] use = new boolean[nc];
        for (int i = 0; i < nc; i++) {
            use[i] = !Double.isNaN(hz[i]);
        }
        double[] swing = CompassCalibrator.fitHz(Arrays.copyOf(hz, nc), cos, sin, use);
        if (swing == null || !(swing[0] > 0)) {
            return Pitch.none(0, "the calibration circle's Hz does not fit a swing");
        }
        // the walk's Hz against that swing: the median per heading sector (steel by the walk bends Hz for a few
        // steps; the median of a sector is the walk's field there)
        int[] sectorOf = new int[nw];
        double[] resid = new double[nw];
        double[] cosSum = new double[SECTORS];
        int[] count = new int[SECTORS];
        int step = Math.max(1, nw / WALK_SAMPLE);
        // the walk's loops' bodies are methods of their own, called once an extremum: compiled by invocation rather
        // than interpreted until the loop's OSR compile after ~60,000 of a day's extrema
        Bouts bouts = new Bouts(tick, maxGapTicks);
        for (int j = 0; j < nw; j++) {
            walkAt(cal, wx, wy, wz, skip, bouts, swing, step, sectorOf, resid, cosSum, count, j);
        }
        double[][] res = new double[SECTORS][];
        int[] fill = new int[SECTORS];
        for (int k = 0; k < SECTORS; k++) {
            res[k] = new double[count[k]];
        }
        for (int j = 0; j < nw; j++) {
            residualAt(sectorOf, resid, res, fill, j);
        }
        // residual = dc0 + e cos(psi) per sector, each sector weighing alike (a long leg is not more evidence
        // of the pitch than a short one); dc0 only when the sectors differ along X
        double s1 = 0;
        double sc = 0;
        double scc = 0;
        double sr = 0;
        double src = 0;
        int sectors = 0;
        for (int k = 0; k < SECTORS; k++) {
            if (count[k] < MIN_PER_SECTOR) {
                continue;
            }
            double c = cosSum[k] / count[k];
            double r = CalibrationRefiner.median(res[k], count[k]);
            s1++;
            sc += c;
            scc += c * c;
            sr += r;
            src += r * c;
            sectors++;
        }
        if (sectors == 0) {
            return Pitch.none(0, "no walking to compare the calibration circle's pitch with");
        }
        double spread = scc / s1 - (sc / s1) * (sc / s1);
        double e;
        if (sectors >= 2 && spread >= MIN_COS_SPREAD) {
            e = (s1 * src - sc * sr) / (s1 * scc - sc * sc);
        } else if (scc / s1 >= 0.25) {
            e = src / scc; // one direction: the field's vertical taken as the circle's
        } else {
            return Pitch.none(sectors, "the walk's headings do not show the calibration circle's pitch");
        }
        double shift = -swing[0] / radius * e;
        if (!(Math.abs(shift) <= MAX_SHIFT_OF_RADIUS * radius)) {
            return Pitch.none(
                    sectors,
                    String.format(
                            Locale.ROOT,
                            "the calibration circle's pitch against the walk's "
                                    + "(%.2f uT) is implausible: not taken",
                            shift));
        }
        return new Pitch(
                shift / swing[0],
                shift,
                sectors,
                String.format(
                        Locale.ROOT,
                        "calibration circle pitched "
                                + "%+.2f deg against the walk (its Hz in %d heading sectors): centre %+.2f uT along X",
                        Math.toDegrees(shift / swing[0]),
                        sectors,
                        shift));
    }

    /** Walk extremum j's heading sector (-1: not sampled, not read) and its Hz off the circle's swing. */
    private static void walkAt(
            CompassCalibration cal,
            double[] wx,
            double[] wy,
            double[] wz,
            boolean[] skip,
            Bouts bouts,
            double[] swing,
            int step,
            int[] sectorOf,
            double[] resid,
            double[] cosSum,
            int[] count,
            int j) {
        sectorOf[j] = -1;
        if (j % step != 0
                || skip[j]
                || Double.isNaN(wx[j])
                || Double.isNaN(wz[j])
                || (turning(cal, wx, wy, skip, j) && !steadyTurn(cal, wx, wy, skip, bouts, j))) {
            return;
        }
        double a = Math.atan2(cal.y(wx[j], wy[j]), cal.x(wx[j], wy[j]));
        int k = Math.min(SECTORS - 1, (int) ((a + Math.PI) / (2 * Math.PI) * SECTORS));
        sectorOf[j] = k;
        resid[j] = wz[j] - (swing[0] + swing[1] * Math.cos(a) + swing[2] * Math.sin(a));
        cosSum[k] += Math.cos(a);
        count[k]++;
    }

    private static void residualAt(int[] sectorOf, double[] resid, double[][] res, int[] fill, int j) {
        if (sectorOf[j] >= 0) {
            res[sectorOf[j]][fill[sectorOf[j]]++] = resid[j];
        }
    }

    /** Most a walk's heading may turn over a stride for its Hz to be the walk's attitude's (a bend of 7 m). */
    static final double MAX_STRIDE_TURN_DEG = 10;

    /**
     * Whether the walk turns by more than {@link #MAX_STRIDE_TURN_DEG} between the stride means a stride before and
     * after {@code j} (or either is missing): walking a bend the trunk leans into it, which turns the body's iron and
     * moves Hz as no pitch would (a walk round a 4 m circle read as 1.6 deg of pitch).
     */
    static boolean turning(CompassCalibration cal, double[] wx, double[] wy, boolean[] skip, int j) {
        int a = j - 4;
        int b = j + 4;
        if (a < 0 || b >= wx.length || skip[a] || skip[b] || Double.isNaN(wx[a]) || Double.isNaN(wx[b])) {
            return true;
        }
        double d = Angles.shortestArc(
                Math.atan2(cal.y(wx[a], wy[a]), cal.x(wx[a], wy[a])),
                Math.atan2(cal.y(wx[b], wy[b]), cal.x(wx[b], wy[b])));
        return Math.abs(Math.toDegrees(d)) > 2 * MAX_STRIDE_TURN_DEG;
    }

    /** Most a stride's turn may differ from the stride's own on a steady turn, as a share of it. */
    static final double STEADY_RATE_SHARE = 0.5;
    /** Most extrema a steady turn's stride may be apart from the next one read (lost lines between). */
    static final int MAX_STRIDE_GAP = 12;

    /**
     * Whether stride mean {@code j} turns as part of a steady turn of a full revolution or more (counting the lap's
     * first and last strides, on which no stride mean is centred): every stride of it turns the same way by within
     * {@link #STEADY_RATE_SHARE} of {@code j}'s own turn. On such a turn the trunk's lean and the centripetal tilt
     * are steady, so their Hz goes with the sideways axis of the sensor ({@code sin psi}) all round the compass,
     * which the pitch's {@code cos psi} fit over sectors weighing alike does not see; a corner or a half circle puts
     * the lean into a few sectors only.
     */
    static boolean steadyTurn(CompassCalibration cal, double[] wx, double[] wy, boolean[] skip, int j) {
        return steadyTurn(cal, wx, wy, skip, new Bouts(null, 0), j);
    }

    /**
     * The walk's extrema's ticks (null: not known) and the longest gap inside one walking bout, ticks. A lost line in
     * a bout's first or last stride leaves up to four more stride means unreadable there (each spans two extrema
     * either side): the lap still turned through them.
     */
    record Bouts(int[] tick, double maxGapTicks) {
        /**
         * The bout's first (dir -1) or last (+1) extremum on from {@code k} (ticks apart within the gap, no skip), at
         * most {@link #MAX_STRIDE_GAP} extrema on: no more than the lap's steady strides bridge inside it.
         */
        int edge(boolean[] skip, int k, int dir) {
            int e = k;
            while (tick != null
                    && e + dir >= 0
                    && e + dir < tick.length
                    && Math.abs(e + dir - k) <= MAX_STRIDE_GAP
                    && !skip[e + dir]
                    && Math.abs(tick[e + dir] - tick[e]) <= maxGapTicks) {
                e += dir;
            }
            return e;
        }
    }

    static boolean steadyTurn(CompassCalibration cal, double[] wx, double[] wy, boolean[] skip, Bouts bouts, int j) {
        int a = j - 4;
        int b = j + 4;
        if (a < 0 || b >= wx.length || !readable(wx, skip, a) || !readable(wx, skip, b)) {
            return false;
        }
        double own = Angles.shortestArc(heading(cal, wx, wy, a), heading(cal, wx, wy, b)) / (b - a);
        // rates per tick when the ticks are known: a lost line's extrema turned too, uncounted in the stride means
        int[] t = bouts.tick();
        double ownRate = t != null ? own * (b - a) / (t[b] - t[a]) : own;
        if (Math.abs(Math.toDegrees(own)) * 8 <= 2 * MAX_STRIDE_TURN_DEG) {
            return false;
        }
        // a lap's first and last strides have no stride mean centred on them: one stride's turn each end is the lap's
        double credit = 2 * (b - j) * Math.abs(own);
        double turned = Math.abs(own) * (b - a);
        int[] reach = {a, b};
        for (int side = 0; side < 2; side++) {
            int dir = side == 0 ? -1 : 1;
            int from = reach[side];
            boolean steady = true;
            while (turned + credit < 2 * Math.PI) {
                int to = next(wx, skip, from, dir);
                boolean end = to == from;
                if (end) {
                    to = last(wx, skip, from, dir); // the bout's last part-stride, its rate swung by the pelvis' yaw
                }
                if (to == from) {
                    break;
                }
                double d = dir * Angles.shortestArc(heading(cal, wx, wy, from), heading(cal, wx, wy, to));
                double rate = d / (t != null ? Math.abs(t[to] - t[from]) : Math.abs(to - from));
                if (Math.abs(rate - ownRate) > (end ? 1 : STEADY_RATE_SHARE) * Math.abs(ownRate)) {
                    steady = false;
                    break;
                }
                turned += Math.abs(d);
                from = to;
                if (end) {
                    break;
                }
            }
            reach[side] = from;
            if (steady && bouts.tick() != null) {
                credit += Math.abs(own) * beyondCredit(bouts, skip, a, b, from, dir);
            }
        }
        // and one stride per heading sector at least: a pivot is no lap, whatever it turns
        return turned + credit >= 2 * Math.PI && reach[1] - reach[0] + 2 * (b - j) >= 4 * SECTORS;
    }

    /**
     * Extrema of turn between the lap's last readable stride mean {@code from} and its bout's edge beyond the two the
     * credit counts already, from the ticks at the lap's own extremum spacing (over {@code a..b}): lost extrema
     * turned too.
     */
    private static double beyondCredit(Bouts bouts, boolean[] skip, int a, int b, int from, int dir) {
        int[] t = bouts.tick();
        double spacing = (double) (t[b] - t[a]) / (b - a);
        int edge = bouts.edge(skip, from, dir);
        return Math.max(0, Math.abs(t[edge] - t[from]) / spacing - 2);
    }

    /** The stride mean a stride on from {@code from} along {@code dir}, or the next readable within the gap; else from. */
    private static int next(double[] wx, boolean[] skip, int from, int dir) {
        for (int to = from + 4 * dir; to >= 0 && to < wx.length && Math.abs(to - from) <= MAX_STRIDE_GAP; to += dir) {
            if (readable(wx, skip, to)) {
                return to;
            }
        }
        return from;
    }

    /** The farthest readable stride mean less than a stride on from {@code from} along {@code dir}; else from. */
    private static int last(double[] wx, boolean[] skip, int from, int dir) {
        for (int to = from + 3 * dir; to != from; to -= dir) {
            if (to >= 0 && to < wx.length && readable(wx, skip, to)) {
                return to;
            }
        }
        return from;
    }

    private static boolean readable(double[] wx, boolean[] skip, int k) {
        return !skip[k] && !Double.isNaN(wx[k]);
    }

    private static double heading(CompassCalibration cal, double[] wx, double[] wy, int k) {
        return Math.atan2(cal.y(wx[k], wy[k]), cal.x(wx[k], wy[k]));
    }

    /**
     * Takes {@code pitch} out of the extrema marked in {@code which}: their (Hx, Hz) turned by it in the vertical
     * plane of the sensor's X axis, as the gravity estimate turned by it would give (first order: Hx moves by
     * {@code pitch * Bv}).
     */
    public static void apply(double pitch, double[] hx, double[] hz, boolean[] which) {
        if (pitch == 0) {
            return;
        }
        double c = Math.cos(pitch);
        double s = Math.sin(pitch);
        for (int k = 0; k < hx.length; k++) {
            if (which[k]) {
                double x = hx[k];
                hx[k] = c * x + s * hz[k];
                hz[k] = c * hz[k] - s * x;
            }
        }
    }

    /** Largest axis ratio of the circle's conic: body iron stretches a ring by a few percent, not by half. */
    static final double MAX_AXIS_RATIO = 1.5;

    /** A conic through the points, then again without those beyond 4 median absolute deviations off it. */
    static EllipseFit.Ring robustConic(double[] x, double[] y) {
        double[] w = new double[x.length];
        Arrays.fill(w, 1.0);
        EllipseFit.dropStrays(x, y, w); // a corrupted line's stride means
        EllipseFit.Ring e = EllipseFit.conic(x, y, w);
        if (e == null) {
            return null;
        }
        double[] dev = new double[x.length];
        for (int i = 0; i < x.length; i++) {
            dev[i] = e.deviation(x[i], y[i]);
        }
        double limit = CalibrationRefiner.outlierLimit(dev, dev.length);
        int kept = 0;
        for (int i = 0; i < x.length; i++) {
            w[i] = w[i] > 0 && dev[i] <= limit ? 1 : 0;
            kept += (int) w[i];
        }
        EllipseFit.Ring f = kept >= MIN_POINTS ? EllipseFit.conic(x, y, w) : e;
        return f != null && f.axisRatio() < MAX_AXIS_RATIO ? f : null;
    }

    private static double[][] finite(double[] x, double[] y, int n) {
        double[] fx = new double[n];
        double[] fy = new double[n];
        int m = 0;
        for (int i = 0; i < n; i++) {
            if (!Double.isNaN(x[i]) && !Double.isNaN(y[i])) {
                fx[m] = x[i];
                fy[m++] = y[i];
            }
        }
        return new double[][] {Arrays.copyOf(fx, m), Arrays.copyOf(fy, m)};
    }
}
