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
