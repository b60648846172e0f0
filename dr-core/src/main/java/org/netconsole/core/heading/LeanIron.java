package org.netconsole.core.heading;

import java.util.Arrays;
import java.util.Locale;
import org.netconsole.core.stats.Medians;

/**
 * The body's iron turned with the trunk's lean on the calibration circle, taken out of the circle's field with the
 * site's magnetic inclination.
 *
 * <p>The hard and soft iron live in the sensor's frame. Walking a tight circle the trunk leans into the turn by
 * lambda (the walk does not), and the tilt compensation turns the sensor's reading, the Earth's field through the
 * soft iron plus the hard iron, by that lean. To first order the level field's Hy then moves by
 * {@code lambda (Vz - S_yy Fv)}: {@code Vz = S_zz Fv + h_z} is the measured vertical (the circle's Hz), {@code S_yy Fv}
 * the Earth's vertical as the sensor's Y channel reads it. On a one-way circle of constant lean that is a constant
 * sideways offset of the ring, exactly what a sideways hard iron does, so no fit of the circle alone can find it. The
 * ring gives {@code S_yy Bh} (its extent along Y) and the inclination I the ratio {@code Fv / Bh = tan I}: with I
 * known the offset is known. Its sensitivity to I is {@code lambda S_yy Bh / cos^2 I} per radian: at 66 deg, a 5 deg
 * lean and a 20 uT ring, 0.19 uT (half a degree of heading, once per turn) per degree of inclination, so the
 * inclination must be known to a few tenths of a degree (docs/DEAD_RECKONING.md). Left in: soft iron coupling the
 * sensor's Y into X ({@code lambda S_xy Fv} along X; taken out too, it made the independent generator's walks worse)
 * and Y with Z.
 */
public final class LeanIron {
    private LeanIron() {}

    /**
     * What was taken out.
     *
     * @param leanRad       the circle's median roll less the walk's
     * @param verticalUt    the circle's measured vertical Vz (median Hz)
     * @param earthUt       the Earth's vertical in the sensor's Y units, {@code S_yy Fv}
     * @param shiftUt       the circle's median sideways shift
     * @param note          one line for the operator
     */
    public record Shift(double leanRad, double verticalUt, double earthUt, double shiftUt, String note) {
        public static Shift none(String why) {
            return new Shift(0, Double.NaN, Double.NaN, 0, why);
        }
    }

    /**
     * The roll about the sensor's X axis of the gravity that made {@code (hx, hy, hz)} out of the reading
     * {@code (mx, my, mz)} ({@link TiltCompensation}'s projection, inverted: Hx = mx - wx Hz, Hy = wy mz - wz my,
     * Hz = w.m).
     */
    public static double roll(double mx, double my, double mz, double hx, double hy, double hz) {
        double wx = (mx - hx) / hz;
        double p = hz - wx * mx;
        return Math.atan2(my * p + mz * hy, mz * p - my * hy);
    }

    /**
     * Takes the lean-turned iron out of the circle's extrema marked {@code in} (their Hy, in place), each by its own
     * roll against the walk's. {@code roll}: each extremum's gravity roll ({@link #roll}); the walk's attitude is the
     * median roll of the extrema not marked. {@code (sx, sy)}: the stride means of (Hx, Hy), for the circle's ring
     * ({@link TiltCompensation#strideMeans}); {@code (hx, hy, hz)} the single extrema's field. A circle walked once each
     * way ({@link CircleRefit#bothWays}) is left as it is.
     */
    public static Shift apply(
            double inclinationDeg,
            double[] roll,
            boolean[] in,
            double[] sx,
            double[] sy,
            double[] hx,
            double[] hz,
            double[] hy) {
        int n = roll.length;
        double[] cr = new double[n];
        double[] wr = new double[n];
        double[] cx = new double[n];
        double[] cy = new double[n];
        double[] cz = new double[n];
        int[] at = new int[n];
        int nc = 0;
        int nw = 0;
        for (int k = 0; k < n; k++) {
            if (Double.isNaN(roll[k])) {
                continue;
            }
            if (in[k]) {
                if (Double.isNaN(sx[k]) || Double.isNaN(sy[k])) {
                    continue;
                }
                cr[nc] = roll[k];
                cx[nc] = sx[k];
                cy[nc] = sy[k];
                at[nc] = k;
                cz[nc++] = hz[k];
            } else {
                wr[nw++] = roll[k];
            }
        }
        if (nc < CircleRefit.MIN_POINTS || nw == 0) {
            return Shift.none("no walk beside the calibration circle to read the lean against");
        }
        double walkRoll = Medians.ofCopy(wr, nw);
        double firstHalf = Medians.ofCopy(cr, nc / 2) - walkRoll;
        double secondHalf = Medians.ofCopy(Arrays.copyOfRange(cr, nc / 2, nc), nc - nc / 2) - walkRoll;
        // the halves leaning opposite ways: walked both ways, whether or not its two rings were told apart
        if (CircleRefit.bothWays(cx, cy, nc) != null || firstHalf * secondHalf < 0) {
            // each direction's lean turns the iron the other way: the mean of the two centres has none of it
            return Shift.none("calibration circle walked both ways: its lean-turned iron cancels, none taken out");
        }
        EllipseFit.Ring r = CircleRefit.robustConic(Arrays.copyOf(cx, nc), Arrays.copyOf(cy, nc));
        if (r == null) {
            return Shift.none("the calibration circle has no ring for the lean");
        }
        // the ring's half-extent along Y, S_yy Bh: a stride mean of a turning circle's extrema lies inside it by the
        // mean cosine of their headings about the stride's (0.95 at 30 deg a step)
        Sym2 q = r.q();
        CompassCalibration cal = r.calibration("ring");
        double[] shrink = new double[nc];
        for (int i = 0; i < nc; i++) {
            double ux = 0;
            double uy = 0;
            for (int j = at[i] - 2; j <= at[i] + 2; j++) {
                double w = j == at[i] - 2 || j == at[i] + 2 ? 0.125 : 0.25;
                double x = cal.x(hx[j], hy[j]);
                double y = cal.y(hx[j], hy[j]);
                double m = Math.hypot(x, y);
                ux += w * x / m;
                uy += w * y / m;
            }
            shrink[i] = Math.hypot(ux, uy);
        }
        double extentY = Math.sqrt(q.a() / q.det()) / Medians.ofCopy(shrink, nc);
        double vz = Medians.ofCopy(cz, nc);
        // Fv / Bh is the inclination's tangent, its sign the measured vertical's
        double earth = Math.signum(vz) * extentY * Math.tan(Math.toRadians(inclinationDeg));
        double per = vz - earth;
        for (int k = 0; k < n; k++) {
            if (in[k] && !Double.isNaN(roll[k])) {
                hy[k] -= (roll[k] - walkRoll) * per;
            }
        }
        double lean = Medians.ofCopy(cr, nc) - walkRoll;
        return new Shift(
                lean,
                vz,
                earth,
                -lean * per,
                String.format(
                        Locale.ROOT,
                        "calibration circle's lean %+.1f deg turned the body's iron: centre %+.2f uT along Y"
                                + " (inclination %.1f deg)",
                        Math.toDegrees(lean),
                        -lean * per,
                        inclinationDeg));
    }
}
