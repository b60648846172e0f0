package org.netconsole.core.heading;

import java.util.Arrays;
import java.util.Locale;

/**
 * Refines a static calibration over a session's own walking, once that walking has gone round the
 * compass (a track, a loop, corridors in three or four directions).
 *
 * <p>Why: the calibration walk is a small circle, walked slower, leaning into the turn, with the
 * centripetal acceleration of a 1.5 m radius; the walk proper is none of that. A constant error in
 * the attitude (1 deg of pitch moves Hx by {@code Bv * 1 deg}, over two degrees of heading at 65 deg
 * inclination) is indistinguishable from hard iron and is not the same on the circle as on the
 * walk; and the percentile method keeps 20% of the offset by design (its 0.8). What is left acts
 * like hard iron: a heading error of one cycle per turn, which makes every lap of a loop drift by
 * the same vector. The walk's own (Hx', Hy') lie on the same ring as the circle's, many times over,
 * so a ring fitted to them shows the residual directly.
 *
 * <p>How: the extrema of the received steps are put through {@code base}; when their headings fill
 * all {@link #SECTORS} sectors with at least {@link #MIN_PER_SECTOR} points each, an ellipse of any
 * orientation is fitted (offsets, scales and the cross term of soft iron whose axes are not the
 * sensor's: {@link CompassCalibration#xy()}); when they go round the
 * compass with gaps of at most {@link #MAX_EMPTY_SECTORS} sectors (corridors, a rectangle), only a
 * circle (the offsets); otherwise the base stands (a straight walk, out and back, an L). The fit is
 * plain least squares over the points, which lets the steady straight walking (most points, and
 * the walking the calibration is for) outweigh the few steps of each corner, where the subject
 * leans into the turn; weighting each sector alike was measured worse on a walk along four
 * directions (path error 2.1-4.4 m against 1.3-3.0 m) and no better on a track. For the centre
 * alone (a few directions), though, each sector weighs no more than the sector opposite it: a walk
 * with a long leg east and a short one back west would otherwise pull the centre towards the
 * long leg wherever the ring is not quite a circle, and that is a heading error of one cycle per
 * turn on the whole walk (on the simulator's four-direction walk, path error 3.3 m mean over 20
 * seeds, 1.9 m with the balance). Points beyond
 * 0.5-1.5 times the median radius are cut first, and a second fit leaves out points farther than
 * {@link #OUTLIER_MADS} median absolute deviations from the ring (magnetic disturbances, lines
 * corrupted in EEPROM). The refinement is refused when it would move
 * the centre of a base from a calibration walk by more than {@link #MAX_SHIFT_OF_RADIUS} of the
 * radius or change its axis ratio by more than {@link #MAX_RATIO_CHANGE}: the base then was not wrong
 * by a residual but the walk's field is not the circle's (indoors, near steel), and the operator
 * should look. Without a base (the session's calibration walk was lost) the walk calibrates alone.
 */
public final class CalibrationRefiner {
    /** Heading sectors the walk must fill. */
    public static final int SECTORS = 12;
    /** Fewest points per sector. */
    public static final int MIN_PER_SECTOR = 6;
    /**
     * Most consecutive sectors without {@link #MIN_PER_SECTOR} points for a centre-only refinement:
     * walks along three or four directions (a building's corridors, a rectangle) place the ring's
     * centre, though not its shape; two directions (out and back, an L) do not.
     */
    public static final int MAX_EMPTY_SECTORS = 3;

    static final double OUTLIER_MADS = 4.0;
    static final double MAX_SHIFT_OF_RADIUS = 0.25;
    static final double MAX_RATIO_CHANGE = 0.15;
    /**
     * A walk in all headings whose ring is fitted to this many times the calibration walk's extrema outweighs it,
     * however far the two differ, as long as its own field lies cleanly on its ring ({@link #MAX_CLEAN_SCATTER}).
     */
    static final int EVIDENCE_FACTOR = 10;
    /**
     * Median relative distance of the walk's points from its ring for it to count as clean: on a stadium lap it is
     * about 1% (stride means, the walking attitude's residue); a field disturbed by steel scatters far more.
     */
    static final double MAX_CLEAN_SCATTER = 0.03;
    /** How many times the levelled calibration circle's extrema a walk in all headings needs to replace it. */
    static final int LEVELLED_EVIDENCE_FACTOR = 3;

