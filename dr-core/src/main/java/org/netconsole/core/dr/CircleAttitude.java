package org.netconsole.core.dr;

import java.util.Arrays;
import java.util.List;
import org.netconsole.core.heading.CircleRefit;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.heading.TiltCompensation;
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
     * ring (a day's session costs about what it did: the one full pass there always was). Returns false, having
     * compensated nothing, when there is no circle to do it with.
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
            double[] hz) {
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        if (!span.exists() || n == 0) {
            return false;
        }
        // the circle's bouts: from its first extremum back, and its last forward, to a pause
        int first = -1;
        int last = -1;
        for (int k = 0; k < n; k++) {
            double t = cols.tick(k) / rate;
            if (span.contains(t)) {
                first = first < 0 ? k : first;
                last = k;
            }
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
        TiltCompensation.compensate(bout, maxGap, rate, weinbergK, lostIn, null, bx, by, bz); // raw turn rates
        double[] psi = new double[m];
        CompassCalibration ring = null;
        for (int pass = 0; pass < MAX_TURN_PASSES; pass++) {
            CompassCalibration next = CompassCalibrator.ring(bx, by, first - a, last - a + 1);
            if (next == null) {
                break;
            }
            boolean converged = ring != null && CompassCalibrator.centreDistance(ring, next) < TURN_CONVERGED_UT;
            ring = next;
            if (converged) {
                break;
            }
            headings(ring, bx, by, psi);
            TiltCompensation.compensate(bout, maxGap, rate, weinbergK, lostIn, psi, bx, by, bz);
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
        return true;
    }

    private static void headings(CompassCalibration c, double[] hx, double[] hy, double[] psi) {
        for (int k = 0; k < psi.length; k++) {
            psi[k] = Math.atan2(c.y(hx[k], hy[k]), c.x(hx[k], hy[k]));
        }
    }

    /**
     * Levels the calibration circle's extrema with the walk's attitude: the pitch {@link CircleRefit#pitch} finds
     * between them is taken out of the circle's (Hx, Hz) ({@link CircleRefit#apply}), so one calibration serves both
     * the circle's own steps and the walk. Returns that pitch (zero when there is no circle or nothing to compare).
     */
    static CircleRefit.Pitch levelWithWalk(
            List<Extremum> ext,
            double rate,
            TimeSpan span,
            double[] hx,
            double[] hy,
            double[] hz,
            double[] sx,
            double[] sy,
            double[] sz) {
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        if (!span.exists()) {
            return CircleRefit.Pitch.none(0, "no calibration circle");
        }
        boolean[] in = new boolean[n];
        int nc = 0;
        for (int k = 0; k < n; k++) {
            double t = cols.tick(k) / rate;
            in[k] = span.contains(t);
            nc += in[k] ? 1 : 0;
        }
        double[][] c = new double[5][nc];
        for (int k = 0, i = 0; k < n; k++) {
            if (in[k]) {
                c[0][i] = sx[k];
                c[1][i] = sy[k];
                c[2][i] = hx[k];
                c[3][i] = hy[k];
                c[4][i++] = hz[k];
            }
        }
        CircleRefit.Pitch p = CircleRefit.pitch(c[0], c[1], c[2], c[3], c[4], nc, sx, sy, sz, in, n);
        CircleRefit.apply(p.radians(), hx, hz, in);
        return p;
    }
}
