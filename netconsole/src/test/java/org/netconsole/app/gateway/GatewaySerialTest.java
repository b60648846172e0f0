package org.netconsole.app.gateway;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Clock;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.sf.SfPackets;
import org.netconsole.link.sf.SfVersion;
import org.netconsole.link.source.CollectingSink;
import org.netconsole.link.source.ReconnectPolicy;
import org.netconsole.link.source.SerialByteSource;
import org.netconsole.link.source.SocatPty;

/** The gateway on a real (pty) serial link: clients across an unplug, and the write path with acks. */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class GatewaySerialTest {
    static final Duration WAIT = Duration.ofSeconds(10);
    static final ReconnectPolicy FAST = new ReconnectPolicy(Duration.ofMillis(20), Duration.ofMillis(100));

    @TempDir
    Path dir;

    SocatPty pty;
    final List<String> log = new CopyOnWriteArrayList<>();
    final List<AutoCloseable> open = new ArrayList<>();

    @BeforeEach
    void plugIn() throws IOException {
        assumeTrue(SocatPty.available(), "socat is not installed (apt-get install socat)");
        pty = new SocatPty(dir);
    }

    @AfterEach
    void closeAll() throws Exception {
        for (int i = open.size() - 1; i >= 0; i--) {
            open.get(i).close();
        }
        if (pty != null) {
            pty.close();
        }
    }

    private <T extends AutoCloseable> T keep(T c) {
        open.add(c);
        return c;
    }

    private SerialByteSource serial(Path p) {
        return keep(new SerialByteSource(p.toString(), 57600, FAST, Clock.systemUTC()));
    }

    /** The mote end: acknowledges every packet-with-ack frame, as the RelayMote's UART stack does. */
    static final class AckingMote implements ByteSink {
        final List<Frame> frames = new CopyOnWriteArrayList<>();
        volatile SerialByteSource port;
        private final FrameDecoder decoder = new FrameDecoder(f -> {
            frames.add(f);
            if (f.kind() == Frame.Kind.PACKET_ACK) {
                try {
                    port.write(FrameEncoder.encodeAck(f.dialect(), f.token()));
                } catch (IOException e) {
                    throw new java.io.UncheckedIOException(e);
                }
            }
        });

        @Override
        public void onBytes(byte[] data, int off, int len, long timeMicros) {
            decoder.feed(data, off, len, timeMicros);
        }
    }

    @Test
    void clientsStayConnectedAcrossAnUnplug() throws Exception {
        SerialByteSource link = serial(pty.a());
        Gateway g = keep(new Gateway(GatewayConfig.defaults().withPorts(0, 0), null, log::add));
        g.start();
        link.start(g);
        RawSfClient c1 = keep(new RawSfClient(g.port(SfVersion.V1)));
        RawSfClient c2 = keep(new RawSfClient(g.port(SfVersion.V2)));
        await("2 clients").atMost(WAIT).until(() -> g.status().clients().size() == 2);

        SerialByteSource mote = serial(pty.b());
        mote.start(new CollectingSink());
        Packet before = Packet.tinyos1(0x35, 0x7E, 0x7D, new byte[] {1, 2, 3});
        mote.write(FrameEncoder.encode(before));
        await("packet before unplug").atMost(WAIT).until(() -> c1.packets.size() == 1 && c2.packets.size() == 1);
        mote.close();

        pty.unplug();
        await("serial RECONNECTING")
                .atMost(WAIT)
                .until(() -> g.status().serial().state() == SourceStatus.State.RECONNECTING);
        assertThat(g.status().clients()).hasSize(2);
        pty.replug();
        await("serial CONNECTED").atMost(WAIT).until(() -> g.status().serial().state() == SourceStatus.State.CONNECTED);

        SerialByteSource mote2 = serial(pty.b());
        mote2.start(new CollectingSink());
        Packet after = Packet.tinyos2(0x35, 0x7E, 0x0065, 0x7D, new byte[] {4, 5});
        mote2.write(FrameEncoder.encode(after));
        await("packet after replug").atMost(WAIT).until(() -> c1.packets.size() == 2 && c2.packets.size() == 2);
        assertThat(c1.packets.get(1)).isEqualTo(SfPackets.toSf(after.inDialect(Dialect.TINYOS1, 0)));
        assertThat(c2.packets.get(1)).isEqualTo(SfPackets.toSf(after));
        assertThat(c1.failure).isNull();
        assertThat(c2.failure).isNull();
        assertThat(g.status().clients()).hasSize(2);
        assertThat(log).anySatisfy(l -> assertThat(l).contains("serial: ", "reconnected"));
    }

    @Test
    void clientWritesReachTheMoteAsPacketWithAck() throws Exception {
        SerialByteSource link = serial(pty.a());
        Gateway g = keep(new Gateway(
                GatewayConfig.defaults().withPorts(0, 0).withWrite(true, Dialect.TINYOS1), link::write, log::add));
        g.start();
        link.start(g);
        AckingMote moteSink = new AckingMote();
        SerialByteSource mote = serial(pty.b());
        moteSink.port = mote;
        mote.start(moteSink);
        RawSfClient c2 = keep(new RawSfClient(g.port(SfVersion.V2)));
        await("client").atMost(WAIT).until(() -> g.status().clients().size() == 1);

        // A 2.x CONTROL from the client goes to the 1.x mote as a 1.x packet-with-ack.
        Packet control = Packet.tinyos2(0x36, 0x0065, 0x0000, 0x7D, new byte[] {0x65, 0, 1, 0, 7, 0, 0, 0, 0, 0});
        c2.conn.writePacket(SfPackets.toSf(control), true);
        await("write acked")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(g.status().writesAcked())
                        .as("writes acked; log: %s", log)
                        .isEqualTo(1));
        assertThat(moteSink.frames).hasSize(1);
        Frame f = moteSink.frames.get(0);
        assertThat(f.kind()).isEqualTo(Frame.Kind.PACKET_ACK);
        assertThat(f.packet()).isEqualTo(control.inDialect(Dialect.TINYOS1, 0));
        assertThat(g.status().writesFailed()).isZero();
    }
}