    /**
     * What the refinement did.
     *
     * @param calibration the refined calibration, or the base when not {@code refined}
     * @param refined     whether the walk refined the base
     * @param points      walking extrema used
     * @param shiftUt     how far the centre moved, microtesla (after the base)
     * @param radiusUt    the fitted ring's mean radius, microtesla
     * @param allHeadings whether the walk filled every heading (an ellipse of its own), not only a centre
     * @param reason      why not, when not refined; else a one-line summary
     */
    public record Result(
            CompassCalibration calibration,
            boolean refined,
            int points,
            double shiftUt,
            double radiusUt,
            boolean allHeadings,
            String reason) {}

    private CalibrationRefiner() {}

    /** An ellipse of any orientation when the walk filled every sector, else a circle (the centre only). */
    private static EllipseFit.Ring ring(double[] x, double[] y, double[] w, boolean allHeadings) {
        return allHeadings ? EllipseFit.conic(x, y, w) : EllipseFit.Ring.circle(EllipseFit.circle(x, y, w));
    }

    /** Most values a median is taken over; a day's walk has 700,000 extrema and an even sample suffices. */
    static final int MEDIAN_SAMPLE = 20_001;

    /** Median of the first n values (of an evenly spaced sample of them when there are many); 0 if none. */
    static double median(double[] v, int n) {
        if (n == 0) {
            return 0;
        }
        int m = Math.min(n, MEDIAN_SAMPLE);
        double[] s = new double[m];
        for (int i = 0; i < m; i++) {
            s[i] = v[(int) ((long) i * n / m)];
        }
        Arrays.sort(s);
        return s[m / 2];
    }

    /**
     * The deviation off a ring beyond which a point is an outlier: {@link #OUTLIER_MADS} times the median of the first
     * {@code n} deviations (left as they are), at least a tiny one so that a perfect ring keeps its points.
     */
    static double outlierLimit(double[] dev, int n) {
        return OUTLIER_MADS * Math.max(median(dev, n), 1e-9);
    }

    static int longestEmptyRun(int[] count) {
        int longest = 0;
        for (int start = 0; start < count.length; start++) {
            int run = 0;
            while (run < count.length && count[(start + run) % count.length] < MIN_PER_SECTOR) {
                run++;
            }
            longest = Math.max(longest, run);
        }
        return longest;
    }

    /** Refines {@code base} with the first {@code n} walking (Hx, Hy) pairs. */
    public static Result refine(CompassCalibration base, double[] hx, double[] hy, int n) {
        return refine(base, hx, hy, n, null, null);
    }

    /** {@link #refine(CompassCalibration, double[], double[], int, double[], double[], int)}, the base's evidence unknown. */
    public static Result refine(CompassCalibration base, double[] hx, double[] hy, int n, double[] sx, double[] sy) {
        return refine(base, hx, hy, n, sx, sy, UNKNOWN_EVIDENCE);
    }

    /** The base's evidence when the caller does not say: no walk outweighs it. */
    static final int UNKNOWN_EVIDENCE = Integer.MAX_VALUE / EVIDENCE_FACTOR;

    /**
     * Refines {@code base} with the first {@code n} walking (Hx, Hy) pairs, fitting the ellipse of a walk in
     * all headings to their stride means {@code (sx, sy)} ({@link TiltCompensation#strideMeans}; NaN where an
     * extremum has no whole stride of walking around it, left out) when given. Single extrema carry the
     * gait's roll and pitch off the stride's mean attitude, which spreads each steady stretch's points along
     * the sensor's Y and X axes across the ring; an ellipse, free in its axes, turns its tangent towards those
     * spreads where the walk dwells, a wrong axis ratio (measured: 1.7% on a stadium lap, a heading error of
     * two cycles per turn, -0.5 deg on both straights). The coverage test and the centre-only fit keep the
     * single extrema: a circle has no axis ratio to get wrong, and a walk along a few directions fills the
     * sectors between them with its corners, where a stride mean cuts the chord of the turn (3% inside the
     * ring for 45 deg a stride).
     */
    public static Result refine(
            CompassCalibration base, double[] hx, double[] hy, int n, double[] sx, double[] sy, int baseEvidence) {
        return refine(base, hx, hy, n, sx, sy, baseEvidence, false);
    }

