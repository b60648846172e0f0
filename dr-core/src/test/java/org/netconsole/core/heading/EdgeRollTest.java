package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.assertj.core.data.Offset;
import org.junit.jupiter.api.Test;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.Weinberg;

/**
 * A walk that turns right (north) into a room and stops: the trunk leans into the turn by half the balancing angle, and is
 * upright again on the two closing steps, which walk straight on, slowing down (1 m/s^2 backwards).
 */
class EdgeRollTest {
    static final double G = Extremum.G;
    static final double BH = TiltCompensationTest.BH;
    static final double BZ = TiltCompensationTest.BZ;

    /** Extrema 8 ticks apart: {@code straight} of them walking west, then a 90 deg right turn, then 4 closing. */
    static List<Extremum> turnIntoARoom(int straight, double mountRollDeg, List<Double> yaw) {
        int turnExtrema = 8; // two strides, 1.07 s: 96 deg/s at its height
        double v = Weinberg.DEFAULT_K * Math.pow(4, 0.25) / (16 / 30.0); // a step: 16 ticks, its swing 4 m/s^2
        // the turn rate rises over its first extremum and falls over its last (half the rate there), 90 deg in all
        double omega = Math.toRadians(90) / ((turnExtrema - 1) * 8 / 30.0);
        double pitch = Math.toRadians(8);
        double psi = Math.toRadians(-90); // west, then north: a roll error there is wholly a heading error
        List<Extremum> ext = new ArrayList<>();
        int n = straight + turnExtrema + 4;
        for (int k = 0; k < n; k++) {
            boolean turn = k >= straight && k < straight + turnExtrema;
            boolean closing = k >= n - 4;
            double w = !turn ? 0 : k == straight || k == straight + turnExtrema - 1 ? 0.5 : 1;
            psi += w * omega * 8 / 30.0;
            double ac = w * omega * v; // to the right of the walk
            double roll = Math.toRadians(mountRollDeg) + 0.5 * Math.atan(ac / G);
            double fwd = closing ? -1.0 : 0;
            boolean max = k % 2 == 0;
            // reading = gravity - acceleration (NED)
            double[] f = TiltCompensationTest.body(
                    ac * Math.sin(psi) - fwd * Math.cos(psi),
                    -ac * Math.cos(psi) - fwd * Math.sin(psi),
                    G + (max ? 2 : -2),
                    psi,
                    pitch,
                    roll);
            double[] m = TiltCompensationTest.body(BH, 0, BZ, psi, pitch, roll);
            ext.add(new Extremum(max, 100 + 8 * k, k, f[0], f[1], f[2], m[0], m[1], m[2]));
            yaw.add(Math.toDegrees(psi));
        }
        return ext;
    }

    /** The closing steps' extrema's heading errors, deg (headings through a ring: the identity). */
    static double[] closingErrors(double mountRollDeg) {
        List<Double> yaw = new ArrayList<>();
        List<Extremum> ext = turnIntoARoom(40, mountRollDeg, yaw);
        int n = ext.size();
        double[] hx = new double[n];
        double[] hy = new double[n];
        TiltCompensation.compensate(
                ext, 30, 30, Weinberg.DEFAULT_K, new boolean[n], CompassCalibration.NONE, null, hx, hy, new double[n]);
        double[] e = new double[4];
        for (int k = n - 4; k < n; k++) {
            e[k - n + 4] = Math.IEEEremainder(Math.toDegrees(Math.atan2(hy[k], hx[k])) - yaw.get(k), 360);
        }
        return e;
    }

    @Test
    void theClosingStepsAfterATurnAreUpright() {
        // borrowing the turn's stride mean they would read its lean (2.9 deg at the turn's height) times tan 65 deg: 6
        // deg off
        for (double mount : new double[] {0, -3}) {
            for (double e : closingErrors(mount)) {
                assertThat(e).as("mounting roll %s", mount).isCloseTo(0, Offset.offset(0.3));
            }
        }
    }
}
