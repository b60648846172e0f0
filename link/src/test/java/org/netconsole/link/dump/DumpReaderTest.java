package org.netconsole.link.dump;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.RawFrame;
import org.netconsole.link.record.RecordingGap;

/** The JSON Lines dump reader: found by more than its first line, strict, and checked by its CRC. */
class DumpReaderTest {
    @TempDir
    Path dir;

    static ReceivedPacket exfil(int seq, long offset, long tUs) {
        Packet p = Packet.tinyos1(
                0x34,
                0,
                0x7D,
                new Message.Exfil(
                                201,
                                0x8001,
                                2,
                                3,
                                seq,
                                new Line.Sample(Line.SampleKind.MAX, 4242 + seq, -12, 30, 870, 52, -34, 4084))
                        .encodePayload());
        return new ReceivedPacket(offset, tUs, Frame.Kind.PACKET, -1, p, MessageCodec.decode(p));
    }

    static String line(ReceivedPacket rp) throws Exception {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (JsonGenerator g = new JsonFactory().createGenerator(b, JsonEncoding.UTF8)) {
            DumpFormat.write(g, rp);
        }
        return b.toString(StandardCharsets.UTF_8);
    }

    /** A line as a dump written before the crc existed. */
    static String oldLine(ReceivedPacket rp) throws Exception {
        return line(rp).replaceFirst(",\"crc\":\"[0-9a-f]{8}\"", "");
    }

    private Path dump(String content) throws Exception {
        return Files.writeString(dir.resolve("d.jsonl"), content);
    }

    @Test
    void aDumpWithAByteOrderMarkIsReadWhole() throws Exception {
        Path d = Files.write(
                dir.resolve("bom.jsonl"),
                ("\uFEFF" + line(exfil(1, 0, 0)) + "\n" + line(exfil(2, 34, 0)) + "\n")
                        .getBytes(StandardCharsets.UTF_8));
        List<ReceivedPacket> got = new ArrayList<>();
        PacketInput.Summary s = PacketInput.read(d, got::add);
        assertThat(s.format()).isEqualTo(PacketInput.Format.JSONL);
        assertThat(got).hasSize(2);
        assertThat(s.badLines()).isZero();
    }

    @Test
    void aDumpWhoseFirstLineIsDamagedIsStillADump() throws Exception {
        String first = line(exfil(1, 0, 0));
        Path d = dump(first.substring(0, 40) + "\n" + line(exfil(2, 34, 0)) + "\n" + line(exfil(3, 68, 0)) + "\n");
        List<ReceivedPacket> got = new ArrayList<>();
        PacketInput.Summary s = PacketInput.read(d, got::add);
        assertThat(s.format()).isEqualTo(PacketInput.Format.JSONL);
        assertThat(got).extracting(ReceivedPacket::offset).containsExactly(34L, 68L);
        assertThat(s.badLineReasons()).isEqualTo(Map.of("not JSON", 1L));
    }

    @Test
    void leniencyIsGoneAndRejectsAreCountedByReason() throws Exception {
        String good = line(exfil(1, 0, 0));
        String old = oldLine(exfil(2, 34, 0));
        List<String> bad = List.of(
                old.replace("\"am\":52", "\"am\":52.7"),
                old.replace("\"offset\":34", "\"offset\":\"x\""),
                old.replace("\"offset\":34", "\"offset\":1234567890123456789012345678901234567890"),
                old.replace("\"offset\":34", "\"offset\":-3"),
                old + " {\"x\":1}",
                old + "garbage",
                old.replace("\"dest\":0", "\"dest\":\"0\""),
                old.replace("\"group\":125", "\"group\":300"),
                old.replace("\"dialect\":\"tinyos1\"", "\"dialect\":\"tinyos3\""),
                old.replace("\"payload\":\"c9", "\"payload\":\"z9"),
                old.replace("{\"offset\"", "{\"offsat\""),
                old.replace("\"am\":52", "\"am\":52,\"am\":52"),
                good.replace("\"offset\":0", "\"offset\":1"),
                "[1,2,3]");
        StringBuilder content = new StringBuilder(good).append('\n').append(old).append('\n');
        bad.forEach(b -> content.append(b).append('\n'));
        List<ReceivedPacket> got = new ArrayList<>();
        PacketInput.Summary s = PacketInput.read(dump(content.toString()), got::add);
        assertThat(got).extracting(ReceivedPacket::offset).containsExactly(0L, 34L); // with and without a crc
        assertThat(s.badLines()).isEqualTo(bad.size());
        assertThat(s.badLineReasons())
                .containsEntry("bad am", 1L)
                .containsEntry("bad offset", 3L)
                .containsEntry("trailing data", 2L)
                .containsEntry("bad dest", 1L)
                .containsEntry("bad group", 1L)
                .containsEntry("bad dialect", 1L)
                .containsEntry("bad payload", 1L)
                .containsEntry("unknown key", 1L)
                .containsEntry("duplicate key", 1L)
                .containsEntry("crc mismatch", 1L)
                .containsEntry("not an object", 1L);
    }

    @Test
    void everySingleBitFlipOfALineWithACrcIsRejectedOrChangesNothingRead() throws Exception {
        ReceivedPacket rp = exfil(7, 123_456, 1_765_000_000_123_456L);
        byte[] line = line(rp).getBytes(StandardCharsets.UTF_8);
        DumpLineReader reader = new DumpLineReader();
        int accepted = 0;
        int changed = 0;
        for (int bit = 0; bit < line.length * 8; bit++) {
            byte[] b = line.clone();
            b[bit / 8] ^= (byte) (1 << (bit % 8));
            DumpLineReader.Result r = reader.read(b, 0, b.length);
            if (r.packet() != null) {
                accepted++;
                ReceivedPacket q = r.packet();
                if (!(q.packet().equals(rp.packet())
                        && q.offset() == rp.offset()
                        && q.timeMicros() == rp.timeMicros()
                        && q.kind() == rp.kind()
                        && q.token() == rp.token())) {
                    changed++;
                }
            }
        }
        assertThat(changed)
                .as("flips read as a different packet, of %d accepted", accepted)
                .isZero();
        assertThat(reader.read(line, 0, line.length).packet().packet()).isEqualTo(rp.packet());
    }