    /**
     * {@link #refine(CompassCalibration, double[], double[], int, double[], double[], int)}; {@code levelledCircle}: the
     * base is the calibration circle re-fitted and levelled with the walk ({@link CircleRefit}). A walk round the
     * compass in a few directions then leaves its centre alone (a few corridors' single extrema, their corners walked
     * leaning, are the noisier estimate), and a walk in all headings replaces it only with at least
     * {@link #LEVELLED_EVIDENCE_FACTOR} times its extrema (one lap of a small circle is no better evidence than the
     * calibration circle, and it is walked leaning all the way).
     */
    public static Result refine(
            CompassCalibration base,
            double[] hx,
            double[] hy,
            int n,
            double[] sx,
            double[] sy,
            int baseEvidence,
            boolean levelledCircle) {
        double[] x = new double[n];
        double[] y = new double[n];
        // each pass is a method over CHUNK extrema at a time: compiled by invocation, not interpreted until OSR
        for (int i = 0; i < n; i += CHUNK) {
            calibrated(base, hx, hy, x, y, i, Math.min(n, i + CHUNK));
        }
        // a first, robust cut around the base's ring: wild values (corrupted lines) would pull an algebraic fit
        double[] radii = new double[n];
        for (int i = 0; i < n; i += CHUNK) {
            radii(x, y, radii, i, Math.min(n, i + CHUNK));
        }
        double medianRadius = median(radii, n);
        int[] sector = new int[n];
        int[] count = new int[SECTORS];
        for (int i = 0; i < n; i += CHUNK) {
            sectors(x, y, radii, medianRadius, sector, count, i, Math.min(n, i + CHUNK));
        }
        int emptyRun = longestEmptyRun(count);
        boolean allHeadings = emptyRun == 0;
        if (levelledCircle && allHeadings && n < LEVELLED_EVIDENCE_FACTOR * baseEvidence) {
            return new Result(
                    base,
                    false,
                    n,
                    0,
                    Double.NaN,
                    true,
                    String.format(
                            Locale.ROOT,
                            "the walk goes through "
                                    + "every heading but with %d extrema against the calibration circle's %d: the circle, levelled "
                                    + "with the walk, stands",
                            n,
                            baseEvidence));
        }
        if (!allHeadings && emptyRun <= MAX_EMPTY_SECTORS && levelledCircle) {
            return new Result(
                    base,
                    false,
                    n,
                    0,
                    Double.NaN,
                    false,
                    String.format(
                            Locale.ROOT,
                            "the walk goes round "
                                    + "the compass in a few directions (at most %d deg without any), not every heading: the calibration "
                                    + "circle, levelled with the walk, stands",
                            emptyRun * 360 / SECTORS));
        }
        if (emptyRun > MAX_EMPTY_SECTORS) {
            return new Result(
                    base,
                    false,
                    n,
                    0,
                    Double.NaN,
                    false,
                    String.format(
                            Locale.ROOT,
                            "the walk does not go round the compass (%d of %d sectors of %d deg with %d+ extrema, %d deg "
                                    + "without any)",
                            (int) Arrays.stream(count)
                                    .filter(c -> c >= MIN_PER_SECTOR)
                                    .count(),
                            SECTORS,
                            360 / SECTORS,
                            MIN_PER_SECTOR,
                            emptyRun * 360 / SECTORS));
        }
        double[] w = new double[n];
        if (allHeadings && sx != null) {
            // the ellipse from the stride means, cut around the base's ring as the single extrema were
            for (int i = 0; i < n; i += CHUNK) {
                strideMeans(base, sx, sy, x, y, radii, i, Math.min(n, i + CHUNK));
            }
            int m = 0;
            double[] kept = w; // the weights come after: a day's walk has 700,000 points
            for (int i = 0; i < n; i += CHUNK) {
                m = kept(radii, kept, m, i, Math.min(n, i + CHUNK));
            }
            double r = median(kept, m);
            for (int i = 0; i < n; i += CHUNK) {
                ringCut(radii, r, sector, i, Math.min(n, i + CHUNK));
            }
        }
        for (int i = 0; i < n; i += CHUNK) {
            weights(sector, w, i, Math.min(n, i + CHUNK));
        }
        if (!allHeadings) {
            // a centre from a few directions: each sector weighs no more than a walked sector opposite it
            // (three directions 120 deg apart have none: their legs keep their weight)
            for (int i = 0; i < n; i += CHUNK) {
                opposite(sector, count, w, i, Math.min(n, i + CHUNK));
            }
        }
        EllipseFit.Ring e = ring(x, y, w, allHeadings);
        if (e == null) {
            return new Result(base, false, n, 0, Double.NaN, allHeadings, "the walk's field does not fit a ring");
        }
        // second pass without the points far off the ring
        double[] kept = radii; // the radii are done with
        int k = 0;
        for (int i = 0; i < n; i += CHUNK) {
            k = deviations(e, x, y, w, kept, k, i, Math.min(n, i + CHUNK));
        }
        double limit = outlierLimit(kept, k);
        int used = 0;
        for (int i = 0; i < n; i += CHUNK) {
            used += outlierCut(e, x, y, w, limit, i, Math.min(n, i + CHUNK));
        }
        e = ring(x, y, w, allHeadings);
        if (e == null) {
            return new Result(base, false, n, 0, Double.NaN, allHeadings, "the walk's field does not fit a ring");
        }
        double radius = e.radius();
        double shift = Math.hypot(e.cx(), e.cy());
        double ratio = e.axisRatio();
        // with no calibration walk to contradict, the walk's ring is all there is
        boolean hasBase = !base.equals(CompassCalibration.NONE);
        boolean differs = shift > MAX_SHIFT_OF_RADIUS * radius || ratio - 1 > MAX_RATIO_CHANGE;
        double scatter = ringScatter(e, x, y, w, radii);
        boolean outweighs = allHeadings && used >= EVIDENCE_FACTOR * baseEvidence && scatter <= MAX_CLEAN_SCATTER;
        if (hasBase && differs && !outweighs) {
            String evidence = baseEvidence < UNKNOWN_EVIDENCE
                    ? String.format(Locale.ROOT, "%d walking extrema against " + "%d, ", used, baseEvidence)
                    : "";
            return new Result(
                    base,
                    false,
                    used,
                    shift,
                    radius,
                    allHeadings,
                    String.format(
                            Locale.ROOT,
                            "the walk's field differs from the calibration walk's (centre %.2f uT away, axis ratio %.3f, %sits "
                                    + "scatter %.1f%% of the radius): kept the calibration walk's",
                            shift,
                            ratio,
                            evidence,
                            100 * scatter));
        }
        // The ring after the base is (B h + b - c)^T Q (B h + b - c) = 1 with B the base's (symmetric)
        // matrix: in the raw field, centre B^-1 (c - b) and shape B Q B. Its correction is the symmetric
        // square root of that shape (soft iron is symmetric, so this is its inverse, without a rotation of
        // its own), scaled so the longer axis keeps its length as the base methods do.
        Sym2 b = new Sym2(base.xsf(), base.xy(), base.ysf());
        Sym2 qRaw = b.sandwich(e.q());
        double[] cRaw = b.solve(e.cx() - base.xoff(), e.cy() - base.yoff());
        Sym2 t = qRaw.sqrt().scale(1 / Math.sqrt(qRaw.minEigenvalue()));
        double[] off = t.times(-cRaw[0], -cRaw[1]);
        CompassCalibration c =
                new CompassCalibration(t.a(), t.d(), off[0], off[1], hasBase ? base.method() + "+walk" : "walk", t.b());
        return new Result(
                c,
                true,
                used,
                shift,
                radius,
                allHeadings,
                allHeadings
                        ? String.format(
                                Locale.ROOT,
                                "refined over %d walking extrema in all headings: centre moved %.2f uT, axis ratio %.3f%s",
                                used,
                                shift,
                                ratio,
                                differs
                                        ? String.format(
                                                Locale.ROOT,
                                                " (against %d on the calibration walk: the walk's evidence "
                                                        + "outweighs it)",
                                                baseEvidence)
                                        : "")
                        : String.format(
                                Locale.ROOT,
                                "centre refined over %d "
                                        + "walking extrema in headings round the compass (at most %d deg without any): moved %.2f uT",
                                used,
                                emptyRun * 360 / SECTORS,
                                shift));
    }

