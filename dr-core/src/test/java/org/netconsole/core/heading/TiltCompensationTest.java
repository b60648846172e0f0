package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.step.DetectedSteps;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.testing.SyntheticWalk;

class TiltCompensationTest {
    static final double G = Extremum.G;
    /** Horizontal and vertical (down) field, microtesla: 65 deg inclination. */
    static final double BH = 20;

    static final double BZ = BH * Math.tan(Math.toRadians(65));

    /**
     * A level sensor walking magnetic east (the field's north to its left), straight, steps of 8 ticks;
     * {@code forward[k]} is the forward acceleration (m/s^2) inside extremum k's 8-sample mean.
     */
    static List<Extremum> walkEast(double[] forward) {
        List<Extremum> ext = new ArrayList<>();
        for (int k = 0; k < forward.length; k++) {
            boolean max = k % 2 == 0;
            // reading = gravity - acceleration (sensor x forward, y right, z down)
            ext.add(new Extremum(max, 100 + 8 * k, k, -forward[k], 0, G + (max ? 2 : -2), 0, -BH, BZ));
        }
        return ext;
    }

    static double[] headingsDeg(List<Extremum> ext) {
        int n = ext.size();
        double[] hx = new double[n];
        double[] hy = new double[n];
        double[] hz = new double[n];
        TiltCompensation.compensate(ext, 30, 30, hx, hy, hz);
        double[] h = new double[n];
        for (int k = 0; k < n; k++) {
            h[k] = Math.toDegrees(Math.atan2(hy[k], hx[k]));
        }
        return h;
    }

    /**
     * Straight walking whose steps differ: each extremum's forward acceleration (braking at the maximum, push-off at
     * the minimum, 1 m/s^2) varies by 15 % from step to step, as real steps do. One stride mean keeps about 0.1
     * m/s^2 of it, 0.6 deg of pitch, over a degree of heading at 65 deg inclination on a step walked east; on a
     * straight the gravity is averaged over three strides: RMS 0.53 deg, 0.68 with one stride mean.
     */
    @Test
    void stepToStepScatterOfTheWalkingAccelerationsIsAveragedOnAStraight() {
        java.util.Random rnd = new java.util.Random(12);
        double[] a = new double[240];
        for (int k = 0; k < a.length; k++) {
            a[k] = (k % 2 == 0 ? -1 : 1) * (1 + 0.15 * rnd.nextGaussian());
        }
        List<Extremum> ext = walkEast(a);
        int n = ext.size();
        double[] hx = new double[n];
        double[] hy = new double[n];
        // the turn rates read through a ring, as the session's pass does (the identity: this sensor has no iron)
        TiltCompensation.compensate(
                ext, 30, 30, Weinberg.DEFAULT_K, new boolean[n], CompassCalibration.NONE, null, hx, hy, new double[n]);
        double[] h = new double[n];
        for (int k = 0; k < n; k++) {
            h[k] = Math.toDegrees(Math.atan2(hy[k], hx[k]));
        }
        double sq = 0;
        int rows = 0;
        for (int k = 21; k + 3 < a.length - 20; k += 2) { // a step's heading: previous minimum to next maximum
            double e = 0;
            double c = 0;
            for (int i = k; i <= k + 3; i++) {
                e += Math.sin(Math.toRadians(h[i]));
                c += Math.cos(Math.toRadians(h[i]));
            }
            double err = Math.toDegrees(Math.atan2(e, c)) - 90;
            sq += err * err;
            rows++;
        }
        assertThat(Math.sqrt(sq / rows)).isLessThan(0.6);
    }

