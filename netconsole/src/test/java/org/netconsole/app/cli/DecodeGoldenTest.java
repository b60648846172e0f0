package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.HexFormat;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.link.dump.AsciiBuffer;
import org.netconsole.link.dump.DumpFormat;
import org.netconsole.link.dump.ListenFormat;
import org.netconsole.link.dump.MixedCapture;
import org.netconsole.link.dump.PacketInput;

/**
 * A 3 MiB capture with every message type, malformed payloads and lines, frames that are not
 * packets, both dialects, acks, escapes, corruption and noise ({@link MixedCapture}) decodes to the
 * bytes the code before the table-driven writer wrote (main 58d7ba8): the SHA-256 of its JSON Lines,
 * its Listen hex and its counters line, on the jar's path (blocks on threads) and on one thread.
 */
class DecodeGoldenTest {
    private static final String JSON_SHA = "be2fbd6fb1b8132376bae52a56542e216f81693aab16d6fc1eefd3a28de4641f";
    private static final String HEX_SHA = "796170757665fa6b4263fc776de3fe4026f903542d9b6be7a7b9d55e28027eb2";
    private static final String COUNTERS =
            "{\"bytes\":3145755,\"frames\":98231,\"packets\":95091,\"crcErrors\":2488,\"oversize\":0,"
                    + "\"unknownProtocol\":2336,\"malformedFrames\":1296,\"shortFrames\":554,\"noiseBytes\":0,\"malformedMessages\":8490,"
                    + "\"badDumpLines\":0,\"badDumpLineReasons\":{},\"recordingGaps\":0,\"gapPackets\":0,\"gapBytes\":0,\"rawFrames\":3632}";

    @TempDir
    static Path dir;

    static Path capture;

    @BeforeAll
    static void write() throws Exception {
        capture = dir.resolve("mixed.uart");
        Files.write(capture, MixedCapture.capture(3 << 20, 58));
    }

    private static String sha(byte[] b) throws Exception {
        return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(b));
    }

    @Test
    void jsonLinesAreTheGoldenBytes() throws Exception {
        DecodeCommandTest.Run r = DecodeCommandTest.asTheJar("decode", capture.toString());
        assertThat(r.code()).isZero();
        assertThat(r.err().strip()).isEqualTo(COUNTERS);
        assertThat(sha(r.out().getBytes(StandardCharsets.UTF_8))).isEqualTo(JSON_SHA);
    }

    @Test
    void listenHexIsTheGoldenBytes() throws Exception {
        DecodeCommandTest.Run r = DecodeCommandTest.asTheJar("decode", "--format", "hex", capture.toString());
        assertThat(r.code()).isZero();
        assertThat(sha(r.out().getBytes(StandardCharsets.UTF_8))).isEqualTo(HEX_SHA);
    }

    @Test
    void onOneThreadThroughTheRecordsTheBytesAreTheSame() throws Exception {
        AsciiBuffer json = new AsciiBuffer(1 << 20);
        AsciiBuffer hex = new AsciiBuffer(1 << 20);
        PacketInput.read(
                capture,
                p -> {
                    DumpFormat.LINES.packet(json, p);
                    ListenFormat.LINES.packet(hex, p);
                },
                f -> {
                    DumpFormat.LINES.raw(json, f);
                    ListenFormat.LINES.raw(hex, f);
                },
                n -> {});
        assertThat(sha(json.toByteArray())).isEqualTo(JSON_SHA);
        assertThat(sha(hex.toByteArray())).isEqualTo(HEX_SHA);
    }
}
