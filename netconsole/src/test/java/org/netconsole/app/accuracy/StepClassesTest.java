package org.netconsole.app.accuracy;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The per-step-class table: counts, medians and each class's share of the walk's squared error. */
class StepClassesTest {
    @Test
    void eachClassGetsItsCountMedianAndShareOfTheSquaredError() {
        List<StepClasses.StepError> steps = List.of(
                new StepClasses.StepError(StepClasses.Kind.STRAIGHT, 0.5, 0.5, 0),
                new StepClasses.StepError(StepClasses.Kind.STRAIGHT, -0.5, -0.4, 0),
                new StepClasses.StepError(StepClasses.Kind.STRAIGHT, 1.0, 1.0, 1),
                new StepClasses.StepError(StepClasses.Kind.TIGHT_TURN, 4.0, 6.0, 40),
                new StepClasses.StepError(StepClasses.Kind.TIGHT_TURN, -2.0, 1.0, 40));
        String md = StepClasses.markdown("w", steps);
        // squared errors, and the walk's median with a class's errors zeroed (0 0 0 4 2; .5 .5 1 0 0); 0.25 + 0.25 + 1
        // = 1.5 and 16 + 4 = 20 of 21.5; along the turn (4 - 2) / 2
        assertThat(md).contains("| straight walking | 3 | 0.50 | 0.71 | 7.0 | 0.50 | +0.33 | 0.3 | 0.00 |");
        assertThat(md).contains("| turn > 30 deg/step | 2 | 3.00 | 3.16 | 93.0 | 3.50 | +1.00 | 40.0 | 0.50 |");
        assertThat(md).doesNotContain("first two steps");
        assertThat(md).contains("| all | 5 | 1.00 |");
    }
}