    /**
     * A walk that turns keeps each extremum's own stride mean: the trunk's lean follows the turn rate from stride
     * to stride. Three strides of a 45 deg/s turn inside a straight walk: the turning extrema read the same field
     * with and without straight stretches around them.
     */
    @Test
    void aTurningStretchKeepsItsOwnStrideMeans() {
        java.util.Random rnd = new java.util.Random(3);
        int n = 120;
        List<Extremum> ext = new ArrayList<>();
        double psi = 0;
        for (int k = 0; k < n; k++) {
            boolean max = k % 2 == 0;
            if (k >= 50 && k < 62) {
                psi += Math.toRadians(45) * 8 / 30.0; // 8 ticks an extremum
            }
            double f = (max ? -1 : 1) * (1 + 0.15 * rnd.nextGaussian());
            double[] m = body(BH, 0, BZ, psi, 0, 0);
            ext.add(new Extremum(max, 100 + 8 * k, k, -f, 0, G + (max ? 2 : -2), m[0], m[1], m[2]));
        }
        double[] hx = new double[n];
        double[] hy = new double[n];
        double[] hz = new double[n];
        TiltCompensation.compensate(ext, 30, 30, new boolean[n], hx, hy, hz);
        // the same extrema cut to the turn and two strides either side: no straight stretch to average over
        List<Extremum> cut = ext.subList(42, 70);
        double[] cx = new double[cut.size()];
        double[] cy = new double[cut.size()];
        TiltCompensation.compensate(cut, 30, 30, new boolean[cut.size()], cx, cy, new double[cut.size()]);
        for (int k = 52; k < 60; k++) {
            assertThat(hx[k]).as("extremum %d", k).isCloseTo(cx[k - 42], org.assertj.core.data.Offset.offset(1e-9));
            assertThat(hy[k]).as("extremum %d", k).isCloseTo(cy[k - 42], org.assertj.core.data.Offset.offset(1e-9));
        }
    }

    @Test
    void startingAndStoppingDoNotTiltTheFirstAndLastSteps() {
        // 1 m/s^2 forwards over the first two steps, backwards over the last two: 12 deg of heading each
        // if taken for tilt (pitch error 6 deg, times tan 65 deg)
        double[] a = new double[40];
        for (int k = 0; k < TiltCompensation.EDGE_EXTREMA; k++) {
            a[k] = 1.0;
            a[a.length - 1 - k] = -1.0;
        }
        double[] h = headingsDeg(walkEast(a));
        for (double d : h) {
            assertThat(d).isCloseTo(90.0, org.assertj.core.data.Offset.offset(0.05));
        }
    }

    @Test
    void aSteadyForwardTiltIsKeptAtTheEdges() {
        // the same acceleration all along is the sensor's attitude (as a mounting pitch), not a start:
        // the edges get exactly what the middle gets
        double[] a = new double[40];
        java.util.Arrays.fill(a, 1.0);
        double[] h = headingsDeg(walkEast(a));
        for (double d : h) {
            assertThat(d).isCloseTo(h[20], org.assertj.core.data.Offset.offset(1e-9));
        }
    }

    @Test
    void aBoutTooShortForASteadyStrideKeepsItsOwnMeans() {
        // 12 extrema: no stride mean clear of both ends' four, so the start is what it is
        double[] a = {1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0};
        double[] h = headingsDeg(walkEast(a));
        assertThat(Math.abs(h[0] - 90)).isGreaterThan(3);
    }

    @Test
    void aBoutTheRadioCutKeepsItsOwnMeansAtTheCut() {
        // 40 extrema with 40 ticks between the 20th and 21st: two bouts by the ticks; a forward reading
        // around the gap that the steady edges would hide
        double[] a = new double[40];
        for (int k = 16; k < 24; k++) {
            a[k] = 1.0;
        }
        List<Extremum> ext = new ArrayList<>();
        for (Extremum e : walkEast(a)) {
            int k = (int) e.seq();
            ext.add(new Extremum(
                    e.max(), e.tick() + (k >= 20 ? 40 : 0), e.seq(), e.ax(), e.ay(), e.az(), e.mx(), e.my(), e.mz()));
        }
        int n = ext.size();
        double[][] stop = new double[3][n];
        double[][] cut = new double[3][n];
        boolean[] lost = new boolean[n];
        TiltCompensation.compensate(ext, 30, 30, lost, stop[0], stop[1], stop[2]);
        lost[20] = true; // lines lost between the 20th and 21st: the walker went on
        TiltCompensation.compensate(ext, 30, 30, lost, cut[0], cut[1], cut[2]);
        // a stop: the extrema by the gap take the steady gravity (level, 90 deg); a cut: their own means
        assertThat(Math.toDegrees(Math.atan2(stop[1][20], stop[0][20])))
                .isCloseTo(90.0, org.assertj.core.data.Offset.offset(0.05));
        assertThat(Math.abs(Math.toDegrees(Math.atan2(cut[1][20], cut[0][20])) - 90))
                .isGreaterThan(3);
        // away from the gap both are the same
        assertThat(cut[0][5]).isEqualTo(stop[0][5]);
    }

