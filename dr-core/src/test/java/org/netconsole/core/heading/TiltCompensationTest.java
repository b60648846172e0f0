package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.step.Extremum;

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
}
