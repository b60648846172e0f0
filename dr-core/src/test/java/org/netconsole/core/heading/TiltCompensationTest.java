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
            ext.add(new Extremum(e.max(), e.tick() + (k >= 20 ? 40 : 0), e.seq(), e.ax(), e.ay(), e.az(), e.mx(), e.my(),
                    e.mz()));
        }
        int n = ext.size();
        double[][] stop = new double[3][n];
        double[][] cut = new double[3][n];
        boolean[] lost = new boolean[n];
        TiltCompensation.compensate(ext, 30, 30, lost, stop[0], stop[1], stop[2]);
        lost[20] = true; // lines lost between the 20th and 21st: the walker went on
        TiltCompensation.compensate(ext, 30, 30, lost, cut[0], cut[1], cut[2]);
        // a stop: the extrema by the gap take the steady gravity (level, 90 deg); a cut: their own means
        assertThat(Math.toDegrees(Math.atan2(stop[1][20], stop[0][20]))).isCloseTo(90.0,
                org.assertj.core.data.Offset.offset(0.05));
        assertThat(Math.abs(Math.toDegrees(Math.atan2(cut[1][20], cut[0][20])) - 90)).isGreaterThan(3);
        // away from the gap both are the same
        assertThat(cut[0][5]).isEqualTo(stop[0][5]);
    }

    /** An extremum with ax beyond the sensor's range (an EEPROM byte error) must not tilt the gravity of its neighbours. */
    @Test
    void anAccelerationBeyondTheSensorRangeDoesNotTiltItsNeighbours() {
        SyntheticWalk.Result w = SyntheticWalk.straight(40, 72, SyntheticWalk.Gait.normal(), 5);
        PreparedSession s = DeadReckoning.prepare(DeadReckoning.reassemble(w.exfil(0x8001, 1)).get(0),
                DetectorSettings.DEFAULTS);
        DetectedSteps st = s.steps();
        List<Extremum> ext = new ArrayList<>();
        for (int i = 0; i < st.count(); i++) {
            ext.add(st.maxima().get(i));
            ext.add(st.minima().get(i));
        }
        List<Extremum> bad = new ArrayList<>(ext);
        for (int k : new int[] {ext.size() / 3, 2 * ext.size() / 3}) {
            Extremum e = ext.get(k);
            bad.set(k, new Extremum(e.max(), e.tick(), e.seq(), -32473 * Extremum.MS2_PER_MG, e.ay(), e.az(), e.mx(),
                    e.my(), e.mz()));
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
            worst = Math.max(worst, Math.abs(Math.toDegrees(Angles.shortestArc(Math.atan2(a[1][k], a[0][k]),
                    Math.atan2(b[1][k], b[0][k])))));
        }
        assertThat(worst).isLessThan(1.0);
    }
}