    /** An extremum with ax beyond the sensor's range (an EEPROM byte error) must not tilt the gravity of its neighbours. */
    @Test
    void anAccelerationBeyondTheSensorRangeDoesNotTiltItsNeighbours() {
        SyntheticWalk.Result w = SyntheticWalk.straight(40, 72, SyntheticWalk.Gait.normal(), 5);
        PreparedSession s = DeadReckoning.prepare(
                DeadReckoning.reassemble(w.exfil(0x8001, 1)).get(0), DetectorSettings.DEFAULTS);
        DetectedSteps st = s.steps();
        List<Extremum> ext = new ArrayList<>();
        for (int i = 0; i < st.count(); i++) {
            ext.add(st.maxima().get(i));
            ext.add(st.minima().get(i));
        }
        List<Extremum> bad = new ArrayList<>(ext);
        for (int k : new int[] {ext.size() / 3, 2 * ext.size() / 3}) {
            Extremum e = ext.get(k);
            bad.set(
                    k,
                    new Extremum(
                            e.max(),
                            e.tick(),
                            e.seq(),
                            -32473 * Extremum.MS2_PER_MG,
                            e.ay(),
                            e.az(),
                            e.mx(),
                            e.my(),
                            e.mz()));
            assertThat(bad.get(k).accelerationPlausible()).isFalse();
        }
        int n = ext.size();
        double gap = DetectorSettings.DEFAULTS.maxHalfStepS() * s.sampleRateHz();
        double[][] a = new double[3][n];
        double[][] b = new double[3][n];
        TiltCompensation.compensate(ext, gap, s.sampleRateHz(), a[0], a[1], a[2]);
        TiltCompensation.compensate(bad, gap, s.sampleRateHz(), b[0], b[1], b[2]);
        double worst = 0;
        for (int k = 0; k < n; k++) {
            worst = Math.max(
                    worst,
                    Math.abs(Math.toDegrees(
                            Angles.shortestArc(Math.atan2(a[1][k], a[0][k]), Math.atan2(b[1][k], b[0][k])))));
        }
        assertThat(worst).isLessThan(1.0);
    }

    /**
     * The trunk leans into a bend (here 0, 0.7 and all of the balancing angle atan(v^2 / (r g)) on a 6 m bend at the
     * speed Weinberg gives the steps): a real attitude, which the stride mean's gravity follows, while the centripetal
     * acceleration v^2/r is taken out of it. However far the walker leans, the heading is the sensor's.
     */
    @Test
    void leaningIntoABendLeavesNoHeadingBias() {
        for (double lean : new double[] {0, 0.7, 1}) {
            List<Extremum> ext = new ArrayList<>();
            List<Double> yaw = new ArrayList<>();
            double v = org.netconsole.core.step.Weinberg.DEFAULT_K
                    * Math.pow(4, 0.25)
                    / (16 / 30.0); // a step: 16 ticks at 30 Hz
            double r = 6;
            double ac = v * v / r;
            double roll = lean * Math.atan(ac / G);
            double pitch = Math.toRadians(8);
            for (int k = 0; k < 120; k++) {
                int tick = 100 + 8 * k;
                double psi = Math.toRadians(20) + v / r * (tick - 100) / 30.0; // clockwise: to the right
                boolean max = k % 2 == 0;
                // reading = gravity - acceleration (NED), the acceleration v^2/r to the right of the walk
                double[] f = body(ac * Math.sin(psi), -ac * Math.cos(psi), G + (max ? 2 : -2), psi, pitch, roll);
                double[] m = body(BH, 0, BZ, psi, pitch, roll);
                ext.add(new Extremum(max, tick, k, f[0], f[1], f[2], m[0], m[1], m[2]));
                yaw.add(Math.toDegrees(psi));
            }
            int n = ext.size();
            double[] hx = new double[n];
            double[] hy = new double[n];
            TiltCompensation.compensate(ext, 30, 30, new boolean[n], hx, hy, new double[n]);
            double bias = 0;
            for (int k = 10; k < n - 10; k++) {
                bias += Math.IEEEremainder(Math.toDegrees(Math.atan2(hy[k], hx[k])) - yaw.get(k), 360) / (n - 20);
            }
            assertThat(bias)
                    .as("heading bias leaning %s of the balancing angle", lean)
                    .isCloseTo(0, org.assertj.core.data.Offset.offset(0.05));
        }
    }