    /**
     * Median relative distance of the weighted points from the ring: a clean walk's field lies on it; {@code dev}
     * (as long as x) for scratch.
     */
    static double ringScatter(EllipseFit.Ring e, double[] x, double[] y, double[] w, double[] dev) {
        int k = 0;
        for (int i = 0; i < x.length; i += CHUNK) {
            k = deviations(e, x, y, w, dev, k, i, Math.min(x.length, i + CHUNK));
        }
        return median(dev, k);
    }

    /**
     * The extrema a pass's method takes at a time: the method is compiled by invocation once about a hundred chunks
     * went through (a day's 260,000 extrema), where a day-long loop would run interpreted until its OSR compile after
     * 60,000 iterations. Each pass visits the extrema in the same order as one loop would.
     */
    private static final int CHUNK = 64;

    /** Extrema from..to-1: their field after the base calibration. */
    private static void calibrated(
            CompassCalibration base, double[] hx, double[] hy, double[] x, double[] y, int from, int to) {
        for (int i = from; i < to; i++) {
            x[i] = base.x(hx[i], hy[i]);
            y[i] = base.y(hx[i], hy[i]);
        }
    }

    private static void radii(double[] x, double[] y, double[] radii, int from, int to) {
        for (int i = from; i < to; i++) {
            radii[i] = Math.hypot(x[i], y[i]);
        }
    }

