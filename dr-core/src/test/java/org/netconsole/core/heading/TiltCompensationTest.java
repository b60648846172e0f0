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
