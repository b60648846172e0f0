package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;

class CompassCalibratorTest {

    private static double[][] circle(int n, double cx, double cy, double rx, double ry, double fromDeg, double toDeg) {
        double[] x = new double[n];
        double[] y = new double[n];
        Random rnd = new Random(3);
        for (int i = 0; i < n; i++) {
            double a = Math.toRadians(fromDeg + (toDeg - fromDeg) * i / n);
            x[i] = cx + rx * Math.cos(a) + 0.05 * rnd.nextGaussian();
            y[i] = cy + ry * Math.sin(a) + 0.05 * rnd.nextGaussian();
        }
        return new double[][] {x, y};
    }

    static double maxHeadingError(CompassCalibration c, double cx, double cy, double rx, double ry) {
        double worst = 0;
        for (int d = 0; d < 360; d += 5) {
            double a = Math.toRadians(d);
            double hx = c.xsf() * (cx + rx * Math.cos(a)) + c.xoff();
            double hy = c.ysf() * (cy + ry * Math.sin(a)) + c.yoff();
            worst = Math.max(worst, Math.abs(Math.toDegrees(Angles.shortestArc(a, Math.atan2(hy, hx)))));
        }
        return worst;
    }

    @Test
    void centredDataGetsNoOffset() {
        // the paper's printed formula (minus the 5th percentile) would give 0.8 * R here; the corrected one gives 0
        double[][] d = circle(200, 0, 0, 20, 20, 0, 360);
        CompassCalibration c = CompassCalibrator.calibrate(d[0], d[1], 200, CompassCalibrator.Method.PERCENTILE);
        assertThat(c.xoff()).isCloseTo(0, within(0.2));
        assertThat(c.yoff()).isCloseTo(0, within(0.2));
        assertThat(c.xsf()).isCloseTo(1, within(0.02));
    }

    @Test
    void percentileRemovesMostOfHardAndSoftIron() {
        double[][] d = circle(200, 4, -3, 22, 18, 0, 360);
        CompassCalibration c = CompassCalibrator.calibrate(d[0], d[1], 200, CompassCalibrator.Method.PERCENTILE);
        // x spans more than y: y is scaled up, x kept; offsets are 0.8 of the centre
        assertThat(c.xsf()).isEqualTo(1.0);
        assertThat(c.ysf()).isCloseTo(22.0 / 18, within(0.02));
        assertThat(c.xoff()).isCloseTo(-0.8 * 4, within(0.3));
        assertThat(c.yoff()).isCloseTo(0.8 * 3 * c.ysf(), within(0.3));
        assertThat(maxHeadingError(c, 4, -3, 22, 18))
                .isLessThan(0.3 * maxHeadingError(CompassCalibration.NONE, 4, -3, 22, 18));
    }

    @Test
    void ellipseFitRecoversCentreAndAxes() {
        double[][] d = circle(120, 4, -3, 22, 18, 10, 370);
        CompassCalibration c = CompassCalibrator.calibrate(d[0], d[1], 120, CompassCalibrator.Method.ELLIPSE);
        assertThat(maxHeadingError(c, 4, -3, 22, 18)).isLessThan(0.5);
        assertThat(maxHeadingError(CompassCalibration.NONE, 4, -3, 22, 18)).isGreaterThan(10);
    }

    @Test
    void refusesASpanThatDoesNotCoverAllHeadings() {
        double[][] d = circle(100, 4, -3, 22, 18, 0, 250);
        assertThatThrownBy(() -> CompassCalibrator.calibrate(d[0], d[1], 100, CompassCalibrator.Method.PERCENTILE))
                .isInstanceOf(CalibrationException.class)
                .hasMessageContaining("does not cover all headings");
        assertThatThrownBy(() -> CompassCalibrator.calibrate(d[0], d[1], 5, CompassCalibrator.Method.ELLIPSE))
                .isInstanceOf(CalibrationException.class)
                .hasMessageContaining("at least");
    }

    @Test
    void refusesAStraightWalkWhoseNoiseSurroundsItsOwnCentre() {
        Random rnd = new Random(4);
        double[] x = new double[100];
        double[] y = new double[100];
        for (int i = 0; i < 100; i++) {
            double a = Math.toRadians(30 + 4 * Math.sin(i * 1.7)); // yaw sway around one heading
            x[i] = 20 * Math.cos(a) + 0.3 * rnd.nextGaussian();
            y[i] = 20 * Math.sin(a) + 0.3 * rnd.nextGaussian();
        }
        for (CompassCalibrator.Method m : CompassCalibrator.Method.values()) {
            assertThatThrownBy(() -> CompassCalibrator.calibrate(x, y, 100, m))
                    .isInstanceOf(CalibrationException.class)
                    .hasMessageContaining("does not cover all headings");
        }
    }

    @Test
    void tiltBiasFromHzIsRemovedAndOneCorruptedSampleDoesNotMoveIt() {
        // a body-frame tilt of 0.05 rad during the circle: Hz swings by Bh*0.05 with heading and the ring
        // shifts by -Bv*0.05 (ALGORITHM.md's projection), which is no hard iron and must not be calibrated in
        int n = 120;
        double bh = 20;
        double bv = 45;
        double dx = 0.05;
        double[] x = new double[n];
        double[] y = new double[n];
        double[] z = new double[n];
        for (int i = 0; i < n; i++) {
            double psi = 2 * Math.PI * i / n;
            x[i] = bh * Math.cos(psi);
            y[i] = bh * Math.sin(psi) - dx * bv;
            z[i] = bv + dx * bh * Math.sin(psi);
        }
        CompassCalibration plain = CompassCalibrator.calibrate(x, y, n, CompassCalibrator.Method.PERCENTILE);
        assertThat(plain.yoff()).isCloseTo(0.8 * dx * bv, within(0.1)); // fooled without Hz
        z[7] = 900; // a corrupted line
        x[7] = 300;
        CompassCalibration withHz = CompassCalibrator.calibrate(x, y, z, n, CompassCalibrator.Method.PERCENTILE);
        assertThat(withHz.yoff()).isCloseTo(0, within(0.15));
        assertThat(withHz.xoff()).isCloseTo(0, within(0.3));
    }
}
