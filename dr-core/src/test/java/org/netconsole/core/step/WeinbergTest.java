package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import org.junit.jupiter.api.Test;

class WeinbergTest {
    @Test
    void arcIsTheRemainderBitForBit() {
        java.util.Random r = new java.util.Random(5);
        double pi = Math.PI;
        for (int i = 0; i < 200_000; i++) {
            double a = (r.nextDouble() - 0.5) * 8 * pi;
            double b = i % 1000 == 0 ? a + (i % 3000 == 0 ? pi : -pi) : (r.nextDouble() - 0.5) * 8 * pi;
            double d = Math.IEEEremainder(b - a, 2 * pi);
            double expected = d == -pi ? pi : d;
            assertThat(Double.doubleToRawLongBits(Weinberg.arc(a, b))).isEqualTo(Double.doubleToRawLongBits(expected));
        }
    }

    @Test
    void lengthIsKTimesTheFourthRootOfTheSwing() {
        // a lower-back step swinging 2.56 m/s^2 peak to peak: (2.56)^(1/4) = 1.2649
        assertThat(Weinberg.factor(10.8, 8.24)).isCloseTo(1.26491, offset(1e-5));
        assertThat(Weinberg.length(0.5, 10.8, 8.24)).isCloseTo(0.63246, offset(1e-5));
        assertThat(Weinberg.length(Weinberg.DEFAULT_K, 1, 0)).isEqualTo(0.55);
    }

    @Test
    void aMinimumAboveTheMaximumMakesNoLength() {
        assertThat(Weinberg.factor(9.0, 9.5)).isZero();
    }
}
