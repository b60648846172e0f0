package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/**
 * The calibration circle's pitch against the walk's, from Hz: a pitch of the circle's gravity estimate and soft
 * iron coupling the horizontal field into the sensor's Z both make Hz swing with heading; only the pitch differs
 * between the circle and the walk.
 */
class CircleRefitTest {
    static final double BH = 20;
    static final double BV = BH * Math.tan(Math.toRadians(65));
    static final double HX = 1.5;
    static final double HY = -2.0;

    /**
     * Tilt-compensated (Hx, Hy, Hz) at headings {@code psi} (rad), linearised: a pitch {@code p} (rad) of the
     * gravity estimate moves Hx by {@code -Bv p} and adds {@code Bh p cos psi} to Hz; soft iron {@code s}
     * coupling X into Z moves Hx by {@code +Bv s} and adds {@code Bh s cos psi} to Hz.
     */
    static double[][] points(double[] psi, double p, double s) {
        int n = psi.length;
        double[][] h = new double[3][n];
        for (int i = 0; i < n; i++) {
            h[0][i] = BH * Math.cos(psi[i]) + HX + BV * (s - p);
            h[1][i] = BH * Math.sin(psi[i]) + HY;
            h[2][i] = BV + BH * (s + p) * Math.cos(psi[i]);
        }
        return h;
    }

    static double[] circle(int n) {
        double[] psi = new double[n];
        for (int i = 0; i < n; i++) {
            psi[i] = 2 * 2 * Math.PI * i / n;
        }
        return psi;
    }

    /** {@code per} steps each at the given headings (deg), with a little heading scatter. */
    static double[] legs(int per, double... deg) {
        double[] psi = new double[per * deg.length];
        for (int j = 0; j < deg.length; j++) {
            for (int i = 0; i < per; i++) {
                psi[j * per + i] = Math.toRadians(deg[j] + 3 * Math.sin(i));
            }
        }
        return psi;
    }

    static CircleRefit.Pitch pitch(double p, double s, double[] walk) {
        double[][] c = points(circle(60), p, s);
        double[][] w = points(walk, 0, s);
        return CircleRefit.pitch(c[0], c[1], c[0], c[1], c[2], 60, w[0], w[1], w[2], walk.length);
    }

    @Test
    void theCirclesPitchIsFoundWhateverTheSoftIronAlongZ() {
        double p = Math.toRadians(0.8);
        // an N: up and back down the diagonal; then corridors; both with 2% soft iron into Z
        for (double[] walk : new double[][] {legs(40, 0, 143), legs(30, 90, 0, 180)}) {
            CircleRefit.Pitch found = pitch(p, 0.02, walk);
            assertThat(found.radians()).isCloseTo(p, within(Math.toRadians(0.02)));
            assertThat(found.shiftUt()).isCloseTo(BV * p, within(0.02));
        }
        // the same walk, no pitch: nothing to take out, whatever the soft iron
        assertThat(pitch(0, 0.02, legs(40, 0, 143)).radians()).isCloseTo(0, within(Math.toRadians(0.02)));
    }

    @Test
    void takingThePitchOutPutsTheCircleOnTheWalksRing() {
        double p = Math.toRadians(-0.6);
        double[][] c = points(circle(60), p, 0.015);
        double[][] w = points(legs(40, 0, 143), 0, 0.015);
        CircleRefit.Pitch found = CircleRefit.pitch(c[0], c[1], c[0], c[1], c[2], 60, w[0], w[1], w[2], 80);
        boolean[] all = new boolean[60];
        java.util.Arrays.fill(all, true);
        CircleRefit.apply(found.radians(), c[0], c[2], all);
        CompassCalibration cal = CircleRefit.refit(c[0], c[1], 60);
        // the walk's points, through the circle's calibration, point where they were walked
        for (int i = 0; i < 80; i += 7) {
            double expected = Math.atan2(w[1][i] - HY, w[0][i] - HX - BV * 0.015);
            double got = Math.atan2(cal.y(w[0][i], w[1][i]), cal.x(w[0][i], w[1][i]));
            assertThat(Math.toDegrees(Angles.shortestArc(expected, got))).isCloseTo(0, within(0.05));
        }
    }

