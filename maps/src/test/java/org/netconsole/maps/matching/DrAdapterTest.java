package org.netconsole.maps.matching;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.TrackPoint;

class DrAdapterTest {

    static Trajectory threeSteps() {
        return new Trajectory(
                3,
                new double[] {1.0, 1.6, 2.2, 99},
                new double[] {0.5, 1.0, 1.5, 99},
                new double[] {0.1, 0.2, 0.3, 99},
                new double[] {80, 80, 80, 0},
                new double[] {0.5, 0.5, 0.5, 0},
                new boolean[] {false, true, false, false},
                0,
                0,
                1.5);
    }

    @Test
    void stepsHonourCountAndFlagsAndExportsStartAtZero() {
        List<TrackPoint> steps = Trajectories.steps(threeSteps());
        assertThat(steps).hasSize(3);
        assertThat(steps.get(1)).isEqualTo(new TrackPoint(1.6, 1.0, 0.2, true));
        List<TrackPoint> export = Trajectories.withStart(threeSteps());
        assertThat(export).hasSize(4);
        assertThat(export.get(0)).isEqualTo(new TrackPoint(0, 0, 0, false));
    }

    @Test
    void correctionSetsTheKnobsKeepingDeclinationAndCalibration() {
        TrajectoryParams p = TrajectoryParams.defaults().withStart(1, 2).withAngles(-4.5, 170);
        TrajectoryParams q = new KnobCorrection(3, 4, 1.1, 15).applyTo(p);
        assertThat(q.k()).isCloseTo(0.55 * 1.1, within(1e-12));
        assertThat(q.rotationDeg()).isCloseTo(-175, within(1e-12));
        assertThat(q.declinationDeg()).isEqualTo(-4.5);
        assertThat(q.startEast()).isEqualTo(3);
        assertThat(q.startNorth()).isEqualTo(4);
        assertThat(q.calibration()).isEqualTo(p.calibration());
    }
}
