package org.netconsole.core.heading;

import java.util.List;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.ExtremumColumns;
import org.netconsole.core.step.Weinberg;

/**
 * Tilt compensation of ALGORITHM.md section 4, with gravity taken over a stride instead of the
 * extremum's own 8-sample mean, and with the turn's centripetal acceleration taken out.
 *
 * <p>At an extremum of the vertical acceleration the body also accelerates forwards and sideways
 * by 1-2 m/s^2; inside an 8-sample mean that tilts w by several degrees, and with a magnetic
 * inclination near 60 degrees each degree of tilt costs about two of heading (paper eq. 4). The
 * walking accelerations are periodic at the step frequency and, sideways, at the stride (two-step)
 * frequency; consecutive extrema are half a step apart, so the weighted mean of the five accepted
 * extrema centred on this one, weights (1/2, 1, 1, 1, 1/2)/4, spans exactly one stride and cancels
 * both fundamentals.
 *
 * <p>What a stride mean cannot cancel is the steady centripetal acceleration of a turn, v*omega
 * towards the centre: the accelerometer then reads gravity tilted inwards by atan(v*omega/g), about
 * 5 degrees on a 1.5 m calibration circle, and that error looks like a hard-iron offset to the
 * calibration. So a first pass estimates the turn rate omega from the headings of the neighbouring
 * extrema and the speed v from the step lengths (Weinberg at the typical {@link Weinberg#DEFAULT_K}: 4% off in K is
 * 4% of the correction, on a tight fast circle 0.3 deg of tilt), and a second pass removes v*omega along the
 * horizontal right axis before compensating.
 *
 * <p>The headings that give omega must not carry the error being corrected: uncalibrated, or read from
 * a field still tilted by the turn, they are off by up to c/R once per turn (c the offset of the ring,
 * hard iron plus 5-7 uT of centripetal tilt on a tight fast circle, R its radius: 30-40%), so the
 * correction is wrong by as much once per turn and the calibration circle's ring comes out stretched
 * 5-10% across. {@link #compensate(List, double, double, double, boolean[], double[], double[], double[], double[])}
 * therefore takes the headings for the turn rates from the caller, who reads them off the corrected
 * field through the circle's own ring and repeats until the ring stops moving
 * ({@code DeadReckoning.prepare}).
 *
 * <p>Starting and stopping are not steady either: a walker gets from standing to walking speed
 * (about 1.3 m/s) within the first two steps and back within the last two, a forward acceleration
 * of about 1 m/s^2 that no window inside those steps can cancel (6 degrees of pitch, up to 12 of
 * heading; measured on the simulator, the first step of a bout was 15-20 degrees off). The body's
 * attitude hardly changes in two steps, so the extrema whose stride means reach into the
 * {@link #EDGE_EXTREMA} at each end of a bout take the gravity of the nearest stride mean clear of
 * them; bouts too short to have one keep their own. Closing steps after a turn take the roll of the walk before it
 * ({@link EdgeRoll}): the stride mean they borrow leans into the turn, they do not.
 *
 * <p>On a straight the trunk's mean attitude hardly changes for seconds, but one stride mean also holds what is left of
 * that stride's walking accelerations: steps differ in length, push-off and sway (and left from right), and 0.1
 * m/s^2 left over tilts gravity by 0.6 deg. Where the headings, read through a ring, stay within
 * {@link #STEADY_TURN_RAD} for three strides, the corrected stride means are averaged once more over two strides
 * ({@link #STEADY_HALF}): the per-step heading scatter of a straight falls by a fifth on both generators (docs/ACCURACY.md
 * "Branch head14").
 *
 * <p>An extremum whose accelerometer reads beyond the DMC-SX's range on any axis
 * ({@link Extremum#accelerationPlausible()}, the rule of {@link org.netconsole.core.msg.SensorRange}) is not a
 * reading: an 8-sample mean of clipped samples cannot leave the range, so such a line was corrupted (a byte
 * flipped in a NetMote's EEPROM and re-framed with a good CRC). The reconstruction never hands over one whose
 * az is the bad channel (step detection takes that line as lost); for ax or ay, in the stride means, where it
 * would tilt the gravity of its neighbours by tens of degrees, its acceleration is replaced by the mean of the
 * extrema one stride (four extrema) before and after it, which are at the same phase of the gait (forward and
 * lateral walking accelerations alike), else one step (two extrema) away, else it is left out; it gets no
 * centripetal correction.
 */
