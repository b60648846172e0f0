package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** Pivot steps inside a U-turn get the inverted pendulum's short length; straight walking and gentle turns keep Weinberg's. */
class WeinbergPivotTest {
    private static final double SWING = 1.6; // m/s^2 peak to peak, a lower back's walking step
    private static final int PERIOD = 17; // ticks at 30 Hz

    /** Steps with the given heading (deg) and swing each, a step period apart; the field 40 uT along the heading. */
    private static double[] walk(
            double[] headingDeg, double[] swing, List<Extremum> max, List<Extremum> min, double[] hy) {
        double[] hx = new double[2 * headingDeg.length];
        for (int i = 0; i < headingDeg.length; i++) {
            int t = 30 + i * PERIOD;
            max.add(new Extremum(true, t, 2L * i, 0, 0, 9.8 + swing[i] / 2, 0, 0, 0));
            min.add(new Extremum(false, t + 8, 2L * i + 1, 0, 0, 9.8 - swing[i] / 2, 0, 0, 0));
            double psi = Math.toRadians(headingDeg[i]);
            hx[2 * i] = hx[2 * i + 1] = 40 * Math.cos(psi);
            hy[2 * i] = hy[2 * i + 1] = 40 * Math.sin(psi);
        }
        return hx;
    }

    private static double[] factors(double[] heading, double[] swing) {
        List<Extremum> max = new ArrayList<>();
        List<Extremum> min = new ArrayList<>();
        double[] hy = new double[2 * heading.length];
        double[] hx = walk(heading, swing, max, min, hy);
        return Weinberg.factors(new DetectedSteps(max, min, 2L * heading.length, Map.of()), hx, hy, 45);
    }

    @Test
    void aUTurnsPivotStepsGetThePendulumsLength() {
        // 8 straight steps, a U-turn in three steps of 60 deg swinging a third of walking, 8 straight steps back
        double[] heading = new double[19];
        double[] swing = new double[19];
        for (int i = 0; i < 19; i++) {
            heading[i] = i < 8 ? 0 : i < 11 ? 60 * (i - 7) : 180;
            swing[i] = i >= 8 && i < 11 ? SWING / 3 : SWING;
        }
        double[] f = factors(heading, swing);
        double weinberg = Weinberg.factor(SWING / 3, 0);
        double pendulum = Weinberg.factor(SWING, 0) * Math.sqrt(1.0 / 3);
        assertThat(f[9]).isCloseTo(pendulum, offset(1e-9)).isLessThan(0.8 * weinberg);
        assertThat(f[0]).isCloseTo(Weinberg.factor(SWING, 0), offset(1e-12));
        assertThat(f[15]).isCloseTo(Weinberg.factor(SWING, 0), offset(1e-12));
    }

    @Test
    void aTightCircleAndACornerKeepWeinbergsLength() {
        // a 1 m circle at walking speed turns about 30 deg a step; a corner walked in steps of 30 deg
        double[] heading = new double[20];
        double[] swing = new double[20];
        for (int i = 0; i < 20; i++) {
            heading[i] = i < 8 ? 0 : 30 * (i - 7);
            swing[i] = SWING * (i % 2 == 0 ? 0.8 : 1.0);
        }
        double[] f = factors(heading, swing);
        for (int i = 0; i < 20; i++) {
            assertThat(f[i]).as("step %d", i).isCloseTo(Weinberg.factor(swing[i], 0), offset(1e-12));
        }
    }
}