    @Test
    void withoutWalkingAlongTheSensorsXThereIsNoPitchToTake() {
        // walking east-west only: the walk's Hz says nothing about the pitch
        assertThat(pitch(Math.toRadians(0.8), 0.02, legs(40, 90, 270)).radians())
                .isZero();
        // no walk at all
        double[][] c = points(circle(60), 0.01, 0);
        assertThat(CircleRefit.pitch(c[0], c[1], c[0], c[1], c[2], 60, new double[0], new double[0], new double[0], 0)
                        .radians())
                .isZero();
    }

    @Test
    void aShortCrossLegBetweenCorridorsShowsThePitch() {
        // a building: a corridor with the field along the sensor's Y, out and back, and one short cross leg; of the
        // leg's stride means those a stride clear of its corners do not turn: 4 (one stride) show the pitch, 3 do not
        double p = Math.toRadians(0.8);
        double[] corridor = legs(60, 85);
        double[] back = legs(60, 265);
        for (int leg : new int[] {12, 11}) {
            double[] walk = new double[corridor.length + leg + back.length];
            System.arraycopy(corridor, 0, walk, 0, corridor.length);
            System.arraycopy(legs(leg, 15), 0, walk, corridor.length, leg);
            System.arraycopy(back, 0, walk, corridor.length + leg, back.length);
            CircleRefit.Pitch found = pitch(p, 0.02, walk);
            if (leg == 12) {
                assertThat(found.radians()).isCloseTo(p, within(Math.toRadians(0.05)));
            } else {
                assertThat(found.radians()).isZero();
            }
        }
    }

    /** A walk round and round at {@code degPerExtremum}, its trunk leaning into the turn by {@code lean} (rad). */
    static double[][] leaningTurn(double from, int n, double degPerExtremum, double lean) {
        double[] psi = new double[n];
        for (int i = 0; i < n; i++) {
            psi[i] = Math.toRadians(from + degPerExtremum * i);
        }
        double[][] w = points(psi, 0, 0.02);
        for (int i = 0; i < n; i++) {
            w[2][i] += BH * lean * Math.sin(psi[i]); // the lean turns the body's iron about the walking direction
        }
        return w;
    }

    @Test
    void aCircleWalksSteadyTurnShowsTheCirclesPitchThroughItsLean() {
        double p = Math.toRadians(0.8);
        double[][] c = points(circle(60), p, 0.02);
        // three laps of a 4 m circle, 20 deg a stride, leaning 2 deg into it
        double[][] w = leaningTurn(10, 216, 5, Math.toRadians(2));
        CircleRefit.Pitch found = CircleRefit.pitch(c[0], c[1], c[0], c[1], c[2], 60, w[0], w[1], w[2], 216);
        assertThat(found.walkSectors()).isEqualTo(CircleRefit.SECTORS);
        assertThat(found.radians()).isCloseTo(p, within(Math.toRadians(0.03)));
    }

    @Test
    void aCornerOrAHalfCircleIsNoSteadyTurn() {
        CompassCalibration cal = CircleRefit.refit(points(circle(60), 0, 0)[0], points(circle(60), 0, 0)[1], 60);
        double[][] round = leaningTurn(0, 100, 5, 0); // 495 deg
        double[][] half = leaningTurn(0, 40, 5, 0); // 195 deg
        assertThat(CircleRefit.steadyTurn(cal, round[0], round[1], new boolean[100], 50))
                .isTrue();
        assertThat(CircleRefit.steadyTurn(cal, half[0], half[1], new boolean[40], 20))
                .isFalse();
        // a pivot: 320 deg in five strides, round the compass but no lap of lean
        double[][] pivot = leaningTurn(0, 20, 17, 0);
        assertThat(CircleRefit.steadyTurn(cal, pivot[0], pivot[1], new boolean[20], 10))
                .isFalse();
        // a full turn, but a tight corner in the middle of gentle bends: not steady
        double[] psi = new double[100];
        for (int i = 1; i < 100; i++) {
            psi[i] = psi[i - 1] + Math.toRadians(i >= 45 && i < 55 ? 12 : 3);
        }
        double[][] corner = points(psi, 0, 0);
        assertThat(CircleRefit.steadyTurn(cal, corner[0], corner[1], new boolean[100], 50))
                .isFalse();
    }