    /** An NED vector in the body axes of a sensor at yaw, then pitch, then roll (radians). */
    static double[] body(double n, double e, double d, double yaw, double pitch, double roll) {
        double x1 = Math.cos(yaw) * n + Math.sin(yaw) * e;
        double y1 = -Math.sin(yaw) * n + Math.cos(yaw) * e;
        double x2 = Math.cos(pitch) * x1 - Math.sin(pitch) * d;
        double z2 = Math.sin(pitch) * x1 + Math.cos(pitch) * d;
        return new double[] {x2, Math.cos(roll) * y1 + Math.sin(roll) * z2, -Math.sin(roll) * y1 + Math.cos(roll) * z2};
    }

    @Test
    void strideMeansSpanOneStrideOfWalkingOnly() {
        double[] a = new double[12];
        List<Extremum> ext = new ArrayList<>();
        for (Extremum e : walkEast(a)) {
            int k = (int) e.seq();
            ext.add(new Extremum(e.max(), e.tick() + (k >= 8 ? 40 : 0), e.seq(), 0, 0, G, 0, 0, 0)); // a pause before 8
        }
        double[] v = new double[12];
        for (int k = 0; k < v.length; k++) {
            v[k] = k * k;
        }
        boolean[] lost = new boolean[12];
        lost[3] = true; // lines lost between extrema 2 and 3
        double[] m = TiltCompensation.strideMeans(ext, 30, lost, v);
        // weights (1/2, 1, 1, 1, 1/2)/4 over k-2..k+2: of k^2 that is k^2 + 3/2
        assertThat(m[5]).isEqualTo(26.5);
        for (int k : new int[] {0, 1, 2, 3, 4, 6, 7, 8, 9, 10, 11}) {
            assertThat(m[k]).as("extremum %d", k).isNaN(); // bout edges, the pause and the lost lines
        }
    }

    /**
     * A stadium lap, the sensor level on average but rolled by {@code rollDeg} at the stride frequency
     * (pelvic obliquity: extremum k a quarter stride after k-1), headings per extremum as
     * {@link CalibrationRefinerTest#stadiumLaps}, soft iron scaling Y by {@code ysf}.
     */
    static List<Extremum> stadiumWithRoll(double rollDeg, double ysf) {
        List<Double> h = CalibrationRefinerTest.stadiumLaps(1, 30);
        List<Extremum> ext = new ArrayList<>();
        for (int k = 0; k < h.size(); k++) {
            double yaw = Math.toRadians(h.get(k));
            double r = Math.toRadians(rollDeg) * Math.sin(Math.PI / 2 * k + 0.6);
            double g = G + (k % 2 == 0 ? 2 : -2);
            // field north, down in NED; to the body: yaw, then roll about forward
            double x1 = Math.cos(yaw) * BH;
            double y1 = -Math.sin(yaw) * BH;
            double my = Math.cos(r) * y1 + Math.sin(r) * BZ;
            double mz = -Math.sin(r) * y1 + Math.cos(r) * BZ;
            ext.add(new Extremum(k % 2 == 0, 100 + 8 * k, k, 0, Math.sin(r) * g, Math.cos(r) * g, x1, ysf * my, mz));
        }
        return ext;
    }

    /** Mean error (deg) over the first straight of the step headings (4-extremum circular means), calibrated by c. */
    static double firstStraightError(CompassCalibration c, double[] hx, double[] hy) {
        double sum = 0;
        int n = 0;
        for (int k = 2; k + 2 < 230; k += 2) {
            double x = 0;
            double y = 0;
            for (int i = k - 1; i <= k + 2; i++) {
                double cx = c.x(hx[i], hy[i]);
                double cy = c.y(hx[i], hy[i]);
                x += cx / Math.hypot(cx, cy);
                y += cy / Math.hypot(cx, cy);
            }
            sum += Math.toDegrees(Math.atan2(y, x)) - 30;
            n++;
        }
        return sum / n;
    }

