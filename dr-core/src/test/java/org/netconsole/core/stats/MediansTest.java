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
}