    @Test
    void aRawFrameLineIsReadStrictlyAndCheckedByItsCrc() {
        RawFrame f = new RawFrame(
                1234,
                1_765_000_000_000_001L,
                HexFormat.of().parseHex("4501ffff000002220601"),
                "dispatch byte 0x01 is not an AM packet (0x00)");
        AsciiBuffer b = new AsciiBuffer(64);
        DumpFormat.append(b, f);
        String line = b.toString();
        DumpLineReader reader = new DumpLineReader();
        assertThat(reader.read(line).raw()).isEqualTo(f);
        byte[] bytes = line.getBytes(StandardCharsets.UTF_8);
        int changed = 0;
        for (int bit = 0; bit < bytes.length * 8; bit++) {
            byte[] x = bytes.clone();
            x[bit / 8] ^= (byte) (1 << (bit % 8));
            RawFrame q = reader.read(x, 0, x.length).raw();
            if (q != null
                    && !(q.offset() == f.offset()
                            && q.timeMicros() == f.timeMicros()
                            && Arrays.equals(q.content(), f.content()))) {
                changed++;
            }
        }
        assertThat(changed).as("flips read as another frame").isZero();
        assertThat(reader.read(line.replace("tinyos2", "tinyos1")).rejected()).isEqualTo("bad dialect");
        assertThat(reader.read(line.replace(",\"error\"", ",\"am\":1,\"error\""))
                        .rejected())
                .isEqualTo("packet key in a frame line");
        assertThat(reader.read(line.replace("4501ffff000002220601", "")).rejected())
                .isEqualTo("bad frame");
        assertThat(reader.read(line.replaceFirst(",\"error\":\"[^\"]*\"", "")).rejected())
                .isEqualTo("missing error");
        // an unknown protocol byte names no dialect
        RawFrame unknown = new RawFrame(0, 0, new byte[] {(byte) 0xFF, 0x42}, "unknown protocol byte 0xff");
        b.reset();
        DumpFormat.append(b, unknown);
        assertThat(b.toString()).contains("\"dialect\":null");
        assertThat(reader.read(b.toString()).raw()).isEqualTo(unknown);
    }

    @Test
    void gapRecordsAreReportedNotCountedAsBad() throws Exception {
        RecordingGap gap = new RecordingGap(-1, 1_000_000, 2_000_000, 61_234, 1_988, "No space left on device");
        Path d = dump(line(exfil(1, 0, 0)) + "\n" + gap.toJsonLine() + "\n" + line(exfil(2, 34, 0)) + "\n");
        PacketInput.Summary s = PacketInput.read(d, p -> {});
        assertThat(s.packets()).isEqualTo(2);
        assertThat(s.badLines()).isZero();
        assertThat(s.gaps()).containsExactly(gap);
        // a capture's holes come from its sidecar
        Path cap = Files.write(
                dir.resolve("capture.uart"),
                org.netconsole.core.wire.FrameEncoder.encode(exfil(1, 0, 0).packet()));
        RecordingGap hole = new RecordingGap(0, 1, 2, 3400, -1, "No space left on device");
        Files.writeString(dir.resolve("capture.uart.gaps"), hole.toJsonLine() + "\n");
        assertThat(PacketInput.read(cap, p -> {}).gaps()).containsExactly(hole);
    }

    @Test
    void aCaptureStartingWithABraceLineIsNotADump() throws Exception {
        byte[] frame =
                org.netconsole.core.wire.FrameEncoder.encode(exfil(1, 0, 0).packet());
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        b.writeBytes("{\"hello\":1}\n".getBytes(StandardCharsets.UTF_8));
        for (int i = 0; i < 20; i++) {
            b.writeBytes(frame);
        }
        Path cap = Files.write(dir.resolve("c.uart"), b.toByteArray());
        assertThat(PacketInput.detect(cap)).isEqualTo(PacketInput.Format.CAPTURE);
        assertThat(PacketInput.read(cap, p -> {}).packets()).isEqualTo(20);
    }

    @Test
    void aFrameBeforeADumpsLinesIsWeighedAgainstThemNotDecidingAlone() throws Exception {
        // detect stops decoding at a capture's first frame only while no dump line is valid
        byte[] frame =
                org.netconsole.core.wire.FrameEncoder.encode(exfil(1, 0, 0).packet());
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        b.writeBytes(frame);
        b.writeBytes("\n".getBytes(StandardCharsets.UTF_8));
        for (int i = 0; i < 3; i++) {
            b.writeBytes((line(exfil(i, 34L * i, 0)) + "\n").getBytes(StandardCharsets.UTF_8));
        }
        assertThat(PacketInput.detect(Files.write(dir.resolve("d.jsonl"), b.toByteArray())))
                .isEqualTo(PacketInput.Format.JSONL);
        for (int i = 0; i < 3; i++) { // more frames than valid lines: a capture
            b.writeBytes(frame);
        }
        assertThat(PacketInput.detect(Files.write(dir.resolve("c.uart"), b.toByteArray())))
                .isEqualTo(PacketInput.Format.CAPTURE);
    }
}
