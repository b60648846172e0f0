package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.link.source.CollectingSink;
import org.netconsole.link.source.SerialByteSource;
import org.netconsole.link.source.SfClientSource;
import org.netconsole.link.source.SocatPty;
import picocli.CommandLine;

@Timeout(value = 60, unit = TimeUnit.SECONDS)
class GatewayCommandTest {
    @TempDir
    Path dir;

    record Run(int code, String out, String err) {}

    static Run run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine cl = Main.commandLine();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Run(code, out.toString(), err.toString());
    }

    @Test
    void badArgumentsExit2WithOneLine() {
        Run r = run("gateway", "--source", "serial@/dev/ttyUSB0", "--sf1", "nine");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip()).isEqualTo("gateway: --sf1: expected a TCP port 0..65535 or 'off', not 'nine'");
        Run replay = run("gateway", "--source", dir.resolve("capture.uart").toString());
        assertThat(replay.code()).isEqualTo(2);
        assertThat(replay.err()).contains("must be a live link");
        assertThat(run("gateway", "--source", "serial@/dev/x", "--sf1", "off", "--sf2", "off")
                        .err())
                .contains("at least one SerialForwarder version");
    }

    @Test
    void theQueueHasAnUpperBound() {
        Run r = run("gateway", "--source", "serial@/dev/ttyUSB0", "--queue", "2000000000");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip()).isEqualTo("gateway: --queue: expected 1..65536 packets per client, not 2000000000");
        assertThat(run("gateway", "--source", "serial@/dev/ttyUSB0", "--queue", "0")
                        .code())
                .isEqualTo(2);
    }

    @Test
    void bindingToAnAddressThisMachineLacksSaysSoAndExits1() {
        Run r = run("gateway", "--source", "serial@/dev/null", "--bind", "192.0.2.1", "--sf1", "0", "--sf2", "0");
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.err().strip())
                .startsWith("gateway: cannot listen on 192.0.2.1:0: 192.0.2.1 is not an address" + " of this machine")
                .doesNotContain("taken", "--sf1");
    }

    @Test
    void missingPortExits1() {
        Run r = run("gateway", "--source", "serial@" + dir.resolve("ttyUSB9") + ":57600", "--sf1", "0", "--sf2", "0");
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.err().lines().count()).isEqualTo(1);
        assertThat(r.err())
                .startsWith("gateway: serial@" + dir.resolve("ttyUSB9") + ":57600: port ")
                .contains("does not exist");
    }

    @Test
    void takenTcpPortExits1WithTheOption() throws Exception {
        try (ServerSocket taken = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            Run r = run("gateway", "--source", "serial@/dev/null", "--sf1", "" + taken.getLocalPort(), "--sf2", "0");
            assertThat(r.code()).isEqualTo(1);
            assertThat(r.err().strip())
                    .isEqualTo("gateway: TinyOS 1.x SerialForwarder port 127.0.0.1:"
                            + taken.getLocalPort() + " is taken (another SerialForwarder or gateway running?);"
                            + " choose another with --sf1 PORT or turn it off");
        }
    }

    @Test
    void servesRecordsAndStops() throws Exception {
        assumeTrue(SocatPty.available(), "socat is not installed (apt-get install socat)");
        try (SocatPty pty = new SocatPty(dir)) {
            StringWriter out = new StringWriter();
            CommandLine cl = Main.commandLine();
            cl.setOut(new PrintWriter(out, true));
            Path rec = dir.resolve("rec");
            CompletableFuture<Integer> code = CompletableFuture.supplyAsync(() -> cl.execute(
                    "gateway",
                    "--source",
                    "serial@" + pty.a() + ":57600",
                    "--sf1",
                    "0",
                    "--sf2",
                    "off",
                    "--record",
                    rec.toString(),
                    "--duration",
                    "3",
                    "--status-every",
                    "1"));
            Pattern port = Pattern.compile("TinyOS 1.x SerialForwarder port (\\d+)");
            await("banner")
                    .atMost(Duration.ofSeconds(10))
                    .until(() -> port.matcher(out.toString()).find());
            Matcher m = port.matcher(out.toString());
            assertThat(m.find()).isTrue();
            assertThat(out.toString()).contains("read-only", "recording to " + rec);
            CollectingSink client = new CollectingSink();
            byte[] frame = FrameEncoder.encode(Packet.tinyos1(0x35, 0x7E, 0x7D, new byte[] {1, 2}));
            try (SfClientSource sf = new SfClientSource("127.0.0.1", Integer.parseInt(m.group(1)));
                    SerialByteSource mote = new SerialByteSource(pty.b().toString(), 57600)) {
                sf.start(client);
                mote.start(new CollectingSink());
                await("client registered")
                        .atMost(Duration.ofSeconds(10))
                        .until(() -> out.toString().contains("client #1"));
                mote.write(frame);
                await("packet through the gateway")
                        .atMost(Duration.ofSeconds(10))
                        .until(() -> client.frames.size() == 1);
            }
            assertThat(code.get(20, TimeUnit.SECONDS)).isZero();
            assertThat(out.toString()).contains("1 packets in", "gateway: stopped");
            List<Path> sessions;
            try (Stream<Path> s = Files.list(rec)) {
                sessions = s.toList();
            }
            assertThat(sessions).hasSize(1);
            assertThat(Files.readAllBytes(sessions.get(0).resolve(SessionRecorder.CAPTURE_FILE)))
                    .isEqualTo(frame);
            assertThat(Files.readAllLines(sessions.get(0).resolve(SessionRecorder.DUMP_FILE)))
                    .hasSize(1);
        }
    }
}
