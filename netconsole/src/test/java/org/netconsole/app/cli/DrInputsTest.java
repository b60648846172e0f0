package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.dump.MixedCapture;

/**
 * The sessions a capture's lines make are the same whether they go from the frames' bytes to the reassembler
 * ({@code process} without a report) or through a record per packet (with the report's tap): every kind of line,
 * malformed payloads, unknown types, copies and conflicts, several NavMotes and sessions.
 */
class DrInputsTest {

    @Property(tries = 30)
    void linesFromTheFramesBytesMakeTheSessionsRecordsMake(
            @ForAll long seed, @ForAll @IntRange(min = 1, max = 60000) int size) throws Exception {
        Path file = Files.createTempFile("drinputs-", ".uart");
        try {
            byte[] capture = MixedCapture.capture(size, seed);
            // twice: each line again, as a NetMote that relays a dump twice sends it
            Files.write(file, concat(capture, capture));
            Object viaRecords = loaded(file, true);
            Object viaBytes = loaded(file, false);
            assertThat(viaBytes).isEqualTo(viaRecords);
        } finally {
            Files.delete(file);
        }
    }

    /** What a load gives, comparable: its sessions' contents and summaries, or its one-line error. */
    private static Object loaded(Path file, boolean tap) {
        try {
            DrInputs.Loaded l =
                    tap ? DrInputs.load(List.of(file), null, (f, p) -> {}) : DrInputs.load(List.of(file), null);
            return List.of(l.sessions().stream().map(DrInputsTest::contents).toList(), l.summaries(), l.exfil());
        } catch (Cli.UserException e) {
            return e.getMessage();
        }
    }

    private static List<Object> contents(SessionLines s) {
        return List.of(s.key(), s.lines(), java.util.Arrays.toString(s.seq()), s.report());
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] c = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        return c;
    }
}