    /** Extrema from..to-1: their heading sector (counted), -1 off the base's ring. */
    private static void sectors(
            double[] x, double[] y, double[] radii, double medianRadius, int[] sector, int[] count, int from, int to) {
        for (int i = from; i < to; i++) {
            if (radii[i] < 0.5 * medianRadius || radii[i] > 1.5 * medianRadius) {
                sector[i] = -1;
                continue;
            }
            double a = Math.atan2(y[i], x[i]) + Math.PI;
            sector[i] = Math.min(SECTORS - 1, (int) (a / (2 * Math.PI) * SECTORS));
            count[sector[i]]++;
        }
    }

    /** Extrema from..to-1: their stride means after the base calibration (0, 0 and a NaN radius without one). */
    private static void strideMeans(
            CompassCalibration base,
            double[] sx,
            double[] sy,
            double[] x,
            double[] y,
            double[] radii,
            int from,
            int to) {
        for (int i = from; i < to; i++) {
            x[i] = Double.isNaN(sx[i]) ? 0 : base.x(sx[i], sy[i]);
            y[i] = Double.isNaN(sx[i]) ? 0 : base.y(sx[i], sy[i]);
            radii[i] = Double.isNaN(sx[i]) ? Double.NaN : Math.hypot(x[i], y[i]);
        }
    }

    /** The count kept after radii from..to-1 (those that are numbers kept from index m on). */
    private static int kept(double[] radii, double[] kept, int m, int from, int to) {
        for (int i = from; i < to; i++) {
            if (!Double.isNaN(radii[i])) {
                kept[m++] = radii[i];
            }
        }
        return m;
    }

    private static void ringCut(double[] radii, double r, int[] sector, int from, int to) {
        for (int i = from; i < to; i++) {
            sector[i] = Double.isNaN(radii[i]) || radii[i] < 0.5 * r || radii[i] > 1.5 * r ? -1 : 0;
        }
    }

    private static void weights(int[] sector, double[] w, int from, int to) {
        for (int i = from; i < to; i++) {
            w[i] = sector[i] < 0 ? 0 : 1.0;
        }
    }

    /** Extrema from..to-1: each weight no more than the walked sector opposite its own. */
    private static void opposite(int[] sector, int[] count, double[] w, int from, int to) {
        for (int i = from; i < to; i++) {
            if (sector[i] >= 0) {
                int opp = count[(sector[i] + SECTORS / 2) % SECTORS];
                if (opp >= MIN_PER_SECTOR) {
                    w[i] = Math.min(1.0, (double) opp / count[sector[i]]);
                }
            }
        }
    }

    /** The count kept after points from..to-1 (the weighted ones' distance from the ring kept from index k on). */
    private static int deviations(
            EllipseFit.Ring e, double[] x, double[] y, double[] w, double[] dev, int k, int from, int to) {
        for (int i = from; i < to; i++) {
            if (w[i] > 0) {
                dev[k++] = e.deviation(x[i], y[i]);
            }
        }
        return k;
    }

    /** How many of points from..to-1 keep their weight; those without one or beyond the limit get weight 0. */
    private static int outlierCut(
            EllipseFit.Ring e, double[] x, double[] y, double[] w, double limit, int from, int to) {
        int used = 0;
        for (int i = from; i < to; i++) {
            if (w[i] == 0 || e.deviation(x[i], y[i]) > limit) {
                w[i] = 0;
            } else {
                used++;
            }
        }
        return used;
    }
}
