package org.netconsole.core.dr;

import java.util.Arrays;
import java.util.List;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.heading.BothWaysCircle;
import org.netconsole.core.heading.CircleRefit;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.heading.LeanIron;
import org.netconsole.core.heading.TiltCompensation;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.ExtremumColumns;

/**
 * The calibration circle's attitude, made right before anything is calibrated on it: its centripetal
 * correction self-consistent ({@link #selfConsistentTurns}) and its pitch levelled with the walk's
 * ({@link #levelWithWalk}).
 */
final class CircleAttitude {
    private CircleAttitude() {}

    /** Most re-runs of the calibration circle's centripetal correction. */
    static final int MAX_TURN_PASSES = 8;
    /** The circle's ring has stopped moving when its centre moves less than this between passes, uT. */
    static final double TURN_CONVERGED_UT = 0.005;

    /**
     * Makes the centripetal correction of the tilt compensation self-consistent (TiltCompensation says why):
     * the turn rates are read off the corrected field through the calibration circle's own ring (centre and
     * shape, {@link CompassCalibrator#ring}), the circle is compensated again with them, and so on until the
     * ring stops moving, on the circle's own bouts; then the whole session once, its turn rates read through that
     * ring (a day's session costs about what it did: the one full pass there always was); the circle's extrema off
     * that ring are marked in {@code strays}. Returns false, having compensated nothing, when there is no circle to do
     * it with.
     */
    static boolean selfConsistentTurns(
            List<Extremum> ext,
            double maxGap,
            double rate,
            double weinbergK,
            boolean[] lost,
            TimeSpan span,
            double[] hx,
            double[] hy,
            double[] hz,
            boolean[] strays) {
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        if (!span.exists() || n == 0) {
            return false;
        }
        // the circle's bouts: from its first extremum back, and its last forward, to a pause
        int first = -1;
        for (int k = 0; k < n && first < 0; k += CHUNK) {
            first = firstIn(cols, rate, span, k, Math.min(n, k + CHUNK));
        }
        int last = -1;
        for (int k = n; k > 0 && last < 0; k -= CHUNK) {
            last = lastIn(cols, rate, span, Math.max(0, k - CHUNK), k);
        }
        if (first < 0 || last - first < CompassCalibrator.MIN_SAMPLES) {
            return false;
        }
        int a = first;
        while (a > 0 && cols.tick(a) - cols.tick(a - 1) <= maxGap) {
            a--;
        }
        int b = last;
        while (b < n - 1 && cols.tick(b + 1) - cols.tick(b) <= maxGap) {
            b++;
        }
        List<Extremum> bout = ext.subList(a, b + 1);
        int m = bout.size();
        boolean[] lostIn = Arrays.copyOfRange(lost, a, b + 1);
        double[] bx = new double[m];
        double[] by = new double[m];
        double[] bz = new double[m];
        Bout bo = new Bout(bout, maxGap, rate, weinbergK, lostIn, bx, by, bz);
        bo.compensate(null); // raw turn rates
        double[] psi = new double[m];
        int from = first - a;
        int to = last - a + 1;
        int at = reversal(bout, maxGap, lostIn, bx, by, from, to);
        CompassCalibration ring = at < 0 ? null : eachWay(bo, from, at, to, psi);
        if (ring == null) {
            ring = oneWay(bo, from, to, psi);
        }
        if (ring == null) {
            return false;
        }
        {
            // the whole session with the ring's headings (a corner or U-turn of the walk gets its turn rate right
            // too), the circle's own from its converged field: the one full pass there is, as without a circle
            double[] all = new double[n];
            Arrays.fill(all, Double.NaN);
            System.arraycopy(psi, 0, all, a, m);
            TiltCompensation.compensate(ext, maxGap, rate, weinbergK, lost, ring, all, hx, hy, hz);
        }
        markStrays(ring, first, last, hx, hy, strays);
        return true;
    }

    /**
     * Marks the circle's extrema {@code first..last} whose field lies more than {@link CompassCalibrator#OFF_RING} off
     * its ring (a share of the radius): a line corrupted on a magnetometer channel, or steel passed close by. Whatever
     * window holds one is no reading of the circle's field.
     */
    private static void markStrays(
            CompassCalibration ring, int first, int last, double[] hx, double[] hy, boolean[] strays) {
        boolean[] off = offRing(ring, Arrays.copyOfRange(hx, first, last + 1), Arrays.copyOfRange(hy, first, last + 1));
        System.arraycopy(off, 0, strays, first, off.length);
    }