    /**
     * One lap, 5.1 deg an extremum, 8 ticks apart (352 deg from its first extremum to its last, the half steps
     * beyond them the rest); a lost line (two extrema) in its first and in its last stride:
     * the stride means whose window holds it are unreadable (NaN), as {@link TiltCompensation#strideMeans} leaves
     * them. Headings from the ticks: the lost extrema turned too. {@code [0..2]}: x, y, z; {@code [3]}: ticks.
     */
    static double[][] lapWithLostEdges(double lean) {
        int n = 66;
        double[] t = new double[n];
        for (int i = 1; i < n; i++) {
            t[i] = t[i - 1] + (i == 2 || i == 62 ? 24 : 8);
        }
        double[] psi = new double[n];
        for (int i = 0; i < n; i++) {
            psi[i] = Math.toRadians(10 + 5.1 * t[i] / 8);
        }
        double[][] w = points(psi, 0, 0.02);
        for (int i = 0; i < n; i++) {
            w[2][i] += BH * lean * Math.sin(psi[i]);
            if (i < 4 || i >= 60) {
                w[0][i] = Double.NaN;
                w[1][i] = Double.NaN;
                w[2][i] = Double.NaN;
            }
        }
        return new double[][] {w[0], w[1], w[2], t};
    }

    static int[] ticks(double[] t) {
        int[] k = new int[t.length];
        for (int i = 0; i < t.length; i++) {
            k[i] = (int) t[i];
        }
        return k;
    }

    @Test
    void aLapReachesItsBoutsEdgesAcrossStrideMeansALostLineLeftUnreadable() {
        CompassCalibration cal = CircleRefit.refit(points(circle(60), 0, 0)[0], points(circle(60), 0, 0)[1], 60);
        double[][] w = lapWithLostEdges(0);
        boolean[] skip = new boolean[w[0].length];
        // the readable stride means turn 281 deg, 321 with one stride's credit each end: short of a lap without the
        // bout's edges (372)
        assertThat(CircleRefit.steadyTurn(cal, w[0], w[1], skip, 30)).isFalse();
        CircleRefit.Bouts bouts = new CircleRefit.Bouts(ticks(w[3]), 30);
        assertThat(CircleRefit.steadyTurn(cal, w[0], w[1], skip, bouts, 30)).isTrue();
        // a hole longer than a half step ends the bout: the turn beyond it is not the lap's (342)
        int[] holed = ticks(w[3]);
        for (int i = 62; i < holed.length; i++) {
            holed[i] += 200;
        }
        assertThat(CircleRefit.steadyTurn(cal, w[0], w[1], skip, new CircleRefit.Bouts(holed, 30), 30))
                .isFalse();
    }

    @Test
    void aOneLapWalkWithLostLinesAtItsEndsStillLevelsTheCircle() {
        double p = Math.toRadians(0.8);
        double[][] c = points(circle(60), p, 0.02);
        double[][] w = lapWithLostEdges(0);
        int n = w[0].length;
        CircleRefit.Pitch unread = CircleRefit.pitch(c[0], c[1], c[0], c[1], c[2], 60, w[0], w[1], w[2], n);
        assertThat(unread.radians()).isZero();
        CircleRefit.Pitch found = CircleRefit.pitch(
                c[0], c[1], c[0], c[1], c[2], 60, w[0], w[1], w[2], new boolean[n], ticks(w[3]), 30, n);
        assertThat(found.radians()).isCloseTo(p, within(Math.toRadians(0.03)));
    }

    @Test
    void twoLostLinesInsideALapDoNotBreakItsSteadyRate() {
        CompassCalibration cal = CircleRefit.refit(points(circle(60), 0, 0)[0], points(circle(60), 0, 0)[1], 60);
        // one lap at 5.1 deg an extremum; lines lost before extrema 30 and 32 (two extrema each)
        int n = 70;
        int[] t = new int[n];
        for (int i = 1; i < n; i++) {
            t[i] = t[i - 1] + (i == 30 || i == 32 ? 24 : 8);
        }
        double[] psi = new double[n];
        for (int i = 0; i < n; i++) {
            psi[i] = Math.toRadians(5.1 * t[i] / 8);
        }
        double[][] w = points(psi, 0, 0);
        for (int i = 0; i < n; i++) {
            if (i < 2 || i >= n - 2 || (i >= 28 && i < 34)) {
                w[0][i] = Double.NaN;
                w[1][i] = Double.NaN;
            }
        }
        boolean[] skip = new boolean[n];
        // across the hole, 7 stride means apart, it turned 11 extrema's worth: 8.0 deg a received extremum
        assertThat(CircleRefit.steadyTurn(cal, w[0], w[1], skip, 50)).isFalse();
        assertThat(CircleRefit.steadyTurn(cal, w[0], w[1], skip, new CircleRefit.Bouts(t, 30), 50))
                .isTrue();
    }
}