public final class TiltCompensation {
    /**
     * Extrema at each end of a bout (two steps) whose own stride means hold the speeding up or slowing
     * down of starting and stopping.
     */
    public static final int EDGE_EXTREMA = 4;

    private TiltCompensation() {}

    /** {@link #compensate(List, double, double, boolean[], double[], double[], double[])} with no line lost. */
    public static void compensate(
            List<Extremum> ext, double maxGapTicks, double sampleRateHz, double[] hx, double[] hy, double[] hz) {
        compensate(ext, maxGapTicks, sampleRateHz, new boolean[ext.size()], hx, hy, hz);
    }

    /**
     * Tilt-compensated horizontal field (Hx, Hy) and vertical field Hz in microtesla for the extrema of consecutive steps
     * (index 2i a step's maximum, 2i+1 its minimum), in time order. {@code maxGapTicks}: extrema
     * further apart than this belong to different walking bouts; no window spans two bouts.
     * {@code lostBefore[k]}: lines were lost between extremum k-1 and k, so a gap there is the radio's,
     * not a stop (the walker did not start or stop there).
     */
    public static void compensate(
            List<Extremum> ext,
            double maxGapTicks,
            double sampleRateHz,
            boolean[] lostBefore,
            double[] hx,
            double[] hy,
            double[] hz) {
        compensate(ext, maxGapTicks, sampleRateHz, Weinberg.DEFAULT_K, lostBefore, null, hx, hy, hz);
    }

    /**
     * As {@link #compensate(List, double, double, boolean[], double[], double[], double[])}, with the step lengths
     * that size the centripetal correction from Weinberg {@code weinbergK}, and its turn rates taken from {@code psi}
     * (radians, per extremum: headings read off a field the correction has already been applied to, through a
     * calibration that centres its ring); null: from a first pass of uncalibrated headings, tilted by the very
     * turn being corrected.
     */
    public static void compensate(
            List<Extremum> ext,
            double maxGapTicks,
            double sampleRateHz,
            double weinbergK,
            boolean[] lostBefore,
            double[] psi,
            double[] hx,
            double[] hy,
            double[] hz) {
        compensate(ext, maxGapTicks, sampleRateHz, weinbergK, lostBefore, null, psi, hx, hy, hz);
    }