    /** Which of the points (hx, hy) are strays ({@link CompassCalibrator#stray}) off ring c, its median radius. */
    private static boolean[] offRing(CompassCalibration c, double[] hx, double[] hy) {
        int n = hx.length;
        double[] r = new double[n];
        for (int k = 0; k < n; k++) {
            r[k] = Math.hypot(c.x(hx[k], hy[k]), c.y(hx[k], hy[k]));
        }
        double radius = Medians.ofCopy(r, n);
        boolean[] off = new boolean[n];
        for (int k = 0; k < n; k++) {
            off[k] = CompassCalibrator.stray(Math.abs(r[k] / radius - 1));
        }
        return off;
    }

    /** Sets to NaN the stride means ({@link TiltCompensation#strideMeans}: two extrema each side) that hold a stray. */
    static void dropStrays(boolean[] strays, double[]... strideMeans) {
        for (int k = 0; k < strays.length; k++) {
            if (strays[k]) {
                for (int i = Math.max(0, k - 2); i <= Math.min(strays.length - 1, k + 2); i++) {
                    for (double[] s : strideMeans) {
                        s[i] = Double.NaN;
                    }
                }
            }
        }
    }

    /** The circle's walking bout and its field, compensated in place ({@link TiltCompensation}). */
    private record Bout(
            List<Extremum> ext,
            double maxGap,
            double rate,
            double weinbergK,
            boolean[] lost,
            double[] hx,
            double[] hy,
            double[] hz) {
        /** With the turn rates from the headings {@code psi} (null: the raw field's). */
        void compensate(double[] psi) {
            TiltCompensation.compensate(ext, maxGap, rate, weinbergK, lost, psi, hx, hy, hz);
        }
    }

    /** The one-way loop: the turn rates read through one ring through all the circle's extrema; null if none fits. */
    private static CompassCalibration oneWay(Bout b, int from, int to, double[] psi) {
        CompassCalibration ring = null;
        for (int pass = 0; pass < MAX_TURN_PASSES; pass++) {
            CompassCalibration next = CompassCalibrator.ring(b.hx(), b.hy(), from, to);
            if (next == null) {
                break;
            }
            boolean converged = ring != null && CompassCalibrator.centreDistance(ring, next) < TURN_CONVERGED_UT;
            ring = next;
            if (converged) {
                break;
            }
            headings(ring, b.hx(), b.hy(), psi);
            b.compensate(psi);
        }
        return ring;
    }

    /**
     * The loop for a circle walked once each way, reversing at {@code at}: each direction's turn rates read through
     * its own ring (one shape, a centre each, {@link CompassCalibrator#ringsEachWay}). One ring through both lies
     * between them, by the lean and the centripetal error that flip with the turn, so its headings swing once a turn
     * and so would the turn rates. Returns the ring of the two centres' mean (for the rest of the session's turn
     * rates), or null, having left the bout's field as it is, when no pair of rings fits.
     */
    private static CompassCalibration eachWay(Bout b, int from, int at, int to, double[] psi) {
        CompassCalibration[] rings = null;
        for (int pass = 0; pass < MAX_TURN_PASSES; pass++) {
            CompassCalibration[] next = CompassCalibrator.ringsEachWay(b.hx(), b.hy(), from, at, to);
            if (next == null) {
                break;
            }
            boolean converged = rings != null
                    && Math.max(
                                    CompassCalibrator.centreDistance(rings[0], next[0]),
                                    CompassCalibrator.centreDistance(rings[1], next[1]))
                            < TURN_CONVERGED_UT;
            rings = next;
            if (converged) {
                break;
            }
            headings(rings[0], b.hx(), b.hy(), psi);
            double[] back = new double[psi.length];
            headings(rings[1], b.hx(), b.hy(), back);
            // the second direction's headings made continuous with the first's at the reversal: turn rates are
            // differences, and a window across the reversal must not see the step between the two rings
            double shift = Angles.shortestArc(back[at], psi[at]);
            for (int k = at; k < psi.length; k++) {
                psi[k] = back[k] + shift;
            }
            b.compensate(psi);
        }
        return rings == null ? null : rings[2];
    }

