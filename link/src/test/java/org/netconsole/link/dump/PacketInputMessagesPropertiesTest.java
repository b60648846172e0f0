package org.netconsole.link.dump;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Consumer;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageType;
import org.netconsole.core.msg.ReceivedPacket;

/**
 * A capture read without records ({@link PacketInput#readMessages}) has the summary of one read into records, and
 * hands over exactly the packets that decode to a typed message, in order, with their payload bytes: a malformed
 * payload or an unknown AM type is counted, never handed over.
 */
class PacketInputMessagesPropertiesTest {

    @Property(tries = 40)
    void readingWithoutRecordsHandsOverWhatTheRecordsHold(
            @ForAll long seed, @ForAll @IntRange(min = 1, max = 40000) int size) throws Exception {
        Path file = Files.createTempFile("messages-", ".uart");
        try {
            Files.write(file, MixedCapture.capture(size, seed));
            List<String> expected = new ArrayList<>();
            PacketInput.Summary records = PacketInput.read(file, rp -> {
                if (!(rp.message() instanceof Message.Malformed) && !(rp.message() instanceof Message.Raw)) {
                    expected.add(
                            rp.packet().am() + ":" + Arrays.toString(rp.packet().payload()));
                }
            });
            List<String> got = new ArrayList<>();
            Consumer<ReceivedPacket> noDump = rp -> {
                throw new AssertionError("a capture's packet as a record");
            };
            PacketInput.Summary views = PacketInput.readMessages(
                    file,
                    (v, type) -> {
                        assertThat(type).isSameAs(MessageType.of(v.am()));
                        byte[] payload =
                                Arrays.copyOfRange(v.bytes(), v.payloadStart(), v.payloadStart() + v.payloadLength());
                        got.add(v.am() + ":" + Arrays.toString(payload));
                    },
                    noDump,
                    n -> {});
            assertThat(views).isEqualTo(records);
            assertThat(got).isEqualTo(expected);
        } finally {
            Files.delete(file);
        }
    }

    @Property(tries = 10)
    void aDumpsPacketsAreRecordsAlready(@ForAll long seed) throws Exception {
        Path capture = Files.createTempFile("messages-", ".uart");
        Path dump = Files.createTempFile("messages-", ".jsonl");
        try {
            Files.write(capture, MixedCapture.capture(20000, seed));
            try (var out = Files.newOutputStream(dump)) {
                CaptureBlocks.decode(capture, 1, DumpFormat.LINES, out);
            }
            List<ReceivedPacket> expected = new ArrayList<>();
            PacketInput.Summary records = PacketInput.read(dump, expected::add);
            List<ReceivedPacket> got = new ArrayList<>();
            PacketInput.Summary s = PacketInput.readMessages(
                    dump,
                    (v, type) -> {
                        throw new AssertionError("a dump's packet as a view");
                    },
                    got::add,
                    n -> {});
            assertThat(s).isEqualTo(records);
            assertThat(got).isEqualTo(expected);
        } finally {
            Files.delete(capture);
            Files.delete(dump);
        }
    }
}
