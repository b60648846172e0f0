package org.netconsole.core.dr;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.heading.TiltCompensation;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.Weinberg;

/**
 * The calibration circle's centripetal correction made self-consistent: a level sensor walking a tight circle
 * fast, with a large hard iron, must give a round ring centred on the hard iron.
 */
class CircleAttitudeTest {
    static final double G = Extremum.G;
    static final double RATE = 30;
    /** Horizontal and vertical (down) field, microtesla: 65 deg inclination. */
    static final double BH = 20;

    static final double BV = BH * Math.tan(Math.toRadians(65));
    /** Hard iron, microtesla: (6, -4) is 36% of the ring's radius away from its centre. */
    static final double[] HARD = {6, -4, 2};

    /**
     * Two turns clockwise of a circle of {@code radius} m with steps of {@code period} s whose Weinberg length
     * at {@link Weinberg#DEFAULT_K} gives the speed; each extremum's accelerometer mean holds gravity,
     * the step's swing and the centripetal acceleration v^2/r to the right, its magnetometer the field at the
     * heading reached plus {@link #HARD}.
     */
    static List<Extremum> circle(double radius, double period, double swing) {
        double length = Weinberg.length(Weinberg.DEFAULT_K, swing, 0);
        double v = length / period;
        double omega = v / radius;
        double ac = v * omega;
        int n = (int) Math.round(2 * 2 * Math.PI / omega / (period / 2));
        List<Extremum> ext = new ArrayList<>();
        for (int k = 0; k < n; k++) {
            double t = k * period / 2;
            double psi = omega * t;
            boolean max = k % 2 == 0;
            double az = G + (max ? swing / 2 : -swing / 2);
            ext.add(new Extremum(
                    max,
                    (int) Math.round(100 + t * RATE),
                    k,
                    0,
                    -ac,
                    az,
                    BH * Math.cos(psi) + HARD[0],
                    -BH * Math.sin(psi) + HARD[1],
                    BV + HARD[2]));
        }
        return ext;
    }

    /** Where the ring of a level sensor's (Hx, Hy) is centred: Hy is the field to the right, -my. */
    static final double[] CENTRE = {HARD[0], -HARD[1]};

    /** {axis ratio, centre x, centre y} of the ring the compensated points trace. */
    static double[] ring(double[] hx, double[] hy) {
        CompassCalibration c = CompassCalibrator.ring(hx, hy, 0, hx.length);
        double a = c.xsf();
        double b = c.xy();
        double d = c.ysf();
        double root = Math.sqrt((a - d) * (a - d) / 4 + b * b);
        double ratio = ((a + d) / 2 + root) / ((a + d) / 2 - root);
        double det = a * d - b * b;
        return new double[] {ratio, (-d * c.xoff() + b * c.yoff()) / det, (-a * c.yoff() + b * c.xoff()) / det};
    }

    /** {before, after}: the rings of {@code ext} with turn rates from the raw headings, and self-consistent. */
    static double[][] rings(List<Extremum> ext) {
        int n = ext.size();
        double[] hx = new double[n];
        double[] hy = new double[n];
        double[] hz = new double[n];
        boolean[] lost = new boolean[n];
        TiltCompensation.compensate(ext, 30, RATE, lost, hx, hy, hz);
        double[] before = ring(hx, hy);
        TimeSpan span = new TimeSpan(ext.get(0).tick() / RATE, ext.get(n - 1).tick() / RATE);
        CircleAttitude.selfConsistentTurns(ext, 30, RATE, Weinberg.DEFAULT_K, lost, span, hx, hy, hz, new boolean[n]);
        return new double[][] {before, ring(hx, hy)};
    }

    @Test
    void aTightFastCircleComesOutRoundAndCentredOnTheHardIron() {
        // r 1 m at 1.3 m/s: 1.7 m/s^2 of centripetal acceleration, 10 deg of apparent tilt
        double[][] r = rings(circle(1.0, 0.5, 2.0));
        // turn rates from uncalibrated, still tilted headings: the correction is wrong once per turn
        assertThat(r[0][0]).as("axis ratio, turn rates from the raw headings").isGreaterThan(1.05);
        assertThat(r[1][0]).as("axis ratio, self-consistent").isLessThan(1.005);
        assertThat(Math.hypot(r[1][1] - CENTRE[0], r[1][2] - CENTRE[1]))
                .as("centre off the hard iron, uT")
                .isLessThan(0.1);
    }

    @Test
    void aSlowWideCircleIsAlreadyRoundAndStaysSo() {
        // r 3 m at 0.9 m/s: 0.27 m/s^2, the raw headings' error is small
        double[][] r = rings(circle(3.0, 0.6, 1.2));
        assertThat(r[1][0]).isLessThan(1.002);
        assertThat(Math.hypot(r[1][1] - CENTRE[0], r[1][2] - CENTRE[1])).isLessThan(0.05);
    }

