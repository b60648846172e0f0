package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;

class AnglesTest {
    @Test
    void fastAtan2MatchesTheLibraryEverywhere() {
        Random r = new Random(1);
        double worst = 0;
        for (int i = 0; i < 200_000; i++) {
            double y = r.nextGaussian() * Math.pow(10, r.nextInt(7) - 3);
            double x = r.nextGaussian() * Math.pow(10, r.nextInt(7) - 3);
            worst = Math.max(worst, Math.abs(Angles.fastAtan2(y, x) - Math.atan2(y, x)));
        }
        assertThat(worst).isLessThan(1e-8);
        for (double[] c : new double[][] {{0, 1}, {1, 0}, {0, -1}, {-1, 0}, {1, 1}, {-1, -1}, {0, 0}}) {
            assertThat(Angles.fastAtan2(c[0], c[1])).isCloseTo(Math.atan2(c[0], c[1]), within(1e-12));
        }
    }

    /** The remainder form shortestArc had, computed in full for every difference. */
    static double remainderArc(double a, double b) {
        double d = Math.IEEEremainder(b - a, 2 * Math.PI);
        return d == -Math.PI ? Math.PI : d;
    }

    @Test
    void shortestArcIsTheRemainderBitForBit() {
        double pi = Math.PI;
        double[] edges = {
            0.0,
            -0.0,
            pi,
            -pi,
            Math.nextUp(pi),
            Math.nextDown(pi),
            Math.nextUp(-pi),
            Math.nextDown(-pi),
            2 * pi,
            -2 * pi,
            3 * pi,
            -3 * pi,
            1e-300,
            -1e-300,
            1e9,
            Double.MIN_VALUE,
            Double.NaN,
            Double.POSITIVE_INFINITY,
            Double.NEGATIVE_INFINITY
        };
        for (double a : new double[] {0.0, -0.0, 1.0, -pi, pi, Math.nextUp(pi)}) {
            for (double d : edges) {
                assertThat(Double.doubleToRawLongBits(Angles.shortestArc(a, a + d)))
                        .as("a %s, b %s", a, a + d)
                        .isEqualTo(Double.doubleToRawLongBits(remainderArc(a, a + d)));
            }
        }
        Random r = new Random(3);
        for (int i = 0; i < 200_000; i++) {
            double a = (r.nextDouble() - 0.5) * 8 * pi;
            double b = (r.nextDouble() - 0.5) * 8 * pi;
            assertThat(Double.doubleToRawLongBits(Angles.shortestArc(a, b)))
                    .isEqualTo(Double.doubleToRawLongBits(remainderArc(a, b)));
        }
    }

    @Test
    void shortestArcAndMean() {
        assertThat(Angles.shortestArc(Math.toRadians(350), Math.toRadians(10)))
                .isCloseTo(Math.toRadians(20), within(1e-12));
        assertThat(Angles.shortestArc(Math.toRadians(10), Math.toRadians(350)))
                .isCloseTo(Math.toRadians(-20), within(1e-12));
        assertThat(Angles.deg360(Math.toDegrees(Angles.mean2(Math.toRadians(350), Math.toRadians(20)))))
                .isCloseTo(5, within(1e-9));
        assertThat(Angles.deg360(-90)).isEqualTo(270);
    }
}
