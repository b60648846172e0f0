package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.accuracy.HeadingDecomposition;
import org.netconsole.app.accuracy.StepClasses;

/** accuracy --heading-floor: an iron-free NavMote with the true calibration is the floor of the calibration share. */
class HeadingFloorTest {
    @Test
    void theTrueCalibrationLeavesLessCalibrationShareThanTheCircles(@TempDir Path dir) throws Exception {
        // letter N, seed 2: the circle (r 2 m, 0.84 m/s) leaves 0.6-0.7 deg one cycle per turn on the walk
        java.util.List<StepClasses.StepError> classes = new java.util.ArrayList<>();
        HeadingDecomposition[] d =
                HeadingFloor.trial("letter-n", AccuracyCommand.walkSpec("letter-n"), 2, dir, classes);
        HeadingDecomposition circle = d[HeadingFloor.Variant.CIRCLE.ordinal()];
        HeadingDecomposition truth = d[HeadingFloor.Variant.TRUE.ordinal()];
        assertThat(truth.steps()).isGreaterThan(60);
        assertThat(truth.headingDeg()).isLessThan(0.5 * circle.headingDeg());
        assertThat(truth.medianDeg()).isLessThan(circle.medianDeg());
        // the iron-free NavMote's own circle is as wrong as the real one's: the circle's attitude, not its iron
        assertThat(d[HeadingFloor.Variant.CIRCLE_NO_IRON.ordinal()].headingDeg())
                .isGreaterThan(2 * truth.headingDeg());
        // the true calibration's steps, each in one class: the letter's corners are where its error is
        assertThat(classes).hasSize(truth.steps());
        double straight = medianAbs(classes, StepClasses.Kind.STRAIGHT);
        assertThat(straight).isLessThan(0.8);
        assertThat(medianAbs(classes, StepClasses.Kind.TIGHT_TURN)).isGreaterThan(3 * straight);
        HeadingDecomposition[][] seeds = {d};
        String md = HeadingFloor.markdown(java.util.List.of("letter-n"), java.util.Collections.singletonList(seeds));
        assertThat(md).contains("| letter-n | true calibration (no iron, no steel) |");
    }

    /** --both-ways reaches every --walks table, the floor's too: the circle walked once each way, as drawn. */
    @Test
    void aBothWaysWalkIsTheSameWalkWithItsCircleWalkedBothWays() {
        org.netconsole.sim.ScenarioSpec one = AccuracyCommand.walkSpec("letter-n", false);
        org.netconsole.sim.ScenarioSpec both = AccuracyCommand.walkSpec("letter-n", true);
        assertThat(one.circle().bothWays()).isFalse();
        assertThat(both.circle().bothWays()).isTrue();
        assertThat(both.withCircle(one.circle())).isEqualTo(one);
    }

    private static double medianAbs(java.util.List<StepClasses.StepError> steps, StepClasses.Kind kind) {
        double[] v = steps.stream()
                .filter(s -> s.kind() == kind)
                .mapToDouble(s -> Math.abs(s.chordDeg()))
                .sorted()
                .toArray();
        assertThat(v).isNotEmpty();
        return v[v.length / 2];
    }
}
