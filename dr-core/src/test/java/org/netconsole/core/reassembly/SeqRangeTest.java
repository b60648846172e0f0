package org.netconsole.core.reassembly;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;

class SeqRangeTest {
    @Test
    void runsSplitAtEveryGapAndKeepSingletons() {
        List<SeqRange> r = SeqRange.runs(new TreeSet<>(List.of(0L, 1L, 2L, 5L, 7L, 8L)));
        assertThat(r).containsExactly(new SeqRange(0, 2), new SeqRange(5, 5), new SeqRange(7, 8));
        assertThat(SeqRange.total(r)).isEqualTo(6);
        assertThat(SeqRange.runs(List.of())).isEmpty();
    }

    @Test
    void shortTextForReports() {
        assertThat(new SeqRange(65_531, 65_545)).hasToString("65531-65545");
        assertThat(new SeqRange(9, 9)).hasToString("9");
    }

    @Test
    void emptyRangeIsRejected() {
        assertThatThrownBy(() -> new SeqRange(4, 3)).isInstanceOf(IllegalArgumentException.class);
    }
}
