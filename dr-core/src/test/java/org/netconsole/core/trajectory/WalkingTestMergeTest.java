package org.netconsole.core.trajectory;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** {@link WalkingTest}'s walking ticks merged from the steps in time order and the orphans: the sort of both. */
class WalkingTestMergeTest {
    @Test
    void theMergeIsTheSortOfBoth() {
        Random rnd = new Random(13);
        for (int round = 0; round < 200; round++) {
            int[] a = sortedRandom(rnd, rnd.nextInt(round < 5 ? 3 : 2000));
            int[] b = sortedRandom(rnd, rnd.nextInt(round < 5 ? 3 : 40));
            int[] both = Arrays.copyOf(a, a.length + b.length);
            System.arraycopy(b, 0, both, a.length, b.length);
            Arrays.sort(both);
            assertThat(WalkingTest.merge(a, b)).as("round %d", round).isEqualTo(both);
            assertThat(WalkingTest.merge(b, a)).isEqualTo(both);
        }
    }

    /** n ascending ticks with repeats (a step's maximum and minimum may share one with an orphan). */
    private static int[] sortedRandom(Random rnd, int n) {
        int[] v = new int[n];
        int t = rnd.nextInt(100);
        for (int i = 0; i < n; i++) {
            t += rnd.nextInt(4);
            v[i] = t;
        }
        return v;
    }
}
