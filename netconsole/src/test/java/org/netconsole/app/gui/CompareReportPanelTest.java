package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.io.CompareReportJson;
import org.netconsole.app.io.CompareReportJson.Report;
import org.netconsole.app.model.SessionSummary.Range;
import org.netconsole.toolkit.EdtWatchdog;

/**
 * The Listener's compare report in the Data view, on a hand-written fixture that follows
 * docs/LISTENER.md ("--json") field by field; no display needed.
 */
@org.junit.jupiter.api.extension.ExtendWith(EdtWatchdog.class)
class CompareReportPanelTest {
    @TempDir
    Path dir;

    static Path fixture() throws Exception {
        return Path.of(
                CompareReportPanelTest.class.getResource("/compare/report.json").toURI());
    }

    @Test
    void readsEveryDocumentedField() throws Exception {
        Report r = CompareReportJson.read(fixture());
        assertThat(r.listener().file()).isEqualTo("listener.uart");
        assertThat(r.relay().used()).isEqualTo(527);
        assertThat(r.exitStatus()).isEqualTo(1);
        assertThat(r.anyMissing()).isTrue();
        assertThat(r.sessions()).hasSize(3);
        var s = r.sessions().get(0);
        assertThat(s.navmote()).isEqualTo(0x8001);
        assertThat(s.missing()).containsExactly(new Range(1, 1), new Range(13, 52), new Range(74, 74));
        assertThat(CompareReportJson.total(s.missing())).isEqualTo(s.missingCount());
        assertThat(s.duplicates()).containsExactly(2L, 3L, 10L);
        assertThat(s.mismatches().get(0).origins()).containsExactly(101);
        assertThat(s.byNetMote().keySet()).containsExactly(101, 201);
        assertThat(s.byNetMote().get(101).missingRanges()).isEqualTo(s.missing());
        assertThat(r.sessions().get(1).listenerHeard()).isFalse();
        // the totals the fixture states agree with its sessions
        assertThat(r.sessions().stream().mapToLong(x -> x.missingCount()).sum())
                .isEqualTo(r.totals().missing());
        assertThat(r.sessions().stream().mapToLong(x -> x.received()).sum())
                .isEqualTo(r.totals().received());
    }

    @Test
    void showsSessionsDetailsAndThePerNetMoteBreakdown() throws Exception {
        Report r = CompareReportJson.read(fixture());
        CompareReportPanel p = EdtWatchdog.exempt("building the panel", CompareReportPanel::new);
        SwingUtilities.invokeAndWait(() -> {
            p.show(r);
            assertThat(p.verdictText())
                    .startsWith("42 lines missing")
                    .contains("649 downloaded, 622 received")
                    .contains("3 duplicated")
                    .contains("1 mismatched")
                    .contains("3 sessions");
            assertThat(p.inputsText())
                    .isEqualTo("listener listener.uart (capture, 1262 of 1310 packets used)  ·  "
                            + "relay capture.uart (capture, 527 of 702 packets used)");
            var t = p.sessionTable();
            assertThat(t.getRowCount()).isEqualTo(3);
            assertThat(t.getValueAt(0, 0)).isEqualTo("0x8001");
            assertThat(t.getValueAt(0, 2)).isEqualTo(529L);
            assertThat(t.getValueAt(0, 3)).isEqualTo(487L);
            assertThat(t.getValueAt(0, 4)).isEqualTo(42L);
            assertThat(t.getValueAt(0, 5)).isEqualTo(3L);
            assertThat(t.getValueAt(0, 6)).isEqualTo(1L);
            assertThat(t.getValueAt(0, 7)).isEqualTo("1, 13-52, 74");
            assertThat(p.detailsText())
                    .contains("missing      42 lines: 1, 13-52, 74")
                    .contains("3 of them: no ack heard")
                    .contains("duplicated   3 lines: 2, 3, 10")
                    .contains("line 84 sent 4dd800009dffa5ff4a0476f5fbfce10f")
                    .contains("from [101]");
            assertThat(p.netmoteTable().getRowCount()).isEqualTo(2);
            assertThat(p.netmoteTable().getModel().getValueAt(0, 0)).isEqualTo(101);
            assertThat(p.netmoteTable().getModel().getValueAt(0, 3)).isEqualTo(42L);
            assertThat(p.netmoteTable().getModel().getValueAt(0, 4)).isEqualTo("1, 13-52, 74");
            // the relay-only session
            t.setRowSelectionInterval(1, 1);
            assertThat(p.detailsText())
                    .contains("only the relay side knows this session")
                    .contains("missing      none");
            assertThat(p.netmoteTable().getModel().getValueAt(0, 2)).isEqualTo(15L);
            t.setRowSelectionInterval(2, 2);
            assertThat(p.detailsText()).contains("unheard      2 lines: 40-41").contains("not acked    1 line: 120");
        });
    }

    @Test
    void aFileThatIsNotAReportSaysWhatIsWrongInOneLine() throws Exception {
        Path notJson = Files.writeString(dir.resolve("a.json"), "{\"sessions\": [");
        assertThatThrownBy(() -> CompareReportJson.read(notJson))
                .isInstanceOf(CompareReportJson.BadReportException.class)
                .hasMessageStartingWith(notJson + ": not JSON");
        Path stats = Files.writeString(dir.resolve("stats.json"), "{\"sessions\": []}");
        assertThatThrownBy(() -> CompareReportJson.read(stats))
                .hasMessage(stats + ": not a listener compare report: no 'totals'");
        String bad = Files.readString(fixture()).replace("[13, 52]", "[52, 13]");
        Path badRange = Files.writeString(dir.resolve("bad.json"), bad);
        assertThatThrownBy(() -> CompareReportJson.read(badRange))
                .hasMessageContaining("[52,13], not a [from, to] range")
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }
}
