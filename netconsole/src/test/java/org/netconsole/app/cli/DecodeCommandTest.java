package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.link.record.SessionRecorder;
import picocli.CommandLine;

public class DecodeCommandTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    /** A decode run: exit code, stdout, stderr. */
    public record Run(int code, String out, String err) {
        public List<JsonNode> lines() throws Exception {
            List<JsonNode> l = new ArrayList<>();
            for (String s : out.split("\n")) {
                if (!s.isBlank()) {
                    l.add(JSON.readTree(s));
                }
            }
            return l;
        }
    }

    /**
     * {@code decode ARGS} as the jar runs it ({@link Main#execute}: plain {@code decode FILE...}
     * without picocli), checked to give the same exit code, output and messages through picocli's
     * whole command line.
     */
    public static Run decode(String... files) {
        String[] args = new String[files.length + 1];
        args[0] = "decode";
        System.arraycopy(files, 0, args, 1, files.length);
        return bothPaths(args);
    }

    /** Runs {@code args} through {@link Main#execute} and through {@link Main#commandLine}; they must agree. */
    public static Run bothPaths(String... args) {
        Run jar = asTheJar(args);
        assertThat(jar)
                .as("%s as the jar runs it and through picocli", String.join(" ", args))
                .isEqualTo(throughPicocli(args));
        return jar;
    }

    /** As {@link Main#main} runs it, in process. */
    public static Run asTheJar(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.execute(args, new PrintWriter(out, true), new PrintWriter(err, true));
        return new Run(code, out.toString(), err.toString());
    }

    /** Through picocli's whole command line. */
    public static Run throughPicocli(String... args) {
        CommandLine cl = Main.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        return new Run(cl.execute(args), out.toString(), err.toString());
    }

    @Test
    void protocolExamplesDecodeWithOffsetsAndKeys() throws Exception {
        Path f = dir.resolve("ex.uart");
        Files.write(
                f,
                HexFormat.of()
                        .parseHex("7e42ffff0a2202341272817e" + "0102" + "7e4500beef0000057d5d060102030405b68b7e"));
        Run r = decode(f.toString());
        assertThat(r.code()).isZero();
        List<JsonNode> lines = r.lines();
        assertThat(lines).hasSize(2);
        JsonNode a = lines.get(0);
        assertThat(a.get("offset").asLong()).isZero();
        assertThat(a.get("dialect").asText()).isEqualTo("tinyos1");
        assertThat(a.get("am").asInt()).isEqualTo(0x0A);
        assertThat(a.get("dest").asInt()).isEqualTo(0xFFFF);
        assertThat(a.get("src").isNull()).isTrue();
        assertThat(a.get("group").asInt()).isEqualTo(0x22);
        assertThat(a.get("payload").asText()).isEqualTo("3412");
        assertThat(a.get("type").isNull()).isTrue();
        JsonNode b = lines.get(1);
        assertThat(b.get("offset").asLong()).isEqualTo(14);
        assertThat(b.get("dialect").asText()).isEqualTo("tinyos2");
        assertThat(b.get("src").asInt()).isZero();
        assertThat(b.get("group").asInt()).isEqualTo(0x7D);
        JsonNode counters = JSON.readTree(r.err().trim());
        assertThat(counters.get("packets").asInt()).isEqualTo(2);
        assertThat(counters.get("shortFrames").asInt()).isEqualTo(1); // the two noise bytes between the frames
    }

    @Test
    void exfilLineFieldsUseProtocolNames() throws Exception {
        Message.Exfil x = new Message.Exfil(
                201, 0x8001, 2, 3, 17, new Line.Sample(Line.SampleKind.MIN, 4242, -12, 30, 870, 2100, -310, 4020));
        Path f = dir.resolve("x.uart");
        Files.write(f, FrameEncoder.encode(Packet.tinyos1(x.am(), 0, 0x7D, x.encodePayload())));
        JsonNode n = decode(f.toString()).lines().get(0);
        assertThat(n.get("type").asText()).isEqualTo("EXFIL");
        JsonNode fields = n.get("fields");
        assertThat(fields.get("origin").asInt()).isEqualTo(201);
        assertThat(fields.get("navmote").asInt()).isEqualTo(0x8001);
        assertThat(fields.get("lineSeq").asInt()).isEqualTo(17);
        JsonNode line = fields.get("line");
        assertThat(line.get("kind").asText()).isEqualTo("m");
        assertThat(line.get("tick").asInt()).isEqualTo(4242);
        assertThat(line.get("az").asInt()).isEqualTo(870);
        assertThat(line.get("mz").asInt()).isEqualTo(4020);
    }

    @Test
    void dumpWrittenByTheRecorderDecodesToTheSamePackets() throws Exception {
        List<byte[]> frames = List.of(
                FrameEncoder.encode(Packet.tinyos1(
                        0x35,
                        0,
                        0x7D,
                        new Message.Telemetry(101, 0, 1, 15, 1, 99, 100, 0, 0, List.of()).encodePayload())),
                FrameEncoder.encode(Packet.tinyos2(
                        0x34,
                        0,
                        101,
                        0x7D,
                        new Message.Exfil(101, 0x8001, 1, 1, 0, new Line.Header(0, 0x8001, 3000, 0, 0, 5))
                                .encodePayload())));
        Path capture = dir.resolve("c.uart");
        Path rec = dir.resolve("rec");
        try (SessionRecorder recorder = new SessionRecorder(rec)) {
            PacketDecoder d = new PacketDecoder(recorder::onPacket);
            for (byte[] f : frames) {
                recorder.onBytes(f, 0, f.length);
                d.onBytes(f, 0, f.length, 1_000_000L);
                Files.write(
                        capture, f, java.nio.file.StandardOpenOption.CREATE, java.nio.file.StandardOpenOption.APPEND);
            }
        }
        assertThat(Files.readAllBytes(rec.resolve(SessionRecorder.CAPTURE_FILE)))
                .isEqualTo(Files.readAllBytes(capture));
        List<ReceivedPacket> fromCapture = new ArrayList<>();
        List<ReceivedPacket> fromDump = new ArrayList<>();
        PacketInput.read(capture, fromCapture::add);
        PacketInput.Summary s = PacketInput.read(rec.resolve(SessionRecorder.DUMP_FILE), fromDump::add);
        assertThat(s.format()).isEqualTo(PacketInput.Format.JSONL);
        assertThat(fromDump)
                .extracting(ReceivedPacket::packet)
                .containsExactlyElementsOf(
                        fromCapture.stream().map(ReceivedPacket::packet).toList());
        assertThat(fromDump).extracting(ReceivedPacket::timeMicros).containsOnly(1_000_000L);
        // and `decode` of the dump prints the same objects as `decode` of the capture (time, and the crc that
        // covers it, aside)
        List<JsonNode> a = decode(capture.toString()).lines();
        List<JsonNode> b =
                decode(rec.resolve(SessionRecorder.DUMP_FILE).toString()).lines();
        for (JsonNode n : b) {
            ((com.fasterxml.jackson.databind.node.ObjectNode) n).remove(List.of("t_us", "crc"));
        }
        for (JsonNode n : a) {
            ((com.fasterxml.jackson.databind.node.ObjectNode) n).remove("crc");
        }
        assertThat(b).isEqualTo(a);
    }

    @Test
    void badInputIsOneLineAndNonZero() throws Exception {
        Run missing = decode(dir.resolve("nope.uart").toString());
        assertThat(missing.code()).isEqualTo(2);
        assertThat(missing.err().trim()).doesNotContain("Exception").contains("no such file");
        Path empty = Files.createFile(dir.resolve("empty.uart"));
        assertThat(decode(empty.toString()).err()).contains("empty file");
        Path foreign = dir.resolve("foreign.bin");
        Files.write(foreign, "just some text, not a capture\n".repeat(50).getBytes());
        Run f = decode(foreign.toString());
        assertThat(f.code()).isEqualTo(2); // bad input, as process says for the same file
        assertThat(f.err()).contains("not a RelayMote capture").doesNotContain("at org.");
        Path json = dir.resolve("foreign.json");
        Files.writeString(json, "{\"hello\": 1}\n{\"no\": 2}\n");
        assertThat(decode(json.toString()).code()).isEqualTo(2);
    }

    @Test
    void aCaptureThatStartsMidFrameWithABraceIsStillACapture() throws Exception {
        byte[] frame = java.util.HexFormat.of().parseHex("7e42ffff0a2202341272817e");
        Path f = dir.resolve("mid.uart");
        Files.write(f, concat("{\"x".getBytes(), frame));
        Run r = decode(f.toString());
        assertThat(r.code()).isZero();
        assertThat(r.lines()).hasSize(1);
    }

    static byte[] concat(byte[] a, byte[] b) {
        byte[] c = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, c, a.length, b.length);
        return c;
    }
}
