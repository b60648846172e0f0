package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.ChildJvm;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.link.record.RecordingGap;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfPackets;
import org.netconsole.link.sf.SfVersion;

/**
 * `gateway --record` on a real full disk: a small tmpfs in a private mount namespace, filled and
 * freed while a SerialForwarder on loopback feeds the gateway. The failure is loud (log, status line,
 * exit 3), writing resumes, and the hole is marked in both files.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class GatewayRecordFullDiskTest {
    @TempDir
    Path dir;

    private static byte[] exfil(int seq) {
        Line line = new Line.Sample(Line.SampleKind.MAX, 10 * seq, 1, 2, 1000, 4, 5, 6);
        return SfPackets.toSf(
                Packet.tinyos1(0x34, 0, 0x7D, new Message.Exfil(101, 0x8001, 1, 2, seq, line).encodePayload()));
    }

    @Test
    void aFullDiskIsLoudRetriedMarkedAndExits3() throws Exception {
        assumeTrue(ChildJvm.canMountTmpfs(), "needs root and unshare -m for a small tmpfs");
        Path mnt = Files.createDirectories(dir.resolve("small"));
        Path log = dir.resolve("gateway.out");
        Path copy = dir.resolve("copy");
        try (ServerSocket server = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            String gateway = ChildJvm.shell(ChildJvm.java(
                    Main.class.getName(),
                    "gateway",
                    "--source",
                    "sf@127.0.0.1:" + server.getLocalPort(),
                    "--sf1",
                    "0",
                    "--sf2",
                    "off",
                    "--record",
                    mnt.resolve("rec").toString(),
                    "--status-every",
                    "1",
                    "--duration",
                    "15"));
            String m = ChildJvm.quote(mnt.toString());
            String d = ChildJvm.quote(dir.toString());
            String body = gateway + " > " + ChildJvm.quote(log.toString()) + " 2>&1 & pid=$!;"
                    + " while [ ! -e " + d + "/fill ]; do sleep 0.05; done;"
                    + " dd if=/dev/zero of=" + m + "/filler bs=1k 2>/dev/null; touch " + d + "/filled;"
                    + " while [ ! -e " + d + "/free ]; do sleep 0.05; done;"
                    + " rm -f " + m + "/filler; touch " + d + "/freed;"
                    + " wait $pid; code=$?; cp -r " + m + "/rec " + ChildJvm.quote(copy.toString()) + "; (exit $code)";
            Process shell = new ProcessBuilder("sh", "-c", ChildJvm.inSmallTmpfs(mnt, 256, body))
                    .redirectOutput(dir.resolve("shell.out").toFile())
                    .redirectErrorStream(true)
                    .start();
            try (Socket s = server.accept();
                    SfConnection sf = SfConnection.accept(s, SfVersion.V1, 1, Duration.ofSeconds(10))) {
                Duration wait = Duration.ofSeconds(30);
                for (int i = 0; i < 50; i++) {
                    sf.writePacket(exfil(i), true);
                }
                await("50 packets recorded")
                        .atMost(wait)
                        .untilAsserted(() -> assertThat(read(log)).contains("| 50 packets in"));
                Files.createFile(dir.resolve("fill"));
                await("the disk full").atMost(wait).until(() -> Files.exists(dir.resolve("filled")));
                for (int i = 50; i < 350; i++) { // more than the slack in the files' last pages
                    sf.writePacket(exfil(i), true);
                }
                await("the failure logged")
                        .atMost(wait)
                        .untilAsserted(() -> assertThat(read(log)).contains("FAILING"));
                await("350 packets in")
                        .atMost(wait)
                        .untilAsserted(() -> assertThat(read(log)).contains("| 350 packets in"));
                Files.createFile(dir.resolve("free"));
                await("the disk freed").atMost(wait).until(() -> Files.exists(dir.resolve("freed")));
                for (int i = 350; i < 400; i++) {
                    sf.writePacket(exfil(i), true);
                }
                await("recording resumed")
                        .atMost(wait)
                        .untilAsserted(() -> assertThat(read(log)).contains("recording resumed"));
                assertThat(shell.waitFor(60, TimeUnit.SECONDS)).isTrue();
            } finally {
                shell.destroyForcibly();
            }
        }
        String out = read(log);
        assertThat(read(dir.resolve("shell.out"))).contains("exit 3");
        assertThat(out)
                .contains(
                        "error: recording in " + mnt.resolve("rec"),
                        "FAILING: cannot write",
                        "No space left on device",
                        "recording resumed in",
                        "| REC FAILING",
                        "| REC 1 gap:",
                        "the recording in " + mnt.resolve("rec"))
                .doesNotContain("Exception");
        assertThat(out.lines().filter(l -> l.contains("FAILING: cannot write")))
                .hasSize(1); // loud once, not per packet
        assertThat(out.lines().filter(l -> l.contains("gateway: stopped")))
                .as("the final status line")
                .singleElement()
                .asString()
                .contains("recording flushed to " + mnt.resolve("rec"), "| REC 1 gap:");
        Path rec;
        try (var folders = Files.list(copy)) {
            rec = folders.findFirst().orElseThrow();
        }
        List<RecordingGap> dumpGaps = new ArrayList<>();
        PacketInput.Summary s = PacketInput.read(rec.resolve(SessionRecorder.DUMP_FILE), p -> {});
        dumpGaps.addAll(s.gaps());
        assertThat(s.badLines()).as("no torn line").isZero();
        assertThat(dumpGaps).hasSize(1);
        assertThat(s.packets() + dumpGaps.get(0).packets()).isEqualTo(400);
        // a full tmpfs still takes writes into the slack of a file's last page, so a few may get in
        assertThat(dumpGaps.get(0).packets()).isBetween(280L, 300L);
        PacketInput.Summary c = PacketInput.read(rec.resolve(SessionRecorder.CAPTURE_FILE), p -> {});
        assertThat(c.gaps()).hasSize(1);
        assertThat(c.packets()).isBetween(100L, 399L); // frames 0-49 and 350-399 at least, not all
        assertThat(c.gaps().get(0).bytes()).isPositive();
        assertThat(c.gaps().get(0).error()).isEqualTo("No space left on device");
    }

    private static String read(Path p) {
        try {
            return Files.exists(p) ? Files.readString(p) : "";
        } catch (java.io.IOException e) {
            return "";
        }
    }
}
