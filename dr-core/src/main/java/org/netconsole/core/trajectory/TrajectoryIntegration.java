package org.netconsole.core.trajectory;

import org.netconsole.core.disturbance.DisturbanceCheck;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.heading.CompassCalibration;

/**
 * Steps 3-6 of the paper's flow over a {@link StepTable}'s slots, received and inferred: step length
 * (Weinberg), heading (calibrated compass, declination and rotation, the disturbance check), positions.
 * Reads the table's arrays in place and writes only into the caller's buffer.
 *
 * <p>A step's heading is the circular mean of its two extremum headings, widened to one whole
 * stride (the previous step's minimum and the next step's maximum too) where the neighbours are
 * received and contiguous: the pelvis turns a few degrees left and right at the stride frequency
 * (towards the leading leg at each heel strike), so single steps point alternately left and right
 * of the direction walked, and four extrema a quarter-stride apart cancel that swing. A step beside a hole of
 * lost steps would point up to 3-5 degrees off, and the steps inferred in the hole next to it with it; so would a
 * bout's first or last step (after or before a stand). With two received steps on its other side, its heading h0
 * and theirs h1, h2 (nearest first) give the swing as the second difference (h0 - 2 h1 + h2) / 4 (a steady turn
 * has none): h0 less that, unless it exceeds {@link LostStepTurns#MAX_SWING} (a corner); with one, the mean of the two steps
 * (half a step's turn behind or ahead).
 *
 * <p>Headings are kept as unit vectors: a circular mean is the direction of the sum of unit vectors, and declination plus rotation is one precomputed
 * rotation, so the only trigonometry per step is the atan2 for the reported degrees.
 */
final class TrajectoryIntegration {
    private TrajectoryIntegration() {}

    /** {@link StepTable#computeInto}. */
    static Trajectory run(StepTable table, TrajectoryParams p, TrajectoryBuffer buf) {
        final int n = table.n;
        final boolean[] interpolated = table.interpolated;
        final double[] timeS = table.timeS;
        final boolean[] onCircle = table.onCircle;
        final DisturbanceCheck.Slots fieldSlots = table.fieldSlots;
        final double headerEast = table.headerEast;
        final double headerNorth = table.headerNorth;
        buf.ensure(n); // the arrays read below are the buffer's after this
        CompassCalibration c = p.calibration();
        double turn = Math.toRadians(p.declinationDeg() + p.rotationDeg());
        final double ct = Math.cos(turn);
        final double st = Math.sin(turn);
        final double k = p.k();
        // each loop is a method over CHUNK slots at a time, its body one more called once a slot: compiled by
        // invocation (the pipeline's warm-up makes most calls) instead of interpreted until the loop's OSR compile
        // after ~60,000 slots; the slots in the same order as one loop
        for (int i = 0; i < n; i += CHUNK) {
            units(table, buf, k, c, i, Math.min(n, i + CHUNK));
        }
        for (int i = 0; i < n; i += CHUNK) {
            means(table, buf, ct, st, i, Math.min(n, i + CHUNK));
        }
        // without a compass calibration the field the sensor sees carries the body's hard iron, a vector turning
        // with the walker: its magnitude and dip change with heading (a 10 m walk and back reads two levels), so
        // there is no heading-free reference to depart from
        if (fieldSlots == null || c.equals(CompassCalibration.NONE)) {
            DisturbanceCheck.clear(n, buf.field);
        } else { // flags disturbed steps, bridges short straight ones (their cos, sin)
            DisturbanceCheck.apply(
                    fieldSlots, buf.lengthM, buf.hMax, buf.hMin, buf.cos, buf.sin, p.bridge(), buf.field, c);
        }
        double e = Double.isNaN(p.startEast()) ? headerEast : p.startEast();
        double no = Double.isNaN(p.startNorth()) ? headerNorth : p.startNorth();
        double[] walked = {e, no, 0}; // east, north and distance so far
        double circleRate = LostStepTurns.circleRate(buf.cos, buf.sin, timeS, onCircle, interpolated);
        for (int i = 0; i < n; i += CHUNK) {
            positions(table, buf, circleRate, walked, i, Math.min(n, i + CHUNK));
        }
        double dist = walked[2];
        return new Trajectory(
                n,
                timeS,
                buf.east,
                buf.north,
                buf.headingDeg,
                buf.lengthM,
                interpolated,
                e,
                no,
                dist,
                buf.field.disturbed(),
                buf.field.bridged());
    }

    /** Slots a method takes at a time: a day's 130,000 slots call it about 2,000 times. */
    private static final int CHUNK = 64;

    private static void units(StepTable table, TrajectoryBuffer buf, double k, CompassCalibration c, int from, int to) {
        for (int i = from; i < to; i++) {
            unitAt(table, buf, k, c, i);
        }
    }

    private static void means(StepTable table, TrajectoryBuffer buf, double ct, double st, int from, int to) {
        for (int i = from; i < to; i++) {
            meanAt(table, buf, ct, st, i);
        }
    }

    /** Slots from..to-1: heading, and position walked on from {@code walked} (east, north, distance; updated). */
    private static void positions(
            StepTable table, TrajectoryBuffer buf, double circleRate, double[] walked, int from, int to) {
        final double[] lengthM = buf.lengthM;
        final double[] cos = buf.cos;
        final double[] sin = buf.sin;
        final double[] east = buf.east;
        final double[] north = buf.north;
        final double[] headingDeg = buf.headingDeg;
        double x = walked[0];
        double y = walked[1];
        double dist = walked[2];
        for (int i = from; i < to; i++) {
            double h = headingAt(table, buf, circleRate, i);
            double len = lengthM[i];
            x += len * sin[i];
            y += len * cos[i];
            east[i] = x;
            north[i] = y;
            dist += len;
            double deg = h * (180 / Math.PI);
            headingDeg[i] = deg < 0 ? deg + 360.0 : deg;
        }
        walked[0] = x;
        walked[1] = y;
        walked[2] = dist;
    }

