package org.netconsole.link.source;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.source.SourceStatus.State;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

/** SerialByteSource on a socat pty pair (the ptys are reached through symlinks, as jSerialComm allows). */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class SerialByteSourceTest {
    static final ReconnectPolicy FAST = new ReconnectPolicy(Duration.ofMillis(20), Duration.ofMillis(100));

    @TempDir
    Path dir;

    SocatPty pty;

    @BeforeEach
    void plugIn() throws IOException {
        assumeTrue(SocatPty.available(), "socat is not installed (apt-get install socat)");
        pty = new SocatPty(dir);
    }

    @AfterEach
    void unplug() throws InterruptedException {
        if (pty != null) {
            pty.close();
        }
    }

    private static SerialByteSource open(Path p) {
        return new SerialByteSource(p.toString(), 57600, FAST, java.time.Clock.systemUTC());
    }

    @Test
    void readsWithTimestampsAndWrites() throws Exception {
        CollectingSink pc = new CollectingSink();
        CollectingSink mote = new CollectingSink();
        byte[] frame = FrameEncoder.encode(Packet.tinyos1(0x35, 0x7E, 0x7D, new byte[] {1, 2, 3}));
        long before = System.currentTimeMillis() * 1000;
        try (SerialByteSource a = open(pty.a());
                SerialByteSource b = open(pty.b())) {
            a.start(pc);
            b.start(mote);
            assertThat(a.describe()).isEqualTo("serial@" + pty.a() + ":57600");
            b.write(frame);
            await("frame at the PC end").atMost(Duration.ofSeconds(5)).until(() -> pc.frames.size() == 1);
            a.write(new byte[] {0x7E, 0x40, 0x05, 0x00, 0x00, 0x7E});
            await("bytes at the mote end").atMost(Duration.ofSeconds(5)).until(() -> mote.size() == 6);
        }
        assertThat(pc.bytes()).containsExactly(frame);
        assertThat(pc.times).allSatisfy(t -> assertThat(t).isBetween(before, System.currentTimeMillis() * 1000 + 1));
        assertThat(pc.statuses.get(0).state()).isEqualTo(State.CONNECTED);
        assertThat(pc.last().state()).isEqualTo(State.DISCONNECTED);
        assertThat(pc.threads).allSatisfy(t -> assertThat(t).startsWith("serial-reader"));
    }

    @Test
    void missingPortIsOneClearLine() {
        SerialByteSource s = open(dir.resolve("ttyNone"));
        assertThatThrownBy(() -> s.start(new CollectingSink()))
                .isInstanceOf(IOException.class)
                .hasMessageStartingWith("serial@" + dir.resolve("ttyNone") + ":57600: port ")
                .hasMessageContaining("does not exist");
    }

    @Test
    void busyPortIsOneClearLine() throws Exception {
        // Another process holding the port's lock, as a running SerialForwarder would; it says
        // "locked" once it holds it.
        Process holder = new ProcessBuilder(
                        "flock",
                        "--exclusive",
                        "--close",
                        pty.a().toRealPath().toString(),
                        "sh",
                        "-c",
                        "echo locked; exec sleep 30")
                .start();
        try {
            assertThat(new java.io.BufferedReader(new java.io.InputStreamReader(holder.getInputStream())).readLine())
                    .isEqualTo("locked");
            assertThatThrownBy(() -> open(pty.a()).start(new CollectingSink()))
                    .isInstanceOf(IOException.class)
                    .hasMessage("serial@" + pty.a() + ":57600: port " + pty.a()
                            + " is busy: another program has it open (a SerialForwarder, a terminal, ModemManager?)");
        } finally {
            holder.destroy();
            holder.waitFor();
        }
        try (SerialByteSource s = open(pty.a())) {
            s.start(new CollectingSink());
            assertThatThrownBy(() -> open(pty.a()).start(new CollectingSink()))
                    .hasMessageContaining("already open in this program");
        }
    }

    @Test
    void reconnectsAfterUnplug() throws Exception {
        CollectingSink pc = new CollectingSink();
        try (SerialByteSource a = open(pty.a())) {
            a.start(pc);
            try (SerialByteSource b = open(pty.b())) {
                b.start(new CollectingSink());
                b.write(new byte[] {1, 2, 3});
                await("first bytes").atMost(Duration.ofSeconds(5)).until(() -> pc.size() == 3);
            }
            pty.unplug();
            await("RECONNECTING").atMost(Duration.ofSeconds(5)).until(() -> pc.count(State.RECONNECTING) > 0);
            assertThat(a.isConnected()).isFalse();
            assertThatThrownBy(() -> a.write(new byte[] {1})).hasMessageContaining("not connected");
            pty.replug();
            await("CONNECTED again").atMost(Duration.ofSeconds(5)).until(() -> pc.count(State.CONNECTED) == 2);
            try (SerialByteSource b = open(pty.b())) {
                b.start(new CollectingSink());
                b.write(new byte[] {4, 5});
                await("bytes after replug").atMost(Duration.ofSeconds(5)).until(() -> pc.size() == 5);
            }
        }
        assertThat(pc.bytes()).containsExactly(1, 2, 3, 4, 5);
        assertThat(pc.statuses.stream().map(s -> s.state()).distinct())
                .containsExactly(State.CONNECTED, State.RECONNECTING, State.DISCONNECTED);
        assertThat(pc.threads).allSatisfy(t -> assertThat(t).startsWith("serial-reader"));
    }
}
