package org.netconsole.link.compare;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.reassembly.SessionKey;

/** The compare text: counts of one in the singular (issue 15 section 5: "1 lines"). */
class ReportTextTest {
    @Test
    void aCountOfOneIsSingular() {
        SessionComparison s = new SessionComparison(
                new SessionKey(0x8001, 1),
                10,
                10,
                9,
                1,
                List.of(new SeqRange(4, 4)),
                0,
                List.of(),
                List.of(7L),
                Map.of(7L, 2),
                List.of(),
                List.of(),
                List.of(new SeqRange(8, 8)),
                List.of(),
                List.of(),
                Map.of(),
                true,
                true);
        String text = ReportText.format(new CompareReport(
                new CompareReport.InputSummary("l.uart", "capture", 1, 1),
                new CompareReport.InputSummary("r.uart", "capture", 1, 1),
                List.of(s)));
        assertThat(text)
                .doesNotContain("1 lines")
                .doesNotContain("1 packets")
                .doesNotContain("1 copies")
                .contains("missing      1 line: 4")
                .contains("duplicates   1 line: 7")
                .contains("(1 copy)")
                .contains("unverified   1 line received")
                .contains("l.uart (capture, 1 packet, 1 dump packet)")
                .endsWith("1 line missing\n");
    }
}