    /**
     * As {@link #compensate(List, double, double, double, boolean[], double[], double[], double[], double[])} with the
     * first pass's headings read through {@code turnCal} (a ring that centres them: the calibration circle's) and
     * replaced by {@code psi} wherever that is given and not NaN (the circle's own, converged); with
     * {@code turnCal} null, {@code psi} (if given) stands for all and there is no first pass.
     */
    public static void compensate(
            List<Extremum> ext,
            double maxGapTicks,
            double sampleRateHz,
            double weinbergK,
            boolean[] lostBefore,
            CompassCalibration turnCal,
            double[] psiGiven,
            double[] hx,
            double[] hy,
            double[] hz) {
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext); // read in place: a day's walk has 700,000
        double[] psi = turnCal == null ? psiGiven : null;
        boolean ringHeadings = turnCal != null;
        double[] gx = new double[n];
        double[] gy = new double[n];
        double[] gz = new double[n];
        int[] boutStart = new int[n];
        int[] boutEnd = new int[n];
        // the day-long loops: the light ones as methods over CHUNK extrema a call, the heavy bodies as methods called
        // once an extremum, all compiled by invocation instead of interpreted until the loop's OSR compile after
        // ~60,000 of a day's 260,000 extrema; the extrema in the same order as one loop
        int start = 0;
        for (int k = 0; k < n; k += CHUNK) {
            start = boutStarts(cols, maxGapTicks, boutStart, start, k, Math.min(n, k + CHUNK));
        }
        int end = n - 1;
        for (int k = n - 1; k >= 0; k -= CHUNK) {
            end = boutEnds(cols, maxGapTicks, boutEnd, end, n, k, Math.max(-1, k - CHUNK));
        }
        boolean[] ok = new boolean[n];
        for (int k = 0; k < n; k += CHUNK) {
            plausible(cols, ok, k, Math.min(n, k + CHUNK));
        }
        // the accelerations read in place; a copy only where one was corrupted and is replaced
        double[][] acc = allTrue(ok) ? null : repairedAccelerations(ext, ok, boutStart, boutEnd);
        for (int k = 0; k < n; k++) {
            strideMean(cols, acc, k, boutStart[k], boutEnd[k], gx, gy, gz);
        }
        Bouts bouts = new Bouts(lostBefore, boutStart, boutEnd, n);
        Axes g = new Axes(gx, gy, gz);
        Axes h = new Axes(hx, hy, hz);
        if (psi == null) {
            // first pass, for the turn rates: the stride means, steady at the bout edges
            psi = new double[n];
            CompassCalibration c = turnCal == null ? CompassCalibration.NONE : turnCal;
            for (int j = 0; j < n; j++) {
                firstPassAt(cols, bouts, g, h, psiGiven, psi, c, j);
            }
        }
        // second pass: each stride mean without its own centripetal part, then the edges' from the steady ones
        for (int k = 0; k < n; k++) {
            centripetalAt(cols, sampleRateHz, weinbergK, bouts, ok, psi, g, k);
        }
        // third pass: where the walk goes straight, the stride means averaged over two more strides; only with
        // headings read through a ring (the raw field's are no headings: hard iron stronger than the horizontal field
        // holds them within a few degrees while the walker goes round a circle), and not on the calibration circle's
        // bout (its given headings), whose ring is being solved for
        Axes steady = g;
        if (ringHeadings) {
            steady = new Axes(gx.clone(), gy.clone(), gz.clone());
            for (int k = 0; k < n; k++) {
                steadyAt(bouts, psi, psiGiven, g, steady, k);
            }
        }
        double[] edgePsi = ringHeadings ? psi : null;
        for (int k = 0; k < n; k++) {
            projectAt(cols, bouts, steady, edgePsi, h, k);
        }
    }

    /**
     * Half-width, in stride means, of the second window over them on a straight: nine stride means (two strides,
     * weights (1/2, 1, ..., 1, 1/2)/8), thirteen extrema in all.
     */
    static final int STEADY_HALF = 4;

    /**
     * A stretch counts as straight when each of its extrema reads a heading under this from the first of the same
     * phase of the stride (three strides, about 3 s, in all): at 1.3 m/s that is under 0.4 deg of lean into a bend.
     */
    static final double STEADY_TURN_RAD = Math.toRadians(10);

    /**
     * Extremum k's gravity averaged over the stride means of {@link #STEADY_HALF} extrema either side (written into
     * sx, sy, sz; gx, gy, gz, the centripetally corrected stride means, are only read) where the walk goes straight,
     * lost no line and stays clear of its bout's {@link #EDGE_EXTREMA}; else its own stride mean.
     *
     * <p>Why: on a straight the trunk's mean attitude changes slowly (postural sway, a few tenths of a degree over
     * seconds), but one stride mean also holds that stride's own walking accelerations at its five extrema. They
     * cancel for a perfectly periodic gait only; real steps differ in length, push-off and sway from one to the
     * next, and left from right, and 0.1 m/s^2 left over tilts gravity by 0.6 deg, over a degree of heading at 65
     * deg inclination. A mean over three strides has a smaller share of that scatter and the same attitude. Not in
     * a turn, where the lean follows the turn rate from stride to stride, nor at a stop or a start.
     */
    private static void steadyAt(Bouts bouts, double[] psi, double[] psiGiven, Axes g, Axes s, int k) {
        int[] boutStart = bouts.start();
        int[] boutEnd = bouts.end();
        boolean[] lostBefore = bouts.lostBefore();
        double[] gx = g.x();
        double[] gy = g.y();
        double[] gz = g.z();
        int reach = STEADY_HALF + 2; // each stride mean spans two extrema either side of its own
        if (k - reach < boutStart[k] + EDGE_EXTREMA || k + reach > boutEnd[k] - EDGE_EXTREMA) {
            return;
        }
        for (int i = k - reach + 1; i <= k + reach; i++) {
            if (lostBefore[i] || (psiGiven != null && !Double.isNaN(psiGiven[i]))) {
                return;
            }
        }
        // every extremum against the first of its phase of the stride (the pelvis's own yaw swing cancels), so that
        // a turn and its way back (a circle walked once each way) is no straight; NaN (no heading) counts as turning
        for (int i = k - reach + 4; i <= k + reach; i++) {
            if (!(Math.abs(Angles.shortestArc(psi[k - reach + (i - k + reach) % 4], psi[i])) <= STEADY_TURN_RAD)) {
                return;
            }
        }
        double x = 0;
        double y = 0;
        double z = 0;
        for (int i = k - STEADY_HALF; i <= k + STEADY_HALF; i++) {
            double w = (i == k - STEADY_HALF || i == k + STEADY_HALF) ? 0.5 : 1.0;
            x += w * gx[i];
            y += w * gy[i];
            z += w * gz[i];
        }
        s.x()[k] = x / (2 * STEADY_HALF);
        s.y()[k] = y / (2 * STEADY_HALF);
        s.z()[k] = z / (2 * STEADY_HALF);
    }

    /** Extrema a light pass's method takes at a time. */
    private static final int CHUNK = 64;

    /** Extrema from..to-1: the first extremum of their bout, {@code start} that of the one before; the last's. */
    private static int boutStarts(
            ExtremumColumns cols, double maxGapTicks, int[] boutStart, int start, int from, int to) {
        for (int k = from; k < to; k++) {
            if (k > 0 && cols.tick(k) - cols.tick(k - 1) > maxGapTicks) {
                start = k;
            }
            boutStart[k] = start;
        }
        return start;
    }

    /** Extrema from down to to+1: the last extremum of their bout, {@code end} that of the one after; the last's. */
    private static int boutEnds(
            ExtremumColumns cols, double maxGapTicks, int[] boutEnd, int end, int n, int from, int to) {
        for (int k = from; k > to; k--) {
            if (k < n - 1 && cols.tick(k + 1) - cols.tick(k) > maxGapTicks) {
                end = k;
            }
            boutEnd[k] = end;
        }
        return end;
    }

    private static void plausible(ExtremumColumns cols, boolean[] ok, int from, int to) {
        for (int k = from; k < to; k++) {
            ok[k] = cols.accelerationPlausible(k);
        }
    }

    /** Extremum j's field on its steady stride mean, and its heading for the turn rates. */
    private static void firstPassAt(
            ExtremumColumns cols,
            Bouts bouts,
            Axes g,
            Axes h,
            double[] psiGiven,
            double[] psi,
            CompassCalibration c,
            int j) {
        projectAt(cols, bouts, g, null, h, j);
        double hx = h.x()[j];
        double hy = h.y()[j];
        psi[j] = psiGiven != null && !Double.isNaN(psiGiven[j]) ? psiGiven[j] : Math.atan2(c.y(hx, hy), c.x(hx, hy));
    }

    /** Extremum k's stride mean without its own centripetal part (in place). */
    private static void centripetalAt(
            ExtremumColumns cols,
            double sampleRateHz,
            double weinbergK,
            Bouts bouts,
            boolean[] ok,
            double[] psi,
            Axes g,
            int k) {
        int n = bouts.n();
        int[] boutStart = bouts.start();
        int[] boutEnd = bouts.end();
        double[] gx = g.x();
        double[] gy = g.y();
        double[] gz = g.z();
        int a = Math.max(boutStart[k], k - 2);
        int b = Math.min(boutEnd[k], k + 2);
        if (b - a < 2 || !ok[k & ~1] || !ok[Math.min(n - 1, k | 1)]) {
            return; // no turn rate from fewer than three extrema; no step length from a corrupted az
        }
        double turn = 0;
        for (int i = a; i < b; i++) {
            turn += Angles.shortestArc(psi[i], psi[i + 1]);
        }
        double dt = (cols.tick(b) - cols.tick(a)) / sampleRateHz;
        double omega = turn / dt; // rad/s, clockwise positive
        double stepLength = Weinberg.length(weinbergK, cols.az(k & ~1), cols.az(Math.min(n - 1, k | 1)));
        double v = stepLength / (2 * dt / (b - a)); // b - a half steps in dt
        double ac = v * omega;
        // reading = gravity - acceleration; the centripetal part points right when turning clockwise, along the
        // horizontal right axis w x (X projected on the horizontal plane). That axis is taken from the corrected
        // vertical, so once more from the first correction: from the reading itself it is tilted by the very
        // turn (0.15 deg of tilt left at 1.7 m/s^2, 0.5% of the ring's radius). Corrected in place: only k's own
        // stride mean is read here
        double cx = gx[k];
        double cy = gy[k];
        double cz = gz[k];
        boolean done = false;
        for (int pass = 0; pass < 2; pass++) {
            double norm = Math.sqrt(cx * cx + cy * cy + cz * cz);
            double wx = cx / norm;
            double wy = cy / norm;
            double wz = cz / norm;
            double fx = 1 - wx * wx;
            double fy = -wx * wy;
            double fz = -wx * wz;
            double rx = wy * fz - wz * fy;
            double ry = wz * fx - wx * fz;
            double rz = wx * fy - wy * fx;
            double rn = Math.sqrt(rx * rx + ry * ry + rz * rz);
            if (rn < 1e-9) {
                break; // X axis vertical: no forward direction
            }
            cx = gx[k] + ac * rx / rn;
            cy = gy[k] + ac * ry / rn;
            cz = gz[k] + ac * rz / rn;
            done = true;
        }
        if (done) {
            gx[k] = cx;
            gy[k] = cy;
            gz[k] = cz;
        }
    }

    /**
     * Extremum k's field on its steady stride mean; with headings through a ring ({@code psi}, null: none) a closing
     * step upright where that stride mean leans into a turn ({@link EdgeRoll}).
     */
    private static void projectAt(ExtremumColumns cols, Bouts bouts, Axes g, double[] psi, Axes h, int k) {
        int s = steadySource(k, bouts.lostBefore(), bouts.start(), bouts.end(), bouts.n());
        int r = psi == null ? -1 : EdgeRoll.uprightSource(psi, bouts.start()[k], bouts.end()[k], k, s);
        if (r < 0) {
            project(cols, k, g.x()[s], g.y()[s], g.z()[s], h.x(), h.y(), h.z());
        } else {
            double[] u = EdgeRoll.compose(g.x(), g.y(), g.z(), s, r);
            project(cols, k, u[0], u[1], u[2], h.x(), h.y(), h.z());
        }
    }

    /** The extrema's bouts: lines lost before each, each one's bout's first and last extremum, how many extrema. */
    private record Bouts(boolean[] lostBefore, int[] start, int[] end, int n) {}

    /** A per-extremum vector as three columns (gravity, or the tilt-compensated field). */
    private record Axes(double[] x, double[] y, double[] z) {}

    /**
     * The stride mean of a per-extremum quantity {@code v} (the tilt-compensated Hx or Hy): the same
     * window as the gravity's, weights (1/2, 1, 1, 1, 1/2)/4 over the five extrema centred on k, which
     * spans one stride; NaN where those five are not one stretch of walking (a bout's first or last two
     * extrema, a pause longer than {@code maxGapTicks} or lines lost inside the window).
     *
     * <p>Why: the gravity a stride mean gives is the stride's mean attitude, but each extremum's
     * magnetometer reading was taken at its own phase of the gait, where the pelvis is rolled (pelvic
     * obliquity, stride frequency) and pitched (step frequency) by a few degrees off that mean. With a
     * vertical field twice the horizontal one, 2 deg of roll moves Hy by about 1.6 uT (8% of the ring's
     * radius) and alternates from one stride's maximum to the next's: the step heading, a mean over a
     * stride, cancels it, but the single extrema of a straight walk lie spread along the sensor's Y (and,
     * maxima against minima, X) axis across the ring. An ellipse fitted to single extrema
     * ({@link CalibrationRefiner}) turns its tangent towards those spreads where the walk dwells, which
     * is a wrong axis ratio: a heading error of two cycles per turn. The same window cancels the spread.
     */
    public static double[] strideMeans(List<Extremum> ext, double maxGapTicks, boolean[] lostBefore, double[] v) {
        return strideMeans(ext, maxGapTicks, lostBefore, v, new double[ext.size()]);
    }

    /**
     * {@link #strideMeans(List, double, boolean[], double[])} written into {@code out} (as long as ext; not
     * {@code v}), which is returned: a day's walk has 700,000 extrema.
     */
    public static double[] strideMeans(
            List<Extremum> ext, double maxGapTicks, boolean[] lostBefore, double[] v, double[] out) {
        int n = ext.size();
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        for (int k = 0; k < n; k += CHUNK) { // CHUNK extrema a call: compiled by invocation, not interpreted until OSR
            strideMeans(cols, maxGapTicks, lostBefore, v, out, n, k, Math.min(n, k + CHUNK));
        }
        return out;
    }

    private static void strideMeans(
            ExtremumColumns cols,
            double maxGapTicks,
            boolean[] lostBefore,
            double[] v,
            double[] out,
            int n,
            int from,
            int to) {
        for (int k = from; k < to; k++) {
            out[k] = Double.NaN;
            if (k < 2 || k + 2 >= n) {
                continue;
            }
            boolean walking = true;
            for (int i = k - 1; i <= k + 2 && walking; i++) {
                walking = !lostBefore[i] && cols.tick(i) - cols.tick(i - 1) <= maxGapTicks;
            }
            if (walking) {
                out[k] = (0.5 * v[k - 2] + v[k - 1] + v[k] + v[k + 1] + 0.5 * v[k + 2]) / 4;
            }
        }
    }

    /**
     * Where extremum k takes its gravity from: the first (last) stride mean clear of the {@link #EDGE_EXTREMA} at
     * its bout's start (end) when its own reaches into them, in bouts long enough to have one; else k itself. A
     * source is never itself replaced, so gravity corrected in place stays right.
     */
    private static int steadySource(int k, boolean[] lostBefore, int[] boutStart, int[] boutEnd, int n) {
        // a bout the radio cut (lines lost across the gap) did not start or stop there
        boolean started = !lostBefore[boutStart[k]];
        boolean stopped = boutEnd[k] == n - 1 || !lostBefore[boutEnd[k] + 1];
        // a stride mean spans two extrema either side
        int first = started ? boutStart[k] + EDGE_EXTREMA + 2 : boutStart[k];
        int last = stopped ? boutEnd[k] - EDGE_EXTREMA - 2 : boutEnd[k];
        if (first > last || (k >= first && k <= last)) {
            return k;
        }
        return k < first ? first : last;
    }

    private static boolean allTrue(boolean[] ok) {
        for (boolean b : ok) {
            if (!b) {
                return false;
            }
        }
        return true;
    }

    /**
     * The extrema's accelerations {ax, ay, az} with each implausible one replaced as the class comment
     * says; NaN where there is nothing to replace it with (the stride means then leave it out).
     */
    private static double[][] repairedAccelerations(List<Extremum> ext, boolean[] ok, int[] boutStart, int[] boutEnd) {
        int n = ext.size();
        double[][] acc = new double[3][n];
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        for (int k = 0; k < n; k++) {
            acc[0][k] = cols.ax(k);
            acc[1][k] = cols.ay(k);
            acc[2][k] = cols.az(k);
        }
        for (int k = 0; k < n; k++) {
            if (ok[k]) {
                continue;
            }
            double[] sum = new double[3];
            int c = 0;
            for (int d = 4; d >= 2 && c == 0; d -= 2) { // one stride away, else one step
                for (int j : new int[] {k - d, k + d}) {
                    if (j >= boutStart[k] && j <= boutEnd[k] && ok[j]) {
                        Extremum e = ext.get(j);
                        sum[0] += e.ax();
                        sum[1] += e.ay();
                        sum[2] += e.az();
                        c++;
                    }
                }
            }
            for (int a = 0; a < 3; a++) {
                acc[a][k] = c == 0 ? Double.NaN : sum[a] / c;
            }
        }
        return acc;
    }

    /** Axis {@code a} (0 x, 1 y, 2 z) of extremum i's acceleration: the repaired copy when there is one. */
    private static double acc(ExtremumColumns cols, double[][] acc, int a, int i) {
        if (acc != null) {
            return acc[a][i];
        }
        return a == 0 ? cols.ax(i) : a == 1 ? cols.ay(i) : cols.az(i);
    }

    private static void strideMean(
            ExtremumColumns cols,
            double[][] acc,
            int k,
            int boutStart,
            int boutEnd,
            double[] gx,
            double[] gy,
            double[] gz) {
        double x = 0;
        double y = 0;
        double z = 0;
        double sum = 0;
        if (k - 2 >= boutStart && k + 2 <= boutEnd) {
            for (int i = k - 2; i <= k + 2; i++) {
                double w = (i == k - 2 || i == k + 2) ? 0.5 : 1.0;
                double ax = acc(cols, acc, 0, i);
                if (!Double.isNaN(ax)) {
                    x += w * ax;
                    y += w * acc(cols, acc, 1, i);
                    z += w * acc(cols, acc, 2, i);
                    sum += w;
                }
            }
        } else {
            // bout edge: four consecutive extrema (one stride) holding k, else whatever the bout has
            int from = Math.max(boutStart, Math.min(k - 1, boutEnd - 3));
            int to = Math.min(boutEnd, from + 3);
            for (int i = from; i <= to; i++) {
                double ax = acc(cols, acc, 0, i);
                if (!Double.isNaN(ax)) {
                    x += ax;
                    y += acc(cols, acc, 1, i);
                    z += acc(cols, acc, 2, i);
                    sum += 1;
                }
            }
        }
        if (sum == 0) { // every extremum around is corrupted: nothing better than straight down
            x = 0;
            y = 0;
            z = 1;
            sum = 1;
        }
        gx[k] = x / sum;
        gy[k] = y / sum;
        gz[k] = z / sum;
    }

    /** ALGORITHM.md section 4 steps 1-2 with gravity (gx, gy, gz). */
    private static void project(
            ExtremumColumns e, int k, double gx, double gy, double gz, double[] hx, double[] hy, double[] hzOut) {
        double norm = Math.sqrt(gx * gx + gy * gy + gz * gz);
        double wx = gx / norm;
        double wy = gy / norm;
        double wz = gz / norm;
        double mx = e.mx(k);
        double my = e.my(k);
        double mz = e.mz(k);
        double hz = wx * mx + wy * my + wz * mz;
        hy[k] = wy * mz - wz * my;
        hx[k] = mx - wx * hz;
        hzOut[k] = hz;
    }
}
