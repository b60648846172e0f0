package org.netconsole.link.dump;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.cli.DecodeCommandTest;
import org.netconsole.app.cli.DecodeCommandTest.Run;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.FrameEncoder;

/**
 * The byte writer behind `decode` and the recorder prints what the Jackson generator it replaced
 * printed, byte for byte, {@code crc} included (the golden files were written by that code:
 * DumpFormat.write on a JsonGenerator, as of the merge of the crc), and the raw-frame and TinyOS
 * Listen formats.
 */
class DumpFormatTest {
    @TempDir
    Path dir;

    static Run decode(String... args) {
        return DecodeCommandTest.decode(args);
    }

    static String resource(String name) throws Exception {
        try (InputStream in = DumpFormatTest.class.getResourceAsStream(name)) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    @Test
    void everyMessageTypeDecodesToTheBytesTheJacksonWriterWrote() throws Exception {
        Path cap = dir.resolve("every.uart");
        Files.write(cap, EveryMessageCapture.capture());
        Run r = decode(cap.toString());
        assertThat(r.code()).isZero();
        assertThat(r.out()).isEqualTo(resource("every.jsonl"));
    }

    @Test
    void inBlocksOnThreadsAndOnOneThreadTheBytesAreTheGoldenOnes() throws Exception {
        Path cap = dir.resolve("every.uart");
        Files.write(cap, EveryMessageCapture.capture());
        ByteArrayOutputStream blocks = new ByteArrayOutputStream();
        CaptureBlocks.decode(cap, 3, DumpFormat.LINES, blocks, 1000, 3000);
        AsciiBuffer one = new AsciiBuffer(1 << 16);
        PacketInput.read(cap, p -> DumpFormat.LINES.packet(one, p), f -> DumpFormat.LINES.raw(one, f), n -> {});
        assertThat(blocks.toString(StandardCharsets.UTF_8)).isEqualTo(resource("every.jsonl"));
        assertThat(one.toString()).isEqualTo(resource("every.jsonl"));
    }

    @Test
    void aDumpWithTimesDecodesToItselfAsBefore() throws Exception {
        Path in = dir.resolve("every-in.jsonl");
        String dump = resource("every-in.jsonl");
        Files.writeString(in, dump);
        Run r = decode(in.toString());
        assertThat(r.code()).isZero();
        assertThat(r.out()).isEqualTo(dump).contains("\"t_us\":1765000001234567");
    }

    @Test
    void aDumpWithoutCrcsDecodesWithTheCrcsAdded() throws Exception {
        String dump = resource("every-in.jsonl");
        Path old = Files.writeString(dir.resolve("old.jsonl"), dump.replaceAll(",\"crc\":\"[0-9a-f]{8}\"", ""));
        assertThat(Files.readString(old)).doesNotContain("crc");
        Run r = decode(old.toString());
        assertThat(r.code()).isZero();
        assertThat(r.out()).isEqualTo(dump);
    }

    @Test
    void theRecordersLineIsTheSameBytes() throws Exception {
        List<ReceivedPacket> packets = new ArrayList<>();
        PacketDecoder d = new PacketDecoder(packets::add);
        byte[] cap = EveryMessageCapture.capture();
        d.onBytes(cap, 0, cap.length, 1_765_000_000_000_000L);
        JsonFactory json = new JsonFactory();
        for (ReceivedPacket p : packets) {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            try (JsonGenerator g = json.createGenerator(out)) {
                DumpFormat.write(g, p);
            }
            AsciiBuffer b = new AsciiBuffer(64);
            DumpFormat.append(b, p);
            assertThat(out.toString(StandardCharsets.UTF_8))
                    .isEqualTo(b.toString())
                    .contains("\"t_us\":");
        }
    }

    @Test
    void stringsAreEscapedAsJacksonEscapesThem() throws Exception {
        SplittableRandom rnd = new SplittableRandom(5);
        JsonFactory json = new JsonFactory();
        for (int i = 0; i < 2000; i++) {
            StringBuilder s = new StringBuilder();
            for (int k = rnd.nextInt(12); k > 0; k--) {
                int kind = rnd.nextInt(5);
                s.append(
                        switch (kind) {
                            case 0 -> (char) rnd.nextInt(0x20);
                            case 1 -> "\"\\/".charAt(rnd.nextInt(3));
                            case 2 -> (char) rnd.nextInt(0x80, 0x800);
                            case 3 -> (char) rnd.nextInt(0x20, 0x80);
                            default -> "\u00e9\u20ac".charAt(rnd.nextInt(2));
                        });
            }
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            try (JsonGenerator g = json.createGenerator(out)) {
                g.writeString(s.toString());
            }
            assertThat(new AsciiBuffer(4).appendJsonString(s.toString()).toByteArray())
                    .as("%s", s)
                    .isEqualTo(out.toByteArray());
        }
    }

    @Test
    void numbersAreWrittenAsLongToStringWritesThem() {
        SplittableRandom rnd = new SplittableRandom(9);
        List<Long> values = new ArrayList<>(List.of(
                0L,
                9L,
                10L,
                99L,
                100L,
                -1L,
                -10L,
                Long.MAX_VALUE,
                Long.MIN_VALUE,
                999_999_999_999_999_999L,
                1_000_000_000_000_000_000L));
        for (int i = 0; i < 5000; i++) {
            values.add(rnd.nextLong() >> rnd.nextInt(64));
        }
        long p = 1;
        for (int digits = 1; digits <= 19; digits++, p *= 10) { // each digit count, on both sides
            values.addAll(List.of(p - 1, p, p + 1, -p + 1, -p, -p - 1));
        }
        values.addAll(List.of((long) Integer.MAX_VALUE, (long) Integer.MIN_VALUE, Integer.MAX_VALUE + 1L));
        for (long v : values) {
            assertThat(new AsciiBuffer(1).append(v).toString()).isEqualTo(Long.toString(v));
        }
    }

    @Test
    void aFrameThatIsNotAPacketGetsARawLineThatReadingBackSkips() throws Exception {
        byte[] good = FrameEncoder.frame(HexFormat.of().parseHex("42ffff0a22023412"), b -> false);
        byte[] notAm = FrameEncoder.frame(HexFormat.of().parseHex("4501ffff000002220601"), b -> false);
        byte[] longTosMsg = new byte[1 + 5 + 30];
        longTosMsg[0] = 0x42;
        longTosMsg[5] = 30;
        Path cap = dir.resolve("raw.uart");
        Files.write(cap, concat(good, notAm, FrameEncoder.frame(longTosMsg, b -> false)));
        Run r = decode(cap.toString());
        assertThat(r.code()).isZero();
        String[] lines = r.out().split("\n");
        assertThat(lines).hasSize(3);
        assertThat(lines[1])
                .isEqualTo("{\"offset\":" + good.length + ",\"dialect\":\"tinyos2\","
                        + "\"frame\":\"4501ffff000002220601\",\"error\":\"dispatch byte 0x01 is not an AM packet (0x00)\","
                        + "\"crc\":\"" + crc(HexFormat.of().parseHex("4501ffff000002220601"), good.length, 0) + "\"}");
        assertThat(lines[2])
                .startsWith("{\"offset\":" + (good.length + notAm.length)
                        + ",\"dialect\":\"tinyos1\",\"frame\":\"42000000001e0000")
                .endsWith("\",\"error\":\"TOS_Msg of 30 data bytes, more than the 29 of PROTOCOL.md\",\"crc\":\""
                        + crc(longTosMsg, good.length + notAm.length, 0) + "\"}");
        assertThat(r.err())
                .contains("\"packets\":1,", "\"malformedFrames\":1,", "\"unknownProtocol\":1,", "\"rawFrames\":2}");
        // Reading the dump back: one packet, the raw lines counted as such, not as bad lines.
        Path dump = dir.resolve("raw.jsonl");
        Files.writeString(dump, r.out());
        PacketInput.Summary s = PacketInput.read(dump, p -> {});
        assertThat(s.packets()).isEqualTo(1);
        assertThat(s.rawFrames()).isEqualTo(2);
        assertThat(s.badLines()).isZero();
        // and `decode` of the dump gives the dump back, raw lines included
        Run again = decode(dump.toString());
        assertThat(again.code()).isZero();
        assertThat(again.out()).isEqualTo(r.out());
        assertThat(again.err()).contains("\"packets\":1,", "\"badDumpLines\":0,", "\"rawFrames\":2}");
        // a raw line whose bytes changed is rejected by its crc; one without a crc still reads
        Files.writeString(
                dump,
                lines[0] + "\n" + lines[1].replace("0601", "0602") + "\n"
                        + lines[2].replaceFirst(",\"crc\":\"[0-9a-f]{8}\"", "") + "\n");
        s = PacketInput.read(dump, p -> {});
        assertThat(s.rawFrames()).isEqualTo(1);
        assertThat(s.badLineReasons()).containsExactly(java.util.Map.entry("crc mismatch", 1L));
        // A capture of raw frames only is still a capture.
        Path onlyRaw = dir.resolve("only-raw.uart");
        Files.write(onlyRaw, notAm);
        assertThat(decode(onlyRaw.toString()).code()).isZero();
    }

    @Test
    void hexPrintsWhatTinyOsListenPrints() throws Exception {
        // PROTOCOL.md's examples, a packet with ack, an ack, a 2.x non-AM frame, a short and a long
        // TOS_Msg length field (TinyOS 1.x AbstractSource.check cuts or lowers it), an unknown protocol.
        byte[] v1 = HexFormat.of().parseHex("7e42ffff0a2202341272817e");
        byte[] v2 = HexFormat.of().parseHex("7e4500beef0000057d5d060102030405b68b7e");
        byte[] withAck =
                FrameEncoder.frame(HexFormat.of().parseHex("4109010034 7d 02 aabb".replace(" ", "")), b -> false);
        byte[] ack = FrameEncoder.frame(HexFormat.of().parseHex("4009"), b -> false);
        byte[] notAm = FrameEncoder.frame(HexFormat.of().parseHex("4501ffff000002220601"), b -> false);
        byte[] lengthTooSmall = FrameEncoder.frame(HexFormat.of().parseHex("420100347d01aabbcc"), b -> false);
        byte[] lengthTooBig = FrameEncoder.frame(HexFormat.of().parseHex("420100347d09aabb"), b -> false);
        byte[] unknown = FrameEncoder.frame(HexFormat.of().parseHex("ff42"), b -> false);
        Path cap = dir.resolve("listen.uart");
        Files.write(cap, concat(v1, v2, withAck, ack, notAm, lengthTooSmall, lengthTooBig, unknown));
        Run r = decode("--format", "hex", cap.toString());
        assertThat(r.code()).isZero();
        assertThat(r.out())
                .isEqualTo(String.join(
                        "\n",
                        "FF FF 0A 22 02 34 12 ",
                        "00 BE EF 00 00 05 7D 06 01 02 03 04 05 ",
                        "01 00 34 7D 02 AA BB ",
                        "01 FF FF 00 00 02 22 06 01 ",
                        "01 00 34 7D 01 AA ",
                        "01 00 34 7D 02 AA BB ",
                        ""));
    }

    @Test
    void hexOfADumpPrintsItsPackets() throws Exception {
        Path in = dir.resolve("every-in.jsonl");
        Files.writeString(in, resource("every-in.jsonl"));
        Path cap = dir.resolve("every.uart");
        Files.write(cap, EveryMessageCapture.capture());
        String fromDump = decode("--format", "hex", in.toString()).out();
        String fromCapture = decode("--format", "hex", cap.toString()).out();
        assertThat(fromDump.split("\n")).hasSize(120);
        assertThat(fromCapture).startsWith(fromDump);
    }

    @Test
    void anUnknownFormatIsABadArgument() {
        Run r = decode("--format", "xml", "x.uart");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).contains("--format: expected json or hex, not 'xml'");
    }

    /** The crc DUMP_FORMAT.md defines: CRC-32C of the frame content, then offset and t_us big-endian. */
    static String crc(byte[] content, long offset, long tUs) {
        java.util.zip.CRC32C c = new java.util.zip.CRC32C();
        c.update(content);
        c.update(java.nio.ByteBuffer.allocate(16).putLong(offset).putLong(tUs).array());
        return String.format("%08x", c.getValue());
    }

    static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            out.writeBytes(p);
        }
        return out.toByteArray();
    }
}