    /** Slot i's length, and for a received step its extrema's calibrated field and unit vectors. */
    private static void unitAt(StepTable table, TrajectoryBuffer buf, double k, CompassCalibration c, int i) {
        final double xsf = c.xsf();
        final double ysf = c.ysf();
        final double xoff = c.xoff();
        final double yoff = c.yoff();
        final double xy = c.xy();
        final double[] hx = table.hx;
        final double[] hy = table.hy;
        buf.lengthM[i] = k * table.factor[i];
        if (!table.interpolated[i]) {
            int a = 2 * table.receivedStep[i]; // the step's maximum, a + 1 its minimum
            double ax = xsf * hx[a] + xy * hy[a] + xoff;
            double ay = xy * hx[a] + ysf * hy[a] + yoff;
            double bx = xsf * hx[a + 1] + xy * hy[a + 1] + xoff;
            double by = xy * hx[a + 1] + ysf * hy[a + 1] + yoff;
            double ha = Math.sqrt(ax * ax + ay * ay);
            double hb = Math.sqrt(bx * bx + by * by);
            buf.hMax[i] = ha;
            buf.hMin[i] = hb;
            double na = 1 / ha;
            double nb = 1 / hb;
            buf.ux[i] = ax * na; // unit vector of the maximum's azimuth
            buf.uy[i] = ay * na;
            buf.vx[i] = bx * nb; // and of the minimum's
            buf.vy[i] = by * nb;
        }
    }

    /** A received slot i's heading (cos, sin): its steps' mean direction turned by declination and rotation. */
    private static void meanAt(StepTable table, TrajectoryBuffer buf, double ct, double st, int i) {
        if (table.interpolated[i]) {
            return;
        }
        final double[] ux = buf.ux;
        final double[] uy = buf.uy;
        final double[] vx = buf.vx;
        final double[] vy = buf.vy;
        final byte[] side = table.side;
        double mx = ux[i] + vx[i];
        double my = uy[i] + vy[i];
        if (table.stride[i]) { // one whole stride: the previous minimum and the next maximum too
            mx += vx[i - 1] + ux[i + 1];
            my += vy[i - 1] + uy[i + 1];
        } else if (side[i] == 1 || side[i] == -1) { // beside a hole or at a bout's edge: this and the other step
            int j = i + side[i];
            mx += ux[j] + vx[j];
            my += uy[j] + vy[j];
        } else if (side[i] != 0) { // and two steps on that side: the swing taken out, the turn kept
            int d = side[i] / 2;
            double h0 = Angles.fastAtan2(my, mx);
            double h1 = Angles.fastAtan2(uy[i + d] + vy[i + d], ux[i + d] + vx[i + d]);
            double h2 = Angles.fastAtan2(uy[i + 2 * d] + vy[i + 2 * d], ux[i + 2 * d] + vx[i + 2 * d]);
            double swing = (Angles.shortestArc(h1, h0) - Angles.shortestArc(h2, h1)) / 4;
            if (Math.abs(swing)
                    <= LostStepTurns.MAX_SWING) { // more is a turn begun or ended (a corner), not the gait's
                mx = Math.cos(h0 - swing);
                my = Math.sin(h0 - swing);
            }
        }
        double nm = Math.sqrt(mx * mx + my * my);
        if (nm < 1e-9) { // opposite headings: no mean, keep the maximum's
            mx = ux[i];
            my = uy[i];
            nm = 1;
        }
        mx /= nm;
        my /= nm;
        // azimuth = atan2(Hy', Hx') + turn: (cos, sin) of the sum
        buf.cos[i] = mx * ct - my * st;
        buf.sin[i] = my * ct + mx * st;
    }

    /** Slot i's heading, rad; an inferred slot's (cos, sin) set from the received steps around its run. */
    private static double headingAt(StepTable table, TrajectoryBuffer buf, double circleRate, int i) {
        final double[] cos = buf.cos;
        final double[] sin = buf.sin;
        final boolean[] interpolated = table.interpolated;
        double h;
        if (interpolated[i]) {
            final int[] prev = table.prev;
            final int[] next = table.next;
            final boolean[] onCircle = table.onCircle;
            final double[] timeS = table.timeS;
            // a run before the first received step or after the last has one side to go by
            int from = prev[i] >= 0 ? prev[i] : next[i];
            int to = next[i] >= 0 ? next[i] : prev[i];
            double h0 = Angles.fastAtan2(sin[from], cos[from]);
            if (from == to) { // on the calibration circle it kept turning at the circle's rate; elsewhere the one
                // side's heading
                h = h0 + (onCircle[i] && !Double.isNaN(circleRate) ? circleRate * (timeS[i] - timeS[from]) : 0);
            } else {
                h = h0
                        + table.frac[i]
                                * LostStepTurns.continuedArc(
                                        cos, sin, timeS, interpolated, from, to, onCircle[i] ? circleRate : Double.NaN);
            }
            cos[i] = Math.cos(h);
            sin[i] = Math.sin(h);
        } else {
            h = Angles.fastAtan2(sin[i], cos[i]);
        }
        return h;
    }
}