    /** The walk's ring fitted to the single extrema of {@code ext} or to their stride means; {hx, hy} and its calibration. */
    static Object[] refined(List<Extremum> ext, boolean strideMeans) {
        int n = ext.size();
        double[] hx = new double[n];
        double[] hy = new double[n];
        boolean[] lost = new boolean[n];
        TiltCompensation.compensate(ext, 30, 30, lost, hx, hy, new double[n]);
        double[] sx = strideMeans ? TiltCompensation.strideMeans(ext, 30, lost, hx) : null;
        double[] sy = strideMeans ? TiltCompensation.strideMeans(ext, 30, lost, hy) : null;
        return new Object[] {
            hx,
            hy,
            CalibrationRefiner.refine(CompassCalibration.NONE, hx, hy, n, sx, sy)
                    .calibration()
        };
    }

    static double firstStraightError(Object[] r) {
        return firstStraightError((CompassCalibration) r[2], (double[]) r[0], (double[]) r[1]);
    }

    @Test
    void theWalksRingFromStrideMeansIsNotBentByPelvicRoll() {
        // 2.5 deg of roll off the stride's mean attitude at each extremum is up to 1.9 uT of Hy, alternating
        // from one stride to the next: the step heading cancels it, but a ring through the single extrema
        // follows it along the straights. Against the same walk without the roll (the synthetic turns
        // have no centripetal acceleration, so the turns' correction leaves a residual of its own):
        List<Extremum> rolled = stadiumWithRoll(2.5, 1.1);
        List<Extremum> calm = stadiumWithRoll(0, 1.1);
        double reference = firstStraightError(refined(calm, false));
        assertThat(firstStraightError(refined(calm, true)))
                .isCloseTo(reference, org.assertj.core.data.Offset.offset(0.05));
        assertThat(Math.abs(firstStraightError(refined(rolled, false)) - reference))
                .isGreaterThan(0.3);
        assertThat(firstStraightError(refined(rolled, true)))
                .isCloseTo(reference, org.assertj.core.data.Offset.offset(0.1));
    }

    /**
     * The stride means are computed 64 extrema a call (speed20): across those seams, a pause and a lost line on and
     * beside them, each entry is still the five-extremum window over one gap-free stretch, else NaN.
     */
    @Test
    void strideMeansAcrossChunkSeamsAreTheWindowsOfOneLoop() {
        int n = 200;
        List<Extremum> ext = new ArrayList<>();
        double[] v = new double[n];
        boolean[] lost = new boolean[n];
        int tick = 0;
        for (int k = 0; k < n; k++) {
            tick += k == 64 || k == 131 ? 100 : 8; // pauses right on a seam and past the second
            ext.add(new Extremum(k % 2 == 0, tick, k, 0, 0, G, 0, -BH, BZ));
            v[k] = Math.sin(0.37 * k) + 0.01 * k;
        }
        lost[127] = true; // a lost line just before the seam at 128
        double maxGap = 20;
        double[] out = TiltCompensation.strideMeans(ext, maxGap, lost, v, new double[n]);
        for (int k = 0; k < n; k++) {
            boolean walking = k >= 2 && k + 2 < n;
            for (int i = k - 1; walking && i <= k + 2; i++) {
                walking = !lost[i] && ext.get(i).tick() - ext.get(i - 1).tick() <= maxGap;
            }
            double expected = walking ? (0.5 * v[k - 2] + v[k - 1] + v[k] + v[k + 1] + 0.5 * v[k + 2]) / 4 : Double.NaN;
            assertThat(Double.doubleToLongBits(out[k]))
                    .as("extremum %d", k)
                    .isEqualTo(Double.doubleToLongBits(expected));
        }
        assertThat(out[64]).isNaN();
        assertThat(out[62]).isNaN();
        assertThat(out[127]).isNaN();
        assertThat(out[100]).isNotNaN();
    }
}
