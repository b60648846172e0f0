package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * The body's iron turned with the trunk's lean on a one-way calibration circle: the sensor's field (soft iron in
 * the sensor's frame, S_yy 0.95 against S_zz 1.00, hard iron along Z), rolled by the lean, tilt-compensated with the
 * leaning gravity as {@link TiltCompensation} projects it. Its ring is off sideways against a level circle of the
 * same NavMote; with the inclination it is not.
 */
class LeanIronTest {
    static final double BH = 20;
    static final double INCLINATION = 66;
    static final double[][] S = {{1.06, 0.015, 0}, {0.015, 0.95, 0}, {0, 0, 1.0}};
    static final double[] H = {2.2, -1.6, -1.0};
    /** Extrema on the circle (two laps, one way), then the walk's (level, two opposite headings). */
    static final int CIRCLE = 96;

    static final int WALK = 80;

    /** {hx, hy, hz, roll} of a sensor at heading psi rolled by lean (rad), its gravity estimate rolled likewise. */
    static double[] extremum(double psi, double lean) {
        double fv = -BH * Math.tan(Math.toRadians(INCLINATION)); // along "up": the field dips down
        double[] f = {BH * Math.cos(psi), -BH * Math.sin(psi), fv};
        double c = Math.cos(lean);
        double s = Math.sin(lean);
        double[] e = {f[0], c * f[1] + s * f[2], -s * f[1] + c * f[2]}; // the Earth's field on the sensor's axes
        double[] m = new double[3];
        for (int i = 0; i < 3; i++) {
            m[i] = S[i][0] * e[0] + S[i][1] * e[1] + S[i][2] * e[2] + H[i];
        }
        double[] w = {0, s, c};
        double hz = w[0] * m[0] + w[1] * m[1] + w[2] * m[2];
        double hy = w[1] * m[2] - w[2] * m[1];
        double hx = m[0] - w[0] * hz;
        return new double[] {hx, hy, hz, LeanIron.roll(m[0], m[1], m[2], hx, hy, hz)};
    }

    /** The session: {hx, hy, hz, roll}, the circle first, leaning {@code lean} (second lap {@code back}). */
    static double[][] session(double lean, double back) {
        int n = CIRCLE + WALK;
        double[][] a = new double[4][n];
        for (int k = 0; k < n; k++) {
            boolean circle = k < CIRCLE;
            boolean second = k >= CIRCLE / 2;
            double psi = circle
                    ? (second && back != lean ? -1 : 1) * 4 * Math.PI * k / CIRCLE
                    : (k - CIRCLE) < WALK / 2 ? 0.3 : 0.3 + Math.PI;
            double[] x = extremum(psi, circle ? (second ? back : lean) : 0);
            for (int i = 0; i < 4; i++) {
                a[i][k] = x[i];
            }
        }
        return a;
    }

    static double[] strideMeans(double[] v, int from, int to) {
        double[] out = new double[v.length];
        Arrays.fill(out, Double.NaN);
        for (int k = from + 2; k < to - 2; k++) {
            out[k] = (0.5 * v[k - 2] + v[k - 1] + v[k] + v[k + 1] + 0.5 * v[k + 2]) / 4;
        }
        return out;
    }

    /** The circle's ring through its stride means, as prepare re-fits it. */
    static CompassCalibration ring(double[][] a) {
        double[] sx = strideMeans(a[0], 0, CIRCLE);
        double[] sy = strideMeans(a[1], 0, CIRCLE);
        return CircleRefit.refit(Arrays.copyOf(sx, CIRCLE), Arrays.copyOf(sy, CIRCLE), CIRCLE);
    }

    static boolean[] circle() {
        boolean[] in = new boolean[CIRCLE + WALK];
        Arrays.fill(in, 0, CIRCLE, true);
        return in;
    }

    static LeanIron.Shift unlean(double[][] a, double inclinationDeg) {
        double[] sx = strideMeans(a[0], 0, CIRCLE);
        double[] sy = strideMeans(a[1], 0, CIRCLE);
        return LeanIron.apply(inclinationDeg, a[3], circle(), sx, sy, a[0], a[2], a[1]);
    }

    @Test
    void rollIsTheGravityTheProjectionUsed() {
        double[] x = extremum(1.1, Math.toRadians(5));
        assertThat(x[3]).isCloseTo(Math.toRadians(5), within(1e-12));
    }

    @Test
    void theInclinationCentresALeaningOneWayCircleOnTheLevelOne() {
        CompassCalibration level = ring(session(0, 0));
        double lean = Math.toRadians(6);
        double[][] a = session(lean, lean);
        CompassCalibration leaning = ring(a);
        // lambda (Vz - S_yy Fv): Vz = -44.9 - 1.0, S_yy Fv = -42.7: -0.34 uT, a sideways hard iron's
        assertThat(leaning.yoff() - level.yoff()).isGreaterThan(0.25);
        LeanIron.Shift s = unlean(a, INCLINATION);
        assertThat(Math.toDegrees(s.leanRad())).isCloseTo(6, within(1e-9));
        assertThat(s.earthUt()).isCloseTo(0.95 * -BH * Math.tan(Math.toRadians(INCLINATION)), within(0.15));
        assertThat(ring(a).yoff() - level.yoff()).isCloseTo(0, within(0.03));
        // along X only S_xy's lambda Fv (0.07 uT), left in
        assertThat(ring(a).xoff()).isCloseTo(leaning.xoff(), within(0.01));
    }

    @Test
    void anInclinationADegreeOffLeavesWhatItsTangentSays() {
        CompassCalibration level = ring(session(0, 0));
        double lean = Math.toRadians(6);
        double[][] a = session(lean, lean);
        unlean(a, INCLINATION + 1);
        // lambda S_yy Bh / cos^2 I per radian: 0.105 * 19 / 0.165 / 57.3 = 0.21 uT
        assertThat(Math.abs(ring(a).yoff() - level.yoff())).isCloseTo(0.21, within(0.05));
    }

    @Test
    void aCircleWalkedBothWaysIsLeftAsItIs() {
        double lean = Math.toRadians(6);
        double[][] a = session(lean, -lean);
        double[] before = a[1].clone();
        LeanIron.Shift s = unlean(a, INCLINATION);
        assertThat(s.shiftUt()).isZero();
        assertThat(s.note()).contains("both ways");
        assertThat(a[1]).containsExactly(before);
    }
}
