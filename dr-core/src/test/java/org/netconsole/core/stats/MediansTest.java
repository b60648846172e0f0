package org.netconsole.core.stats;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class MediansTest {
    @Test
    void oddTakesTheMiddleEvenTheMeanOfTheMiddleTwoOnlyTheFirstNCount() {
        assertThat(Medians.ofFirst(new double[] {3, 1, 2, 100}, 3)).isEqualTo(2);
        assertThat(Medians.ofFirst(new double[] {4, 1, 3, 2, -50}, 4)).isEqualTo(2.5);
        assertThat(Medians.ofFirst(new double[] {7}, 0)).isNaN();
    }

    @Test
    void ofFirstReordersOfCopyLeavesTheValues() {
        double[] v = {3, 1, 2};
        assertThat(Medians.ofCopy(v, 3)).isEqualTo(2);
        assertThat(v).containsExactly(3, 1, 2);
        assertThat(Medians.ofFirst(v, 3)).isEqualTo(2);
        assertThat(v).containsExactly(1, 2, 3);
    }

    @Test
    void selectGivesTheSortsMedianBitForBit() {
        java.util.Random r = new java.util.Random(11);
        for (int trial = 0; trial < 400; trial++) {
            int n = trial < 10 ? trial : Medians.SELECT_FROM - 5 + r.nextInt(3000);
            double[] v = new double[n];
            int kind = trial % 5;
            for (int i = 0; i < n; i++) {
                v[i] = switch (kind) {
                    case 0 -> r.nextGaussian();
                    case 1 -> r.nextInt(7); // many ties
                    case 2 -> i; // sorted
                    case 3 -> n - i; // reversed
                    default -> i % 2 == 0 ? 5 : r.nextDouble();
                };
            }
            if (trial % 37 == 0 && n > 0) {
                v[r.nextInt(n)] = trial % 2 == 0 ? Double.NaN : -0.0; // the sort's own orders
                v[r.nextInt(n)] = 0.0;
            }
            double[] sorted = v.clone();
            double[] selected = v.clone();
            double expected = Medians.ofFirst(sorted, n);
            assertThat(Double.doubleToRawLongBits(Medians.select(selected, n)))
                    .as("trial %d, n %d", trial, n)
                    .isEqualTo(Double.doubleToRawLongBits(expected));
            java.util.Arrays.sort(selected, 0, n);
            assertThat(selected).containsExactly(sorted); // the same values, reordered
        }
        assertThat(Medians.select(new double[0], 0)).isNaN();
    }
}