    /**
     * Two turns clockwise, then two anticlockwise, of a circle of {@code radius} m: the trunk leans into the turn by
     * half the balancing angle (so the accelerometer's stride means read half the centripetal acceleration out of the
     * turn, one way and then the other), and the body's soft iron (0.95 across, 1.05 down) leans with the sensor,
     * which moves each direction's ring sideways like hard iron, the other way for the other direction.
     */
    static List<Extremum> bothWays(double radius, double period, double swing) {
        int half = circle(radius, period, swing).size(); // two turns
        double v = Weinberg.length(Weinberg.DEFAULT_K, swing, 0) / period;
        double omega = v / radius;
        double ac = v * omega;
        List<Extremum> ext = new ArrayList<>();
        double psi = 0;
        for (int k = 0; k < 2 * half; k++) {
            double t = k * period / 2;
            int d = k < half ? 1 : -1;
            psi += k == 0 ? 0 : d * omega * period / 2;
            double lean = d * 0.5 * Math.atan(ac / G);
            boolean max = k % 2 == 0;
            double[] f = roll(lean, 0, -d * ac, G + (max ? swing / 2 : -swing / 2));
            double[] b = roll(lean, BH * Math.cos(psi), -BH * Math.sin(psi), BV);
            ext.add(new Extremum(
                    max,
                    (int) Math.round(100 + t * RATE),
                    k,
                    f[0],
                    f[1],
                    f[2],
                    b[0] + HARD[0],
                    0.95 * b[1] + HARD[1],
                    1.05 * b[2] + HARD[2]));
        }
        return ext;
    }

    /** A level frame's vector (forward, right, down) in a frame rolled right by {@code phi}. */
    private static double[] roll(double phi, double x, double y, double z) {
        return new double[] {x, y * Math.cos(phi) + z * Math.sin(phi), -y * Math.sin(phi) + z * Math.cos(phi)};
    }

    /** The self-consistent field of {@code ext}, its circle all of it. */
    static double[][] selfConsistent(List<Extremum> ext) {
        int n = ext.size();
        double[][] h = new double[3][n];
        TimeSpan span = new TimeSpan(ext.get(0).tick() / RATE, ext.get(n - 1).tick() / RATE);
        CircleAttitude.selfConsistentTurns(
                ext, 30, RATE, Weinberg.DEFAULT_K, new boolean[n], span, h[0], h[1], h[2], new boolean[n]);
        return h;
    }

    @Test
    void aCircleWalkedBothWaysReversesWhereItsLateralAccelerationSteps() {
        List<Extremum> ext = bothWays(1.5, 0.5, 2.0);
        int n = ext.size();
        double[][] h = selfConsistent(ext);
        assertThat(CircleAttitude.reversal(ext, 30, new boolean[n], h[0], h[1], 0, n))
                .isBetween(n / 2 - 2, n / 2 + 2);
        // walked one way there is a best step too, but no reversal of the turn
        List<Extremum> one = circle(1.5, 0.5, 2.0);
        double[][] g = selfConsistent(one);
        assertThat(CircleAttitude.reversal(one, 30, new boolean[one.size()], g[0], g[1], 0, one.size()))
                .isEqualTo(-1);
    }

    @Test
    void eachDirectionOfACircleWalkedBothWaysGetsTheTurnRatesOfItsOwnRing() {
        // r 1.5 m at 1.3 m/s: the lean and the leaning soft iron put the two directions' rings apart; read through one
        // ring between them the turn rates swing once a turn, and so does the correction: the rings come out sheared
        List<Extremum> ext = bothWays(1.5, 0.5, 2.0);
        int n = ext.size();
        double[][] h = selfConsistent(ext);
        CompassCalibration[] r = CompassCalibrator.ringsEachWay(h[0], h[1], 0, n / 2, n);
        // the soft iron is 0.95 across: a ring 1/0.95 longer along X, not turned
        assertThat(r[2].xy()).as("cross term").isCloseTo(0, org.assertj.core.api.Assertions.within(0.004));
        assertThat(r[2].ysf() / r[2].xsf())
                .as("axis ratio")
                .isCloseTo(1 / 0.95, org.assertj.core.api.Assertions.within(0.002));
    }

    @Test
    void aCorruptedMagnetometerLineInTheCircleIsAStrayNotPartOfItsRing() {
        List<Extremum> ext = new ArrayList<>(circle(1.5, 0.5, 2.0));
        int n = ext.size();
        double[][] clean = selfConsistent(ext);
        Extremum e = ext.get(20);
        // a byte flipped in EEPROM: mx off by 128 uT
        ext.set(20, new Extremum(e.max(), e.tick(), e.seq(), e.ax(), e.ay(), e.az(), e.mx() - 128, e.my(), e.mz()));
        double[][] h = new double[3][n];
        boolean[] strays = new boolean[n];
        TimeSpan span = new TimeSpan(ext.get(0).tick() / RATE, ext.get(n - 1).tick() / RATE);
        CircleAttitude.selfConsistentTurns(
                ext, 30, RATE, Weinberg.DEFAULT_K, new boolean[n], span, h[0], h[1], h[2], strays);
        assertThat(strays[20]).isTrue();
        assertThat(strays[19] || strays[21]).isFalse();
        double[] a = ring(clean[0], clean[1]);
        boolean[] keep = new boolean[n];
        java.util.Arrays.fill(keep, true);
        keep[20] = false;
        // the other extrema's field as without the bad line: its neighbours' turn rates are not read off it
        double worst = 0;
        for (int k = 0; k < n; k++) {
            if (Math.abs(k - 20) > 2) {
                worst = Math.max(worst, Math.hypot(h[0][k] - clean[0][k], h[1][k] - clean[1][k]));
            }
        }
        assertThat(worst).as("uT").isLessThan(0.05);
        assertThat(a[0]).isLessThan(1.005);
    }
}
