package org.netconsole.app.accuracy;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.output.GroundTruth;

/** The figures against the truth, over the whole walk and over the span that reached the relay. */
class AccuracyMetricsTest {
    private static final GroundTruth TRUTH = FieldTest.run(
                    ScenarioSpec.straight(40), 3, LossProfile.CLEAN, Dialect.TINYOS1)
            .truth();

    /** The truth's own steps that end by {@code untilS}, as a reconstruction would give them. */
    private static Trajectory truthSteps(double untilS) {
        List<GroundTruth.StepTruth> st =
                TRUTH.steps().stream().filter(s -> s.tEndS() <= untilS).toList();
        int n = st.size();
        double[] t = new double[n];
        double[] e = new double[n];
        double[] no = new double[n];
        double[] h = new double[n];
        double[] len = new double[n];
        double dist = 0;
        for (int i = 0; i < n; i++) {
            GroundTruth.StepTruth s = st.get(i);
            t[i] = s.tEndS();
            e[i] = s.east();
            no[i] = s.north();
            h[i] = s.headingDeg();
            len[i] = s.lengthM();
            dist += s.lengthM();
        }
        return new Trajectory(n, t, e, no, h, len, new boolean[n], TRUTH.startEast(), TRUTH.startNorth(), dist);
    }

    @Test
    void theWholeWalkReconstructedExactlyHasNoError() {
        AccuracyMetrics m = AccuracyMetrics.of(truthSteps(Double.POSITIVE_INFINITY), TRUTH, 0);
        assertThat(m.steps()).isEqualTo(m.trueSteps()).isEqualTo(TRUTH.stepCount());
        assertThat(m.distanceErrPct()).isCloseTo(0, within(0.01)); // step lengths rounded to 0.1 mm
        assertThat(m.endErrPct()).isCloseTo(0, within(0.01));
        assertThat(m.headingMedianDeg()).isCloseTo(0, within(1e-9));
    }

    @Test
    void aWalkWhoseTailNeverArrivedIsMeasuredOverWhatDid() {
        double half = TRUTH.durationS() / 2;
        Trajectory received = truthSteps(half);
        AccuracyMetrics whole = AccuracyMetrics.of(received, TRUTH, 0);
        AccuracyMetrics span = AccuracyMetrics.of(received, TRUTH, 0, half);
        assertThat(whole.distanceErrPct()).isLessThan(-30); // the missing half counts as distance not walked
        assertThat(span.trueSteps()).isEqualTo(received.count()).isLessThan(TRUTH.stepCount());
        assertThat(span.distanceErrPct()).isCloseTo(0, within(1e-9));
        assertThat(span.endErrPct()).isLessThan(100 * 0.8 / span.trueDistanceM()); // the step under way at untilS
        assertThat(whole.endErrPct()).isGreaterThan(30);
        assertThat(span.pathRmsPct())
                .isCloseTo(whole.pathRmsPct() * whole.trueDistanceM() / span.trueDistanceM(), within(1e-9));
    }
}
