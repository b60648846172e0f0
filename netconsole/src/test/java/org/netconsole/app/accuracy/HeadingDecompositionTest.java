package org.netconsole.app.accuracy;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** A calibration's error is a function of the heading; the per-step scatter is not. */
class HeadingDecompositionTest {
    @Test
    void aOneCycleErrorOnCorridorLegsIsTheCalibrationsShareAndTheScatterThePerStepShare() {
        // four corridor directions, 50 steps each: 0.3 deg constant, 0.8 deg one cycle per turn, 0.1 deg scatter
        Random rnd = new Random(1);
        double[] dir = new double[200];
        double[] err = new double[200];
        for (int i = 0; i < 200; i++) {
            dir[i] = Math.toRadians(10 + 90 * (i / 50)) + 0.01 * rnd.nextGaussian();
            err[i] = 0.3 + 0.8 * Math.sin(dir[i] + 0.4) + 0.1 * rnd.nextGaussian();
        }
        HeadingDecomposition d = HeadingDecomposition.of(dir, err);
        assertThat(d.steps()).isEqualTo(200);
        assertThat(d.meanDeg()).isCloseTo(0.3, within(0.03));
        // |0.8 sin| at the four directions: 0.8 x |sin(0.57)|, |sin(2.14)|, ... median of the four legs
        assertThat(d.headingDeg()).isBetween(0.5, 0.75);
        assertThat(d.residualDeg()).isCloseTo(0.1 * 0.674, within(0.03));
    }

    @Test
    void scatterAloneHasNoCalibrationShare() {
        Random rnd = new Random(2);
        double[] dir = new double[400];
        double[] err = new double[400];
        for (int i = 0; i < 400; i++) {
            dir[i] = 2 * Math.PI * rnd.nextDouble();
            err[i] = 0.5 * rnd.nextGaussian();
        }
        HeadingDecomposition d = HeadingDecomposition.of(dir, err);
        assertThat(d.headingDeg()).isLessThan(0.05);
        assertThat(d.residualDeg()).isCloseTo(0.5 * 0.674, within(0.05));
        assertThat(d.medianDeg()).isCloseTo(d.residualDeg(), within(0.03));
    }
}
