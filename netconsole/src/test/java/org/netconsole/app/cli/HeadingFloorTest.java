package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.accuracy.HeadingDecomposition;

/** accuracy --heading-floor: an iron-free NavMote with the true calibration is the floor of the calibration share. */
class HeadingFloorTest {
    @Test
    void theTrueCalibrationLeavesLessCalibrationShareThanTheCircles(@TempDir Path dir) throws Exception {
        // letter N, seed 2: the circle (r 2 m, 0.84 m/s) leaves 0.6-0.7 deg one cycle per turn on the walk
        HeadingDecomposition[] d = HeadingFloor.trial("letter-n", AccuracyCommand.walkSpec("letter-n"), 2, dir);
        HeadingDecomposition circle = d[HeadingFloor.Variant.CIRCLE.ordinal()];
        HeadingDecomposition truth = d[HeadingFloor.Variant.TRUE.ordinal()];
        assertThat(truth.steps()).isGreaterThan(60);
        assertThat(truth.headingDeg()).isLessThan(0.5 * circle.headingDeg());
        assertThat(truth.medianDeg()).isLessThan(circle.medianDeg());
        // the iron-free NavMote's own circle is as wrong as the real one's: the circle's attitude, not its iron
        assertThat(d[HeadingFloor.Variant.CIRCLE_NO_IRON.ordinal()].headingDeg())
                .isGreaterThan(2 * truth.headingDeg());
        HeadingDecomposition[][] seeds = {d};
        String md = HeadingFloor.markdown(java.util.List.of("letter-n"), java.util.Collections.singletonList(seeds));
        assertThat(md).contains("| letter-n | true calibration (no iron, no steel) |");
    }
}
