package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import picocli.CommandLine;

/**
 * Conformance of `decode` against a generator written here from PROTOCOL.md alone, sharing no
 * code with dr-core (bitwise CRC, its own escaping and headers): every valid frame must come out
 * with identical dialect/am/dest/src/group/payload and offset, and no corrupted frame may.
 */
class ConformanceTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    /** What the generator put on the wire, for a frame that must decode. */
    record Expected(long offset, String dialect, int am, int dest, Integer src, int group, String payload) {}

    static int crc(byte[] b, int len) {
        int crc = 0;
        for (int i = 0; i < len; i++) {
            crc ^= (b[i] & 0xFF) << 8;
            for (int k = 0; k < 8; k++) {
                crc = (crc & 0x8000) != 0 ? ((crc << 1) ^ 0x1021) & 0xFFFF : (crc << 1) & 0xFFFF;
            }
        }
        return crc;
    }

    /** Flags, escaping of 7E/7D and, at random, of other bytes that may be escaped. */
    static byte[] frame(byte[] content, Random rnd, boolean escapeOthers) {
        byte[] withCrc = java.util.Arrays.copyOf(content, content.length + 2);
        int c = crc(content, content.length);
        withCrc[content.length] = (byte) c;
        withCrc[content.length + 1] = (byte) (c >> 8);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(0x7E);
        for (byte x : withCrc) {
            int v = x & 0xFF;
            boolean must = v == 0x7E || v == 0x7D;
            boolean may = escapeOthers && rnd.nextInt(10) == 0; // 0x5E too: 7D 7E on the wire
            if (must || may) {
                out.write(0x7D);
                out.write(v ^ 0x20);
            } else {
                out.write(v);
            }
        }
        out.write(0x7E);
        return out.toByteArray();
    }

    @Test
    void independentlyGeneratedCaptureDecodesIdentically() throws Exception {
        Random rnd = new Random(20261213);
        ByteArrayOutputStream capture = new ByteArrayOutputStream();
        List<Expected> expected = new ArrayList<>();
        int corruptedWritten = 0;
        capture.write(new byte[] {0x12, 0x7B, 0x42}, 0, 3); // begins mid-frame
        for (int i = 0; i < 4000; i++) {
            boolean v2 = rnd.nextInt(3) == 0;
            int am = rnd.nextInt(256);
            int dest = rnd.nextInt(0x10000);
            int src = rnd.nextInt(0x10000);
            int group = rnd.nextBoolean() ? 0x7D : rnd.nextInt(256);
            byte[] payload = new byte[rnd.nextInt(v2 ? 60 : 30)];
            rnd.nextBytes(payload);
            ByteArrayOutputStream content = new ByteArrayOutputStream();
            if (v2) {
                content.write(0x45);
                content.write(0x00);
                content.write(dest >> 8);
                content.write(dest & 0xFF);
                content.write(src >> 8);
                content.write(src & 0xFF);
                content.write(payload.length);
                content.write(group);
                content.write(am);
            } else {
                content.write(0x42);
                content.write(dest & 0xFF);
                content.write(dest >> 8);
                content.write(am);
                content.write(group);
                content.write(payload.length);
            }
            content.writeBytes(payload);
            byte[] f = frame(content.toByteArray(), rnd, rnd.nextBoolean());
            int fate = rnd.nextInt(20);
            if (fate == 0) { // one or two flipped bits inside the frame (not the flags)
                int bits = (f.length - 2) * 8;
                int a = 8 + rnd.nextInt(bits);
                f[a >> 3] ^= (byte) (1 << (a & 7));
                if (rnd.nextBoolean()) {
                    int b = 8 + rnd.nextInt(bits);
                    if (b != a) {
                        f[b >> 3] ^= (byte) (1 << (b & 7));
                    }
                }
                corruptedWritten++;
            } else if (fate == 1) { // truncated: the rest of the frame never came
                f = java.util.Arrays.copyOf(f, 2 + rnd.nextInt(f.length - 3));
                corruptedWritten++;
            } else {
                expected.add(new Expected(
                        capture.size(),
                        v2 ? "tinyos2" : "tinyos1",
                        am,
                        dest,
                        v2 ? src : null,
                        group,
                        HexFormat.of().formatHex(payload)));
            }
            capture.writeBytes(f);
            if (rnd.nextInt(15) == 0) { // line noise between frames
                byte[] noise = new byte[1 + rnd.nextInt(8)];
                rnd.nextBytes(noise);
                for (int k = 0; k < noise.length; k++) {
                    if (noise[k] == 0x7E) {
                        noise[k] = 0x11;
                    }
                }
                capture.writeBytes(noise);
            }
        }
        Path file = dir.resolve("independent.uart");
        Files.write(file, capture.toByteArray());

        CommandLine cl = Main.commandLine();
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        assertThat(cl.execute("decode", file.toString())).isZero();

        List<Expected> got = new ArrayList<>();
        for (String line : out.toString().split("\n")) {
            if (line.isBlank()) {
                continue;
            }
            JsonNode n = JSON.readTree(line);
            got.add(new Expected(
                    n.get("offset").asLong(),
                    n.get("dialect").asText(),
                    n.get("am").asInt(),
                    n.get("dest").asInt(),
                    n.get("src").isNull() ? null : n.get("src").asInt(),
                    n.get("group").asInt(),
                    n.get("payload").asText()));
        }
        assertThat(corruptedWritten).isGreaterThan(100);
        assertThat(got).containsExactlyElementsOf(expected);
        JsonNode counters = JSON.readTree(err.toString().trim());
        assertThat(counters.get("packets").asInt()).isEqualTo(expected.size());
    }
}
