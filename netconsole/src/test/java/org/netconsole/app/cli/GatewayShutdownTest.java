package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.gateway.Gateway;
import org.netconsole.app.gateway.GatewayConfig;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.link.sf.SfVersion;

/**
 * The gateway command in a child JVM stopped by a real SIGTERM or SIGINT (Ctrl-C): it stops
 * accepting, flushes and fsyncs its recording, prints its final status line and exits 0. Its source
 * is a SerialForwarder (our gateway in this JVM), so no serial port is needed.
 */
@Timeout(value = 90, unit = TimeUnit.SECONDS)
class GatewayShutdownTest {
    static final Duration WAIT = Duration.ofSeconds(30);

    @TempDir
    Path dir;

    Gateway upstream;
    Process child;

    @AfterEach
    void cleanUp() {
        if (child != null && child.isAlive()) {
            child.destroyForcibly();
        }
        if (upstream != null) {
            upstream.close();
        }
    }

    /** Everything the child prints, collected by a thread. */
    static final class Output {
        final ByteArrayOutputStream bytes = new ByteArrayOutputStream();

        Output(InputStream in) {
            Thread t = new Thread(
                    () -> {
                        byte[] b = new byte[4096];
                        try {
                            for (int n; (n = in.read(b)) > 0; ) {
                                synchronized (bytes) {
                                    bytes.write(b, 0, n);
                                }
                            }
                        } catch (IOException e) {
                            // the child is gone
                        }
                    },
                    "child-output");
            t.setDaemon(true);
            t.start();
        }

        String text() {
            synchronized (bytes) {
                return bytes.toString(StandardCharsets.UTF_8);
            }
        }
    }

    // Whether this JVM inherited SIGINT as ignored (Linux: bit 1 of SigIgn in /proc/self/status); false elsewhere.
    private static boolean sigintIgnoredHere() {
        try {
            for (String l : Files.readAllLines(Path.of("/proc/self/status"))) {
                if (l.startsWith("SigIgn:")) {
                    return (Long.parseLong(l.substring(7).trim(), 16) & 0x2) != 0;
                }
            }
        } catch (IOException | RuntimeException e) {
            // no /proc: a terminal's defaults assumed
        }
        return false;
    }

    // Lines in the recording's dump so far, 0 while there is none.
    private static long recorded(Path rec) {
        try (Stream<Path> s = Files.list(rec)) {
            Path d =
                    s.findFirst().map(p -> p.resolve(SessionRecorder.DUMP_FILE)).orElse(null);
            return d == null || !Files.exists(d) ? 0 : Files.readAllLines(d).size();
        } catch (IOException e) {
            return 0;
        }
    }

    @Test
    void sigtermStopsCleanlyWithTheRecordingOnDiskAndExit0() throws Exception {
        stopsCleanly("TERM");
    }

    @Test
    void ctrlCStopsCleanlyWithTheRecordingOnDiskAndExit0() throws Exception {
        stopsCleanly("INT");
    }

    private void stopsCleanly(String signal) throws Exception {
        upstream = new Gateway(GatewayConfig.defaults().withPorts(GatewayConfig.OFF, 0), null, line -> {});
        upstream.start();
        Path rec = dir.resolve("rec");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> cmd = new ArrayList<>();
        if (sigintIgnoredHere()) {
            // a build started in the background of a non-interactive shell ignores SIGINT, and the child would
            // inherit that: the operator's Ctrl-C comes from a terminal, where SIGINT is at its default
            cmd.addAll(List.of("env", "--default-signal=INT"));
        }
        cmd.addAll(List.of(
                java,
                "-cp",
                System.getProperty("java.class.path"),
                "org.netconsole.app.Main",
                "gateway",
                "--source",
                "sf@127.0.0.1:" + upstream.port(SfVersion.V2),
                "--sf1",
                "0",
                "--sf2",
                "0",
                "--record",
                rec.toString(),
                "--status-every",
                "0"));
        ProcessBuilder pb = new ProcessBuilder(cmd);
        pb.redirectErrorStream(true);
        child = pb.start();
        Output out = new Output(child.getInputStream());
        await("child serving")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(out.text().contains("served as"))
                        .as(out::text)
                        .isTrue());
        await("child connected upstream")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(upstream.status().clients().size() == 1)
                        .as(out::text)
                        .isTrue());
        int n = 50;
        for (int i = 0; i < n; i++) {
            byte[] f = FrameEncoder.encode(Packet.tinyos2(0x35, 0, 101, 0x7D, new byte[] {(byte) i, 2, 3}));
            upstream.onBytes(f, 0, f.length, 1);
        }
        await("all packets recorded")
                .atMost(WAIT)
                .untilAsserted(
                        () -> assertThat(recorded(rec) == n).as(out::text).isTrue());
        Path dump;
        try (Stream<Path> s = Files.list(rec)) {
            dump = s.findFirst().orElseThrow().resolve(SessionRecorder.DUMP_FILE);
        }

        new ProcessBuilder("kill", "-" + signal, Long.toString(child.pid()))
                .inheritIO()
                .start()
                .waitFor();
        assertThat(child.waitFor(WAIT.toSeconds(), TimeUnit.SECONDS))
                .as("child exits")
                .isTrue();
        String text = out.text();
        assertThat(child.exitValue()).as(text).isZero();
        assertThat(text)
                .contains("gateway: stopped (SIG" + signal + "); recording flushed to " + rec, n + " packets in");
        assertThat(text.lines().filter(l -> l.contains("gateway: stopped")))
                .as("the final status line, with the" + " recording's state")
                .singleElement()
                .asString()
                .endsWith(" | REC ok");
        assertThat(text).doesNotContain("port lost", "connection lost", "RECONNECTING", "Exception");
        List<String> lines = Files.readAllLines(dump);
        assertThat(lines).hasSize(n);
        assertThat(Files.size(dump.resolveSibling(SessionRecorder.CAPTURE_FILE)))
                .isPositive();
    }
}
