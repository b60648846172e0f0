package org.netconsole.app.gateway;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.awaitility.Awaitility.await;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfHandshake;
import org.netconsole.link.sf.SfPlatform;
import org.netconsole.link.sf.SfVersion;

/** Issue 13 section 3, case by case on loopback: clients that try to push the gateway over. */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class GatewayRobustnessTest extends GatewayFixture {

    static GatewayConfig config(int maxClients, Duration handshake) {
        GatewayConfig d = GatewayConfig.defaults();
        return new GatewayConfig(
                d.bind(),
                0,
                0,
                false,
                Dialect.TINYOS1,
                d.queuePackets(),
                d.platform(),
                maxClients,
                handshake,
                d.stallTimeout());
    }

    Socket raw(int port) throws IOException {
        Socket s = new Socket(InetAddress.getLoopbackAddress(), port);
        s.setSoTimeout((int) WAIT.toMillis());
        open.add(s);
        return s;
    }

    static long gatewayThreads() {
        return Thread.getAllStackTraces().keySet().stream()
                .filter(t -> t.getName().startsWith("gw-"))
                .count();
    }

    @Test
    void theClientLimitCountsConnectionsAtAcceptNotAfterTheirHandshake() throws Exception {
        Gateway g = gateway(config(5, Duration.ofSeconds(10)));
        List<Socket> sockets = new ArrayList<>();
        for (int i = 0; i < 12; i++) {
            sockets.add(raw(g.port(SfVersion.V2))); // none has handshaken yet
        }
        await("7 refused at accept")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(g.status().refused() == 7)
                        .as(() -> "refused " + g.status().refused())
                        .isTrue());
        List<Socket> admitted = new ArrayList<>();
        for (Socket s : sockets) {
            byte[] opening = s.getInputStream().readNBytes(2);
            if (opening.length == 2) {
                assertThat(opening).containsExactly('U', ' ');
                admitted.add(s);
            }
        }
        assertThat(admitted).hasSize(5);
        for (Socket s : admitted) {
            s.getOutputStream().write(new byte[] {'U', ' '});
        }
        await("the 5 handshaken").atMost(WAIT).until(() -> g.status().clients().size() == 5);
        Socket sixth = raw(g.port(SfVersion.V1));
        assertThat(sixth.getInputStream().read())
                .as("closed at once, no opening")
                .isEqualTo(-1);
        assertThat(g.status().clients()).hasSize(5);
        assertThat(log).anySatisfy(l -> assertThat(l).contains("refused: already 5 clients"));
        // One leaves: its place is free again.
        admitted.get(0).close();
        await("a place free").atMost(WAIT).until(() -> g.status().clients().size() == 4);
        Socket again = raw(g.port(SfVersion.V2));
        assertThat(again.getInputStream().readNBytes(2)).containsExactly('U', ' ');
    }

    @Test
    void halfOpenConnectionsHoldNoThreadAndTheirRefusalsAreLoggedRarely() throws Exception {
        long before = gatewayThreads();
        Gateway g = gateway(config(64, Duration.ofSeconds(30)));
        for (int i = 0; i < 300; i++) {
            raw(i % 2 == 0 ? g.port(SfVersion.V1) : g.port(SfVersion.V2)); // connect, say nothing
        }
        await("236 refused over the limit")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(g.status().refused() == 236)
                        .as(() -> "refused " + g.status().refused())
                        .isTrue());
        // The accept/handshake thread and the timer: not one thread per connection.
        assertThat(gatewayThreads() - before).isLessThanOrEqualTo(2);
        assertThat(log.stream().filter(l -> l.contains("refused"))).hasSizeLessThanOrEqualTo(2);
        assertThat(g.status().clients()).isEmpty();
    }

    @Test
    void refusalsOfDifferentKindsAreEachLoggedAtOnce() throws Exception {
        Gateway g = gateway(config(64, Duration.ofSeconds(5)));
        try (Socket wrong = raw(g.port(SfVersion.V1))) {
            wrong.getOutputStream().write(new byte[] {'U', ' '});
            await("wrong version refused").atMost(WAIT).until(() -> g.status().refused() == 1);
        }
        try (Socket garbage = raw(g.port(SfVersion.V2))) {
            garbage.getOutputStream().write("GET / HTTP/1.0\r\n\r\n".getBytes());
            await("garbage refused").atMost(WAIT).until(() -> g.status().refused() == 2);
        }
        await("both reasons in the log")
                .atMost(WAIT)
                .until(() -> log.stream().filter(l -> l.contains("refused")).count() == 2);
        assertThat(log)
                .anySatisfy(l -> assertThat(l).contains("speaks the TinyOS 2.x SerialForwarder protocol"))
                .anySatisfy(
                        l -> assertThat(l).contains("not speaking a SerialForwarder protocol (first bytes 0x47 0x45"));
    }

    @Test
    void oneDeadlineForTheWholeHandshake() throws Exception {
        Gateway g = gateway(config(64, Duration.ofMillis(600)));
        Socket s = raw(g.port(SfVersion.V1));
        OutputStream out = s.getOutputStream();
        InputStream in = s.getInputStream();
        assertThat(in.readNBytes(2)).containsExactly('T', '!');
        // 'T' '!' and a 4-byte platform, one byte every 200 ms: each byte well within 600 ms, the
        // whole handshake (1.2 s) not.
        byte[] hello = {'T', '!', 1, 0, 0, 0};
        try {
            for (byte b : hello) {
                out.write(b);
                out.flush();
                Thread.sleep(200); // the dribbling client is the case under test
            }
        } catch (IOException closed) {
            // the gateway hung up first
        }
        await("refused").atMost(WAIT).until(() -> g.status().refused() == 1);
        assertThat(g.status().clients()).isEmpty();
        assertThat(log).anySatisfy(l -> assertThat(l).contains("sent no SerialForwarder handshake in time"));
    }

    @Test
    void theQueueIsBoundedAndTakesMemoryOnlyAsItFills() throws Exception {
        assertThatThrownBy(() -> GatewayConfig.defaults().withQueue(2_000_000_000))
                .hasMessageContaining("1..65536");
        try (ServerSocket ss = new ServerSocket(0, 1, InetAddress.getLoopbackAddress());
                Socket a = new Socket(InetAddress.getLoopbackAddress(), ss.getLocalPort());
                Socket b = ss.accept()) {
            SfConnection conn = SfConnection.established(
                    b, new SfHandshake.Negotiated(SfVersion.V2, SfHandshake.INITIAL_VERSION, SfPlatform.UNKNOWN));
            var mx = (com.sun.management.ThreadMXBean) java.lang.management.ManagementFactory.getThreadMXBean();
            long id = Thread.currentThread().getId();
            long before = mx.getThreadAllocatedBytes(id);
            ClientSession s = new ClientSession(1, conn, GatewayConfig.MAX_QUEUE, 0);
            long allocated = mx.getThreadAllocatedBytes(id) - before;
            assertThat(allocated).as("bytes allocated for a 65536-packet queue").isLessThan(16_384);
            for (int i = 0; i < GatewayConfig.MAX_QUEUE + 10; i++) {
                s.offer(new byte[] {1});
            }
            assertThat(s.queued()).isEqualTo(GatewayConfig.MAX_QUEUE);
            assertThat(s.snapshot().dropped()).isEqualTo(10);
            s.close();
        }
    }

    @Test
    void anyErrorInASessionClosesIt() throws Exception {
        // A log that fails while the session starts (a broken GUI log sink, say): the client is
        // told by its socket closing, and its place is given back.
        List<String> lines = new CopyOnWriteArrayList<>();
        Gateway g = new Gateway(config(1, Duration.ofSeconds(5)), null, line -> {
            lines.add(line);
            if (line.contains(" connected (")) {
                throw new IllegalStateException("log sink broken");
            }
        });
        g.start();
        open.add(g);
        RawSfClient c = new RawSfClient(g.port(SfVersion.V2));
        open.add(c);
        await("the client sees its socket closed").atMost(WAIT).until(() -> c.failure != null);
        await("the place is free").atMost(WAIT).until(() -> g.status().clients().isEmpty());
        // the session leaves the status before its leaving is logged (another thread)
        await("the leaving logged")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(lines.stream()
                                .anyMatch(l -> l.contains("internal error") && l.contains("log sink broken")))
                        .as(lines::toString)
                        .isTrue());
        Socket next = raw(g.port(SfVersion.V2));
        assertThat(next.getInputStream().readNBytes(2))
                .as("the one place is free again")
                .containsExactly('U', ' ');
    }

    @Test
    void aReadOnlyGatewayDropsAClientThatFloodsItAndKeepsServingTheOthers() throws Exception {
        Gateway g = gateway(config(64, Duration.ofSeconds(5)));
        RawSfClient listener = new RawSfClient(g.port(SfVersion.V1));
        open.add(listener);
        Socket s = new Socket(InetAddress.getLoopbackAddress(), g.port(SfVersion.V2));
        open.add(s);
        SfConnection flood = SfConnection.connect(s, SfPlatform.MICA2, Duration.ofSeconds(5));
        await("both clients").atMost(WAIT).until(() -> g.status().clients().size() == 2);
        byte[] packet = new byte[20];
        int sent = 0;
        try {
            for (; sent < 200_000 && !flood.socket().isClosed(); sent++) {
                flood.writePacket(packet, false);
            }
            flood.flush();
        } catch (IOException e) {
            // the gateway hung up on it
        }
        await("the flooding client dropped")
                .atMost(WAIT)
                .until(() -> g.status().clients().size() == 1);
        await("its dropping logged")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(
                                log.stream().anyMatch(l -> l.contains("packets at once") && l.contains("disconnected")))
                        .as(log::toString)
                        .isTrue());
        assertThat(g.status().fromClients())
                .as("counted, then cut off")
                .isLessThan(sent)
                .isGreaterThan(1000);
        feed(g, FrameEncoder.encode(GatewayTest.v1(1)));
        await("the other client still served").atMost(WAIT).until(() -> listener.packets.size() == 1);
    }

    @Test
    void bindingToAnAddressThisMachineLacksSaysSo() throws Exception {
        Gateway g = new Gateway(
                config(64, Duration.ofSeconds(5)).withBind(InetAddress.getByName("192.0.2.1")), null, log::add);
        assertThatThrownBy(g::start)
                .isInstanceOf(Gateway.BindFailure.class)
                .hasMessageStartingWith("cannot listen on 192.0.2.1:0: 192.0.2.1 is not an address of this machine")
                .hasMessageContaining("127.0.0.1")
                .hasMessageNotContaining("taken");
        g.close();
        // and a port really taken still says so
        try (ServerSocket taken = new ServerSocket()) {
            taken.bind(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0));
            Gateway h = new Gateway(GatewayConfig.defaults().withPorts(taken.getLocalPort(), 0), null, log::add);
            assertThatThrownBy(h::start).hasMessageContaining("is taken");
            h.close();
        }
    }
}