    /**
     * Where the circle's extrema {@code from..to-1} reverse their turn, or -1 when they were walked one way: the step
     * in the stride means' apparent roll ({@link BothWaysCircle#reversal}) when the turns on either side, read through
     * one ring, go at least {@link BothWaysCircle#MIN_TURN_EACH_WAY} each in opposite directions and the clockwise one
     * reads the lower roll (its centripetal acceleration points right, the accelerometer reads gravity less it).
     */
    static int reversal(
            List<Extremum> bout, double maxGap, boolean[] lostIn, double[] bx, double[] by, int from, int to) {
        int m = bout.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(bout);
        double[] ay = new double[m];
        double[] az = new double[m];
        for (int k = 0; k < m; k++) {
            ay[k] = cols.ay(k);
            az[k] = cols.az(k);
        }
        double[] say = TiltCompensation.strideMeans(bout, maxGap, lostIn, ay);
        double[] saz = TiltCompensation.strideMeans(bout, maxGap, lostIn, az);
        double[] roll = new double[m];
        for (int k = 0; k < m; k++) {
            roll[k] = Math.atan2(say[k], saz[k]);
        }
        double[] r = BothWaysCircle.reversal(roll, from, to, CircleRefit.MIN_POINTS);
        int at = r == null ? -1 : (int) r[0];
        CompassCalibration[] rings = at < 0 ? null : CompassCalibrator.ringsEachWay(bx, by, from, at, to);
        if (rings == null) {
            return -1;
        }
        double before = turn(rings[0], bx, by, from, at);
        double after = turn(rings[1], bx, by, at, to);
        boolean opposite = Math.signum(before) == -Math.signum(after);
        boolean clockwiseLower = (before > 0) == (r[1] < r[2]);
        double least = BothWaysCircle.MIN_TURN_EACH_WAY;
        return opposite && clockwiseLower && Math.abs(before) >= least && Math.abs(after) >= least ? at : -1;
    }

    /** The unwrapped turn of the points {@code from..to-1} seen through {@code c}, radians. */
    private static double turn(CompassCalibration c, double[] hx, double[] hy, int from, int to) {
        double turn = 0;
        for (int k = from + 1; k < to; k++) {
            turn += Angles.shortestArc(
                    Math.atan2(c.y(hx[k - 1], hy[k - 1]), c.x(hx[k - 1], hy[k - 1])),
                    Math.atan2(c.y(hx[k], hy[k]), c.x(hx[k], hy[k])));
        }
        return turn;
    }

    /**
     * The headings of (hx, hy) through {@code c}; a stray's (more than {@link CompassCalibrator#OFF_RING} off the ring)
     * interpolated between its neighbours': a turn rate is read over two extrema each side, and one corrupted line
     * would otherwise put a turn of up to half a circle into four of its neighbours' centripetal corrections.
     */
    private static void headings(CompassCalibration c, double[] hx, double[] hy, double[] psi) {
        boolean[] off = offRing(c, hx, hy);
        int before = -1;
        for (int k = 0; k < psi.length; k++) {
            psi[k] = Math.atan2(c.y(hx[k], hy[k]), c.x(hx[k], hy[k]));
            if (!off[k]) {
                if (before >= 0 && k - before > 1) {
                    double arc = Angles.shortestArc(psi[before], psi[k]);
                    for (int i = before + 1; i < k; i++) {
                        psi[i] = psi[before] + arc * (i - before) / (k - before);
                    }
                }
                before = k;
            }
        }
    }
    /**
     * Takes the body's iron turned by the trunk's lean out of the calibration circle's Hy ({@link LeanIron}), with the
     * site's inclination; the walk's attitude is the rest of the session's. Returns what it took.
     */
    static LeanIron.Shift unlean(
            List<Extremum> ext,
            double maxGap,
            boolean[] lost,
            double rate,
            TimeSpan span,
            double inclinationDeg,
            double[] hx,
            double[] hy,
            double[] hz,
            boolean[] strays) {
        if (!span.exists()) {
            return LeanIron.Shift.none("no calibration circle for the inclination");
        }
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        boolean[] in = new boolean[n];
        double[] roll = new double[n];
        for (int k = 0; k < n; k++) {
            in[k] = span.contains(cols.tick(k) / rate);
            roll[k] = LeanIron.roll(cols.mx(k), cols.my(k), cols.mz(k), hx[k], hy[k], hz[k]);
        }
        double[] sx = TiltCompensation.strideMeans(ext, maxGap, lost, hx);
        double[] sy = TiltCompensation.strideMeans(ext, maxGap, lost, hy);
        dropStrays(strays, sx, sy);
        return LeanIron.apply(inclinationDeg, roll, in, sx, sy, hx, hz, hy);
    }

