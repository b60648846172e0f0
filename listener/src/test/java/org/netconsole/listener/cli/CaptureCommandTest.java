package org.netconsole.listener.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.listener.ListenerCli.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.listener.ListenerCli.Run;
import org.netconsole.listener.field.ProtocolField;

class CaptureCommandTest {
    @TempDir
    Path dir;

    @Test
    void recordsEveryByteAndEveryPacketAndPrintsTheSessionStatistics() throws Exception {
        ProtocolField.Result f = ProtocolField.run(new ProtocolField.Params(
                3, 400, 0, 0x8001, 4, List.of(101, 102), 0.05, 0.05, 2, true, 0, 0, 0, 0, 0, 0.02, 0, false));
        Path in = Files.write(dir.resolve("listener.uart"), f.listenerCapture());
        Run r = cli(
                "capture", "--source", "file:" + in, "--out", dir.resolve("rec").toString(), "--seconds", "60");
        assertThat(r.exit()).as(r.err()).isZero();
        Path folder;
        try (Stream<Path> s = Files.list(dir.resolve("rec"))) {
            folder = s.findFirst().orElseThrow();
        }
        assertThat(Files.readAllBytes(folder.resolve("capture.uart"))).isEqualTo(f.listenerCapture());
        long packets = PacketInput.read(in, p -> {}).packets();
        assertThat(Files.readAllLines(folder.resolve("packets.jsonl"))).hasSize((int) packets);
        assertThat(r.out().lines().count()).isEqualTo(packets); // one line per packet heard
        assertThat(r.err()).contains("NavMote 0x8001 session 4: offered").contains("acknowledged by NetMote 101");
        Run stats = cli("stats", folder.resolve("packets.jsonl").toString());
        assertThat(stats.exit()).isZero();
        assertThat(r.err()).contains(stats.out().lines().skip(1).findFirst().orElseThrow());
    }

    @Test
    void badSourcesAreOneLine() {
        for (String[] args : List.of(
                new String[] {"capture", "--source", "bogus@x"},
                new String[] {"capture", "--source", dir.resolve("none.uart").toString()},
                new String[] {"capture", "--source", "serial@" + dir.resolve("nope") + ":57600", "--out", dir.toString()
                },
                new String[] {"stats", dir.resolve("none").toString()})) {
            Run r = cli(args);
            // a port that cannot be opened is 1, as in the gateway; bad input 2 (README "Exit status")
            assertThat(r.exit())
                    .as(String.join(" ", args) + r.err())
                    .isEqualTo(args.length > 2 && args[2].startsWith("serial@") ? 1 : 2);
            assertThat(r.err()).doesNotContain("Exception").doesNotContain("\tat ");
            assertThat(r.err().lines().count()).as(r.err()).isBetween(1L, 2L);
        }
    }
}
