package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** The detector state's plumbing: its int list of accepted candidates and its order statistic. */
class CandidatesTest {
    @Test
    void growsKeepsOrderAndSetsAsAList() {
        IntList l = new IntList(1);
        assertThat(l.isEmpty()).isTrue();
        for (int i = 0; i < 1000; i++) {
            l.add(3 * i);
        }
        assertThat(l.size()).isEqualTo(1000);
        assertThat(l.get(0)).isZero();
        assertThat(l.get(999)).isEqualTo(2997);
        assertThat(l.set(10, -1)).isEqualTo(30);
        assertThat(l.get(10)).isEqualTo(-1);
        assertThatThrownBy(() -> l.get(1000)).isInstanceOf(IndexOutOfBoundsException.class);
        assertThatThrownBy(() -> l.set(-1, 0)).isInstanceOf(IndexOutOfBoundsException.class);
    }

    @Test
    void indicesAreTheSetFlagsInOrder() {
        IntList l = Candidates.indices(new boolean[] {false, true, true, false, true});
        assertThat(l.size()).isEqualTo(3);
        assertThat(new int[] {l.get(0), l.get(1), l.get(2)}).containsExactly(1, 2, 4);
        assertThat(Candidates.indices(new boolean[0]).isEmpty()).isTrue();
    }

    @Test
    void kthIsTheSortedArraysEntry() {
        java.util.Random r = new java.util.Random(7);
        for (int trial = 0; trial < 300; trial++) {
            int n = 1 + r.nextInt(200);
            int spread = trial % 3 == 0 ? 1 << 20 : 1 + r.nextInt(100); // counted, and sorted beyond 2^16
            int[] v = r.ints(n, -spread / 2, spread / 2 + 1).toArray();
            int[] sorted = v.clone();
            java.util.Arrays.sort(sorted);
            int k = r.nextInt(n);
            assertThat(Candidates.kth(v.clone(), n, k)).isEqualTo(sorted[k]);
        }
    }
}