    /**
     * Levels the calibration circle's extrema with the walk's attitude: the pitch {@link CircleRefit#pitch} finds
     * between them is taken out of the circle's (Hx, Hz) ({@link CircleRefit#apply}), so one calibration serves both
     * the circle's own steps and the walk. Returns that pitch (zero when there is no circle or nothing to compare).
     */
    static CircleRefit.Pitch levelWithWalk(
            List<Extremum> ext,
            double rate,
            double maxGap,
            TimeSpan span,
            double[] hx,
            double[] hy,
            double[] hz,
            double[] sx,
            double[] sy,
            double[] sz,
            boolean[] strays) {
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        if (!span.exists()) {
            return CircleRefit.Pitch.none(0, "no calibration circle");
        }
        boolean[] in = new boolean[n];
        int nc = 0;
        for (int k = 0; k < n; k += CHUNK) {
            nc += inside(cols, rate, span, in, strays, k, Math.min(n, k + CHUNK));
        }
        double[][] c = new double[5][nc];
        double[][] src = {sx, sy, hx, hy, hz};
        for (int k = 0, i = 0; k < n; k += CHUNK) {
            i = pick(in, strays, src, c, i, k, Math.min(n, k + CHUNK));
        }
        int[] tick = new int[n];
        for (int k = 0; k < n; k += CHUNK) {
            ticks(cols, tick, k, Math.min(n, k + CHUNK));
        }
        CircleRefit.Pitch p = CircleRefit.pitch(c[0], c[1], c[2], c[3], c[4], nc, sx, sy, sz, in, tick, maxGap, n);
        CircleRefit.apply(p.radians(), hx, hz, in);
        return p;
    }

    /**
     * Extrema a method below takes at a time: compiled by invocation, where one loop over a day's 270,000 extrema ran
     * interpreted until its OSR compile.
     */
    private static final int CHUNK = 64;

    /** Extrema from..to-1's ticks into {@code tick}. */
    private static void ticks(ExtremumColumns cols, int[] tick, int from, int to) {
        for (int k = from; k < to; k++) {
            tick[k] = cols.tick(k);
        }
    }

    /** The first of extrema from..to-1 inside the span; -1 if none. */
    private static int firstIn(ExtremumColumns cols, double rate, TimeSpan span, int from, int to) {
        for (int k = from; k < to; k++) {
            if (span.contains(cols.tick(k) / rate)) {
                return k;
            }
        }
        return -1;
    }

    /** The last of extrema from..to-1 inside the span; -1 if none. */
    private static int lastIn(ExtremumColumns cols, double rate, TimeSpan span, int from, int to) {
        for (int k = to - 1; k >= from; k--) {
            if (span.contains(cols.tick(k) / rate)) {
                return k;
            }
        }
        return -1;
    }

    /** Extrema from..to-1 inside the span marked in {@code in}; how many of them are no strays. */
    private static int inside(
            ExtremumColumns cols, double rate, TimeSpan span, boolean[] in, boolean[] strays, int from, int to) {
        int nc = 0;
        for (int k = from; k < to; k++) {
            in[k] = span.contains(cols.tick(k) / rate);
            nc += in[k] && !strays[k] ? 1 : 0;
        }
        return nc;
    }

    /** Extrema from..to-1 inside the span and no strays: their values of each {@code src} array into {@code dst}'s. */
    private static int pick(boolean[] in, boolean[] strays, double[][] src, double[][] dst, int i, int from, int to) {
        for (int k = from; k < to; k++) {
            if (in[k] && !strays[k]) {
                for (int c = 0; c < src.length; c++) {
                    dst[c][i] = src[c][k];
                }
                i++;
            }
        }
        return i;
    }
}
