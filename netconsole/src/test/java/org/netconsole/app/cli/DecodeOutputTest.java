package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.netconsole.app.Main;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.ChildJvm;
import org.netconsole.link.dump.AsciiBuffer;
import org.netconsole.link.dump.DumpFormat;
import org.netconsole.link.record.RecordingGap;
import picocli.CommandLine;

/**
 * decode checks every write: a full disk is one line naming the file and exit 3, a closed pipe ends
 * quietly, no memory is one line and exit 4. Each case runs both ways the jar runs decode: plain
 * {@code decode FILE} (no picocli) and through picocli ({@code decode -- FILE}).
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class DecodeOutputTest {
    @TempDir
    Path dir;

    private static String decodeCmd(Path cap, boolean picocli) {
        return ChildJvm.shell(
                picocli
                        ? ChildJvm.java(Main.class.getName(), "decode", "--", cap.toString())
                        : ChildJvm.java(Main.class.getName(), "decode", cap.toString()));
    }

    @ParameterizedTest(name = "through picocli: {0}")
    @ValueSource(booleans = {false, true})
    void devFullIsExit3WithOneLineNamingIt(boolean picocli) throws Exception {
        Path cap = SimulatedLap.write(dir, 1).capture();
        ChildJvm.Result r = ChildJvm.sh(decodeCmd(cap, picocli) + " > /dev/full", Duration.ofSeconds(60));
        assertThat(r.code()).isEqualTo(3);
        assertThat(r.err().strip())
                .isEqualTo(
                        "decode: cannot write to /dev/full: No space left on device" + " (the output is incomplete)");
    }

    @ParameterizedTest(name = "through picocli: {0}")
    @ValueSource(booleans = {false, true})
    void aFullSmallFilesystemIsExit3NamingTheFile(boolean picocli) throws Exception {
        assumeTrue(ChildJvm.canMountTmpfs(), "needs root and unshare -m for a small tmpfs");
        Path cap = SimulatedLap.write(dir, 1).capture();
        Path mnt = Files.createDirectories(dir.resolve("small"));
        Path out = mnt.resolve("packets.jsonl");
        String body = decodeCmd(cap, picocli) + " > " + ChildJvm.quote(out.toString()) + "; code=$?; tail -c 1 "
                + ChildJvm.quote(out.toString()) + " | od -An -c; (exit $code)";
        ChildJvm.Result r = ChildJvm.sh(ChildJvm.inSmallTmpfs(mnt, 32, body), Duration.ofSeconds(60));
        assertThat(r.out()).contains("exit 3");
        assertThat(r.err().strip())
                .isEqualTo(
                        "decode: cannot write to " + out + ": No space left on device" + " (the output is incomplete)");
    }

    @ParameterizedTest(name = "through picocli: {0}")
    @ValueSource(booleans = {false, true})
    void aClosedPipeEndsQuietlyWith141(boolean picocli) throws Exception {
        Path cap = SimulatedLap.write(dir, 1).capture();
        Path code = dir.resolve("code");
        Path err = dir.resolve("err");
        ChildJvm.Result r = ChildJvm.sh(
                "{ " + decodeCmd(cap, picocli) + " 2> " + ChildJvm.quote(err.toString()) + "; echo $? > "
                        + ChildJvm.quote(code.toString()) + "; } | head -n 1",
                Duration.ofSeconds(60));
        assertThat(r.out().lines()).hasSize(1);
        assertThat(r.out()).startsWith("{\"offset\":");
        assertThat(Files.readString(code).strip()).isEqualTo("141");
        assertThat(Files.readString(err)).isEmpty();
    }

    @ParameterizedTest(name = "through picocli: {0}")
    @ValueSource(booleans = {false, true})
    void aWriterThatFailsIsExit3InProcessToo(boolean picocli) throws Exception {
        Path cap = SimulatedLap.write(dir, 1).capture();
        StringWriter err = new StringWriter();
        PrintWriter out = new PrintWriter(new OutputStream() {
            private long n;

            @Override
            public void write(int b) throws IOException {
                if (++n > 10_000) {
                    throw new IOException("No space left on device");
                }
            }
        });
        int code;
        if (picocli) {
            CommandLine cl = Main.commandLine();
            cl.setErr(new PrintWriter(err, true));
            cl.setOut(out);
            code = cl.execute("decode", cap.toString());
        } else {
            code = Main.execute(new String[] {"decode", cap.toString()}, out, new PrintWriter(err, true));
        }
        assertThat(code).isEqualTo(3);
        assertThat(err.toString().strip())
                .isEqualTo("decode: cannot write to standard output: write error" + " (the output is incomplete)");
    }

    @ParameterizedTest(name = "through picocli: {0}")
    @ValueSource(booleans = {false, true})
    void runningOutOfMemoryIsOneLineAndExit4(boolean picocli) throws Exception {
        // a dump of a packet and 300,000 recording gaps: decode keeps the gaps to report them
        Path dump = dir.resolve("gaps.jsonl");
        Packet p = Packet.tinyos1(
                0x35, 0, 0x7D, new Message.Telemetry(101, 0, 1, 15, 1, 99, 100, 0, 0, List.of()).encodePayload());
        AsciiBuffer line = new AsciiBuffer(256);
        DumpFormat.LINES.packet(line, new ReceivedPacket(0, 0, Frame.Kind.PACKET, -1, p, MessageCodec.decode(p)));
        try (var w = Files.newBufferedWriter(dump)) {
            w.write(line.toString());
            for (int i = 0; i < 300_000; i++) {
                w.write(new RecordingGap(-1, i, i + 1, 100, 1, "No space left on device " + i).toJsonLine());
                w.write('\n');
            }
        }
        List<String> cmd = new ArrayList<>(
                picocli
                        ? ChildJvm.java(Main.class.getName(), "decode", "--", dump.toString())
                        : ChildJvm.java(Main.class.getName(), "decode", dump.toString()));
        cmd.add(1, "-Xmx16m");
        ChildJvm.Result r = ChildJvm.run(cmd, Duration.ofSeconds(60));
        assertThat(r.code()).as(r.err()).isEqualTo(4);
        assertThat(r.err().lines())
                .hasSize(1)
                .allMatch(l -> l.startsWith("netconsole decode: not enough memory for ")
                        && l.contains(dump.toString())
                        && l.contains("try java -Xmx"));
    }

    @Test
    void decodeAndProcessAgreeOnABadFile() throws Exception { // DrCommandsTest.run: decode both ways
        Path bad = Files.write(dir.resolve("noise.bin"), new byte[] {1, 2, 3, 4, 5, 6, 7, 8, 9});
        DrCommandsTest.Run d = DrCommandsTest.run("decode", bad.toString());
        DrCommandsTest.Run p = DrCommandsTest.run(
                "process", bad.toString(), "--out", dir.resolve("o").toString());
        assertThat(d.code()).isEqualTo(2);
        assertThat(p.code()).isEqualTo(2);
        String line = bad + ": not a RelayMote capture or a NetConsole dump (no valid packet in 9 bytes)";
        assertThat(d.err().lines().filter(l -> !l.startsWith("{"))).containsExactly("decode: " + line);
        assertThat(p.err().strip()).isEqualTo("process: " + line);
    }
}
