package org.netconsole.link.source;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.awaitility.Awaitility.await;

import java.io.IOException;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.time.Clock;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.netconsole.app.gateway.Gateway;
import org.netconsole.app.gateway.GatewayConfig;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus.State;
import org.netconsole.core.wire.AckingSender;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.sf.SfVersion;

/** SfClientSource against our gateway (both versions) and against things that are not SerialForwarders. */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class SfClientSourceTest {
    static final Duration WAIT = Duration.ofSeconds(10);
    static final ReconnectPolicy FAST = new ReconnectPolicy(Duration.ofMillis(20), Duration.ofMillis(100));

    final List<AutoCloseable> open = new ArrayList<>();
    final List<byte[]> serialWrites = new CopyOnWriteArrayList<>();

    @AfterEach
    void closeAll() throws Exception {
        for (int i = open.size() - 1; i >= 0; i--) {
            open.get(i).close();
        }
    }

    private Gateway gateway(int sf1, int sf2) throws IOException {
        Gateway g = new Gateway(
                GatewayConfig.defaults().withPorts(sf1, sf2).withWrite(true, Dialect.TINYOS1),
                serialWrites::add,
                line -> {});
        g.start();
        open.add(g);
        return g;
    }

    private SfClientSource source(int port) {
        SfClientSource s = new SfClientSource("127.0.0.1", port, FAST, Clock.systemUTC());
        open.add(s);
        return s;
    }

    @Test
    void reframesPacketsOfEitherVersionIntoOneDecodePath() throws Exception {
        Gateway g = gateway(0, 0);
        SfClientSource s1 = source(g.port(SfVersion.V1));
        SfClientSource s2 = source(g.port(SfVersion.V2));
        CollectingSink k1 = new CollectingSink();
        CollectingSink k2 = new CollectingSink();
        s1.start(k1);
        s2.start(k2);
        assertThat(s1.version()).isEqualTo(SfVersion.V1);
        assertThat(s2.version()).isEqualTo(SfVersion.V2);
        await("clients").atMost(WAIT).until(() -> g.status().clients().size() == 2);
        Packet p1 = Packet.tinyos1(0x34, 0x7E, 0x7D, new byte[] {0x7E, 0x7D, 1});
        Packet p2 = Packet.tinyos2(0x35, 0x7E, 0x0065, 0x7D, new byte[] {9});
        byte[] bytes = concat(FrameEncoder.encode(p1), FrameEncoder.encode(p2));
        g.onBytes(bytes, 0, bytes.length, 1);
        await("2 frames each").atMost(WAIT).until(() -> k1.frames.size() == 2 && k2.frames.size() == 2);
        assertThat(k1.frames).extracting(Frame::packet).containsExactly(p1, p2.inDialect(Dialect.TINYOS1, 0));
        assertThat(k2.frames).extracting(Frame::packet).containsExactly(p1.inDialect(Dialect.TINYOS2, 0), p2);
        assertThat(k1.bytes())
                .as("the bytes a 1.x serial line would carry")
                .isEqualTo(concat(FrameEncoder.encode(p1), FrameEncoder.encode(p2.inDialect(Dialect.TINYOS1, 0))));
        assertThat(k1.statuses.get(0).message()).contains("TinyOS 1.x SerialForwarder", "platform mica2");
        assertThat(k2.statuses.get(0).message()).contains("TinyOS 2.x SerialForwarder");
        assertThat(k1.threads).allSatisfy(t -> assertThat(t).startsWith("sf-reader"));
    }

    @Test
    void packetWithAckIsForwardedAndAcknowledgedLocally() throws Exception {
        Gateway g = gateway(0, 0);
        SfClientSource s = source(g.port(SfVersion.V2));
        ScheduledExecutorService timer = Executors.newSingleThreadScheduledExecutor();
        open.add(timer::shutdownNow);
        AckingSender sender = new AckingSender(Dialect.TINYOS1, s::write, timer);
        FrameDecoder d = new FrameDecoder(sender::onFrame);
        s.start(new ByteSink() {
            @Override
            public void onBytes(byte[] data, int off, int len, long t) {
                d.feed(data, off, len, t);
            }
        });
        await("client").atMost(WAIT).until(() -> g.status().clients().size() == 1);
        Packet control = Packet.tinyos1(0x36, 0x0065, 0x7D, new byte[] {0x65, 0, 1, 0, 1, 0, 0, 0, 0, 0});
        CompletableFuture<AckingSender.Result> r = sender.send(control);
        assertThat(r.get(5, TimeUnit.SECONDS).acked()).isTrue();
        assertThat(r.get().attempts()).isEqualTo(1);
        await("gateway wrote it to the serial port").atMost(WAIT).until(() -> !serialWrites.isEmpty());
        List<Frame> written = new ArrayList<>();
        new FrameDecoder(written::add).feed(serialWrites.get(0));
        assertThat(written.get(0).kind()).isEqualTo(Frame.Kind.PACKET_ACK);
        assertThat(written.get(0).packet()).isEqualTo(control);
    }

    @Test
    void reconnectsWhenTheForwarderComesBack() throws Exception {
        Gateway g = gateway(0, GatewayConfig.OFF);
        int port = g.port(SfVersion.V1);
        SfClientSource s = source(port);
        CollectingSink k = new CollectingSink();
        s.start(k);
        g.close();
        await("RECONNECTING").atMost(WAIT).until(() -> k.count(State.RECONNECTING) > 0);
        Gateway g2 = gateway(port, GatewayConfig.OFF);
        await("CONNECTED again").atMost(WAIT).until(() -> k.count(State.CONNECTED) == 2);
        await("registered").atMost(WAIT).until(() -> g2.status().clients().size() == 1);
        byte[] f = FrameEncoder.encode(Packet.tinyos1(1, 2, 3, new byte[] {4}));
        g2.onBytes(f, 0, f.length, 1);
        await("packet after reconnect").atMost(WAIT).until(() -> k.frames.size() == 1);
        assertThat(k.last().message()).contains("reconnected");
    }

    @Test
    void unreachableOrForeignServersAreClearErrors() throws Exception {
        int free;
        try (ServerSocket ss = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            free = ss.getLocalPort();
        }
        assertThatThrownBy(() -> source(free).start(new CollectingSink()))
                .hasMessage("sf@127.0.0.1:" + free + ": connection refused (is the SerialForwarder running?)");
        try (ServerSocket http = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            CompletableFuture.runAsync(() -> {
                try (Socket c = http.accept()) {
                    c.getOutputStream().write("HTTP/1.1 400\r\n\r\n".getBytes());
                    c.getInputStream().read();
                } catch (IOException ignored) {
                    // the client hangs up
                }
            });
            assertThatThrownBy(() -> source(http.getLocalPort()).start(new CollectingSink()))
                    .hasMessageContaining("is not speaking a SerialForwarder protocol (first bytes 0x48 0x54");
        }
    }

    @Test
    void anUpstreamThatFallsSilentIsReconnectedAndTheStatusSaysWhy() throws Exception {
        Gateway g = gateway(GatewayConfig.OFF, 0);
        SilencePolicy quick =
                new SilencePolicy(Duration.ofMillis(300), 4, 5, Duration.ofMillis(600), Duration.ofSeconds(3));
        SfClientSource s = new SfClientSource("127.0.0.1", g.port(SfVersion.V2), FAST, Clock.systemUTC(), quick);
        open.add(s);
        CollectingSink k = new CollectingSink();
        s.start(k);
        await("client").atMost(WAIT).until(() -> g.status().clients().size() == 1);
        ScheduledExecutorService feeder = Executors.newSingleThreadScheduledExecutor();
        open.add(feeder::shutdownNow);
        byte[] f = FrameEncoder.encode(Packet.tinyos2(0x35, 0, 101, 0x7D, new byte[] {1}));
        var ticks = feeder.scheduleAtFixedRate(() -> g.onBytes(f, 0, f.length, 1), 0, 20, TimeUnit.MILLISECONDS);
        await("traffic learnt").atMost(WAIT).until(() -> k.frames.size() >= 20);
        ticks.cancel(false); // the upstream keeps its socket open and sends nothing more
        await("silence taken for a lost link")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(k.statuses.stream()
                                .anyMatch(st -> st.state() == State.RECONNECTING
                                        && st.message().contains("upstream silent: no packet for")))
                        .as(() -> k.statuses.toString())
                        .isTrue());
        await("reconnected")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(k.statuses.stream()
                                .anyMatch(st -> st.state() == State.CONNECTED
                                        && st.message().contains("after the upstream went silent")))
                        .as(() -> k.statuses.toString())
                        .isTrue());
        int before = k.frames.size();
        await("the new connection registered")
                .atMost(WAIT)
                .until(() -> g.status().clients().size() == 1);
        g.onBytes(f, 0, f.length, 1);
        await("packets again").atMost(WAIT).until(() -> k.frames.size() > before);
    }

    private static byte[] concat(byte[] a, byte[] b) {
        byte[] r = new byte[a.length + b.length];
        System.arraycopy(a, 0, r, 0, a.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }
}
