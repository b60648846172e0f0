package org.netconsole.listener.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.listener.ListenerCli.cli;

import org.junit.jupiter.api.Test;
import org.netconsole.listener.ListenerCli.Run;

/** The listener's bad option values: one line naming the option, exit 2 (issue 14 item 8, issue 16 section 3). */
class ListenerOptionsTest {
    private static final String SOURCE = "serial@/dev/netconsole-no-such-port";

    static void refused(Run r, String prefix, String... contains) {
        assertThat(r.exit()).as(r.err()).isEqualTo(2);
        assertThat(r.err().strip().lines()).as(r.err()).hasSize(1);
        assertThat(r.err()).startsWith(prefix).doesNotContain("Exception");
        for (String c : contains) {
            assertThat(r.err()).contains(c);
        }
    }

    @Test
    void controlValuesNameTheirOption() {
        refused(cli("control", "restart", "--node", "abc", "--source", SOURCE), "restart: --node: ", "'abc'", "all");
        refused(cli("control", "restart", "--node", "12000", "--source", SOURCE), "restart: --node: ", "0..9999");
        refused(
                cli("control", "nav-reset", "--navmote", "8001", "--start", "0,0", "--source", SOURCE),
                "nav-reset: --navmote: ",
                "did you mean 0x8001?");
        refused(
                cli("control", "nav-reset", "--navmote", "0x8001", "--start", "1;2", "--source", SOURCE),
                "nav-reset: --start: ",
                "E,N");
        refused(
                cli("control", "nav-reset", "--navmote", "0x8001", "--start", "4000,0", "--source", SOURCE),
                "nav-reset: --start: ",
                "3276.7 m");
        refused(
                cli("control", "rf-power", "--node", "101", "--pa", "0x100", "--source", SOURCE),
                "rf-power: --pa: ",
                "0x100",
                "0x01..0xFF");
        refused(
                cli("control", "restart", "--node", "101", "--ack-wait", "0", "--source", SOURCE),
                "restart: --ack-wait: ",
                "0");
        refused(
                cli("control", "restart", "--node", "101", "--resends", "-1", "--source", SOURCE),
                "restart: --resends: ",
                "-1");
        refused(
                cli("control", "restart", "--node", "101", "--dialect", "tinyos9", "--source", SOURCE),
                "restart: --dialect: ",
                "tinyos9");
        refused(cli("control", "restart", "--node", "101", "--source", "bogus@x"), "restart: --source: ", "bogus");
    }

    @Test
    void theOldSpellingsStillRead() {
        // parsed, then the missing port fails: exit 2 from the link, not from the option
        Run r = cli("control", "nav-reset", "--navmote", "32769", "--start", " 12.5 , -3 ", "--source", SOURCE);
        assertThat(r.err()).doesNotContain("--navmote").doesNotContain("--start");
        Run all = cli("control", "rf-power", "--node", "ALL", "--pa", "0x0F", "--yes", "--source", SOURCE);
        assertThat(all.err()).doesNotContain("--node").doesNotContain("--pa");
    }

    @Test
    void inputFilesAreNamedWithTheReason() {
        refused(cli("stats", "/nonexistent/netconsole.uart"), "stats: /nonexistent/netconsole.uart: no such file");
        refused(cli("compare", "/", "/nonexistent"), "compare: /: is a directory, not a file");
        refused(
                cli("--deployment", "/nonexistent/dep.json"),
                "listener: --deployment: /nonexistent/dep.json: no such file");
    }
}
