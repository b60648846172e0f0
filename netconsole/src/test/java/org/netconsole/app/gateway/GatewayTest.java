package org.netconsole.app.gateway;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.awaitility.Awaitility.await;

import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.net.InetAddress;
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
import org.netconsole.core.wire.Packet;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfPackets;
import org.netconsole.link.sf.SfVersion;

/** The gateway fed directly with serial bytes (no pty): fan-out, translation, refusals, slow clients. */
@Timeout(value = 60, unit = TimeUnit.SECONDS)
class GatewayTest extends GatewayFixture {

    static GatewayConfig ephemeral() {
        return GatewayConfig.defaults().withPorts(0, 0);
    }

    static Packet v1(int i) {
        return Packet.tinyos1(0x34, 0x007E, 0x7D, new byte[] {(byte) i, (byte) (i >> 8), 0x7E, 0x7D});
    }

    static Packet v2(int i) {
        return Packet.tinyos2(0x35, 0x007E, 0x0102 + i % 50, 0x7D, new byte[] {(byte) i, (byte) (i >> 8), 3});
    }

    @Test
    void everyClientGetsEveryPacketInItsOwnVersion() throws Exception {
        Gateway g = gateway(ephemeral());
        RawSfClient a1 = client(g, SfVersion.V1);
        RawSfClient b1 = client(g, SfVersion.V1);
        RawSfClient a2 = client(g, SfVersion.V2);
        RawSfClient b2 = client(g, SfVersion.V2);
        List<Packet> sent = new ArrayList<>();
        ByteArrayOutputStream serial = new ByteArrayOutputStream();
        for (int i = 0; i < 300; i++) {
            Packet p = i % 2 == 0 ? v1(i) : v2(i);
            sent.add(p);
            serial.writeBytes(FrameEncoder.encode(p));
            serial.write(0x55); // line noise between frames
        }
        byte[] bytes = serial.toByteArray();
        for (int off = 0; off < bytes.length; off += 7) { // odd chunks: frames span reads
            g.onBytes(bytes, off, Math.min(7, bytes.length - off), 1_000_000L);
        }
        for (RawSfClient c : List.of(a1, b1, a2, b2)) {
            await("300 packets")
                    .atMost(WAIT)
                    .untilAsserted(() -> assertThat(c.packets.size() == 300)
                            .as(() -> "got " + c.packets.size())
                            .isTrue());
        }
        for (int i = 0; i < 300; i++) {
            Packet p = sent.get(i);
            byte[] as1 = SfPackets.toSf(p.inDialect(Dialect.TINYOS1, 0));
            byte[] as2 = SfPackets.toSf(p.inDialect(Dialect.TINYOS2, 0));
            assertThat(a1.packets.get(i)).isEqualTo(as1);
            assertThat(b1.packets.get(i)).isEqualTo(as1);
            assertThat(a2.packets.get(i)).isEqualTo(as2);
            assertThat(b2.packets.get(i)).isEqualTo(as2);
        }
        // A 1.x packet seen by a 2.x client comes from the RelayMote (src 0x0000).
        assertThat(SfPackets.parse(SfVersion.V2, a2.packets.get(0)).src()).isZero();
        GatewayStatus st = g.status();
        assertThat(st.decoder().packets()).isEqualTo(300);
        assertThat(st.forwarded()).isEqualTo(1200);
        assertThat(st.dropped()).isZero();
        assertThat(st.clients())
                .extracting(GatewayStatus.Client::version)
                .containsExactlyInAnyOrder(SfVersion.V1, SfVersion.V1, SfVersion.V2, SfVersion.V2);
        assertThat(st.line()).contains("4 clients", "300 packets in", "1200 forwarded", "0 dropped");
    }

    @Test
    void a2xPacketTooBigFor1xIsCountedNotSent() throws Exception {
        Gateway g = gateway(ephemeral());
        RawSfClient c1 = client(g, SfVersion.V1);
        RawSfClient c2 = client(g, SfVersion.V2);
        feed(g, FrameEncoder.encode(Packet.tinyos2(0x35, 0, 1, 0x7D, new byte[40])));
        feed(g, FrameEncoder.encode(v1(1)));
        await("both packets at the 2.x client").atMost(WAIT).until(() -> c2.packets.size() == 2);
        await("the small one at the 1.x client").atMost(WAIT).until(() -> c1.packets.size() == 1);
        assertThat(g.status().untranslatable()).isEqualTo(1);
        assertThat(g.status().line()).contains("| 1 untranslatable |");
    }

    /** Good-CRC frames a SerialForwarder forwards though they are not packets of PROTOCOL.md. */
    static final byte[][] EDGE_1X = {
        hex("42 01 00 34 7D 03 AA BB"), // TOS_Msg length field 3, two data bytes
        hex("42 01 00"), // shorter than its header
        hex("41 09 01 00 34 7D 01 AA BB"), // with ack, length field 1, two data bytes
    };

    static final byte[][] EDGE_2X = {
        hex("45 01 FF FF 00 00 02 22 06 01 02"), // dispatch 0x01: not AM
        hex("45 00 FF FF 00 00 09 7D 06 AA"), // AM length field 9, one byte
        hex("44 05 02 00 01"), // with ack, dispatch 0x02, cut header
        hex("45 7E 7D"), // dispatch 0x7E, escaped on the wire
    };

    static byte[] hex(String s) {
        return java.util.HexFormat.of().parseHex(s.replace(" ", ""));
    }

    static byte[] after(byte[] content) {
        int from = content[0] == 0x41 || content[0] == 0x44 ? 2 : 1;
        return java.util.Arrays.copyOfRange(content, from, content.length);
    }

    @Test
    void everyGoodCrcPacketFrameReachesItsDialectsClientsByteForByte() throws Exception {
        Gateway g = gateway(ephemeral());
        RawSfClient c1 = client(g, SfVersion.V1);
        RawSfClient c2 = client(g, SfVersion.V2);
        byte[] longTosMsg = new byte[1 + 5 + 40];
        longTosMsg[0] = 0x42;
        longTosMsg[1] = 0x22;
        longTosMsg[3] = 0x34;
        longTosMsg[4] = 0x7D;
        longTosMsg[5] = 40;
        longTosMsg[6] = 0x7E; // first data byte
        ByteArrayOutputStream serial = new ByteArrayOutputStream();
        for (byte[] c : EDGE_1X) {
            serial.writeBytes(FrameEncoder.frame(c, b -> false));
        }
        serial.writeBytes(FrameEncoder.frame(longTosMsg, b -> false));
        for (byte[] c : EDGE_2X) {
            serial.writeBytes(FrameEncoder.frame(c, b -> false));
        }
        serial.writeBytes(FrameEncoder.frame(hex("FF 42"), b -> false)); // unknown protocol: not a packet frame
        serial.writeBytes(FrameEncoder.encode(v1(1)));
        feed(g, serial.toByteArray());
        await("1.x client: 3 edge frames, the long TOS_Msg, the packet")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(c1.packets.size() == 5)
                        .as(() -> "got " + c1.packets.size())
                        .isTrue());
        await("2.x client: 4 edge frames, the long TOS_Msg, the packet")
                .atMost(WAIT)
                .untilAsserted(() -> assertThat(c2.packets.size() == 6)
                        .as(() -> "got " + c2.packets.size())
                        .isTrue());
        for (int i = 0; i < EDGE_1X.length; i++) {
            assertThat(c1.packets.get(i)).isEqualTo(after(EDGE_1X[i]));
        }
        assertThat(c1.packets.get(3)).isEqualTo(after(longTosMsg));
        assertThat(c1.packets.get(4)).isEqualTo(SfPackets.toSf(v1(1)));
        // The long TOS_Msg in 2.x form: dispatch 0, dest BE, src 0 (the RelayMote), length, group, type.
        byte[] asV2 = c2.packets.get(0);
        assertThat(java.util.Arrays.copyOf(asV2, 9)).isEqualTo(hex("00 00 22 00 00 28 7D 34 7E"));
        assertThat(asV2).hasSize(8 + 40);
        for (int i = 0; i < EDGE_2X.length; i++) {
            assertThat(c2.packets.get(1 + i)).isEqualTo(after(EDGE_2X[i]));
        }
        assertThat(SfPackets.parse(SfVersion.V2, c2.packets.get(5)).src()).isZero();
        GatewayStatus st = g.status();
        // 1.x frames with a broken header have no 2.x form, 2.x frames no 1.x form.
        assertThat(st.untranslatable()).isEqualTo(EDGE_1X.length + EDGE_2X.length);
        assertThat(st.packetsIn()).isEqualTo(EDGE_1X.length + 1 + EDGE_2X.length + 1);
        assertThat(st.line()).contains("9 packets in", "11 forwarded", "7 untranslatable");
    }

    @Test
    void aReadOnlyGatewayAnswersTheLinkAcksMotesAskFor() throws Exception {
        List<byte[]> written = new CopyOnWriteArrayList<>();
        Gateway g = new Gateway(ephemeral(), written::add, log::add);
        g.start();
        open.add(g);
        assertThat(g.config().allowWrite()).isFalse();
        feed(g, FrameEncoder.encodeWithAck(v1(3), 0x21));
        feed(g, FrameEncoder.encodeWithAck(v2(4), 0x7E));
        feed(g, FrameEncoder.frame(EDGE_2X[2], b -> false)); // not a packet, but it asks for an ack
        feed(g, FrameEncoder.encode(v1(5))); // asks for none
        await("three acks").atMost(WAIT).until(() -> written.size() == 3);
        assertThat(written)
                .containsExactly(
                        FrameEncoder.encodeAck(Dialect.TINYOS1, 0x21),
                        FrameEncoder.encodeAck(Dialect.TINYOS2, 0x7E),
                        FrameEncoder.encodeAck(Dialect.TINYOS2, 0x05));
        assertThat(g.status().linkAcks()).isEqualTo(3);
        // Without a transport nothing is written (and nothing fails).
        Gateway silent = gateway(ephemeral());
        feed(silent, FrameEncoder.encodeWithAck(v1(3), 0x21));
        assertThat(silent.status().linkAcks()).isZero();
    }

    @Test
    void wrongVersionClientIsRefusedWithAHint() throws Exception {
        Gateway g = gateway(ephemeral());
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), g.port(SfVersion.V1))) {
            s.getOutputStream().write(new byte[] {'U', ' '});
            InputStream in = s.getInputStream();
            assertThat(in.readNBytes(2)).containsExactly('T', '!');
            assertThat(in.read()).as("gateway hangs up").isEqualTo(-1);
        }
        await("refusal logged").atMost(WAIT).until(() -> g.status().refused() == 1);
        assertThat(log)
                .anySatisfy(l -> assertThat(l)
                        .contains(
                                "refused: client speaks the TinyOS 2.x SerialForwarder protocol on a TinyOS 1.x port; connect it to port "
                                        + g.port(SfVersion.V2)));
        assertThat(g.status().clients()).isEmpty();
    }

    @Test
    void silentClientTimesOutInTheHandshake() throws Exception {
        Gateway g = gateway(ephemeral().withTimeouts(Duration.ofMillis(200), Duration.ofSeconds(30)));
        try (Socket s = new Socket(InetAddress.getLoopbackAddress(), g.port(SfVersion.V2))) {
            await("refusal").atMost(WAIT).until(() -> g.status().refused() == 1);
        }
        assertThat(log).anySatisfy(l -> assertThat(l).contains("sent no SerialForwarder handshake in time"));
    }

    @Test
    void readOnlyGatewayDropsClientPackets() throws Exception {
        Gateway g = gateway(ephemeral());
        RawSfClient c = client(g, SfVersion.V2);
        c.conn.writePacket(SfPackets.toSf(v2(7)), true);
        await("refused write").atMost(WAIT).until(() -> g.status().writesRefused() == 1);
        assertThat(g.status().fromClients()).isEqualTo(1);
        assertThat(log).anySatisfy(l -> assertThat(l).contains("read-only", "--allow-write"));
    }

    @Test
    void portTakenIsAClearError() throws Exception {
        try (ServerSocket taken = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            Gateway g = new Gateway(GatewayConfig.defaults().withPorts(0, taken.getLocalPort()), null, log::add);
            assertThatThrownBy(g::start).isInstanceOfSatisfying(Gateway.BindFailure.class, e -> {
                assertThat(e.version()).isEqualTo(SfVersion.V2);
                assertThat(e.getMessage())
                        .isEqualTo("TinyOS 2.x SerialForwarder port 127.0.0.1:" + taken.getLocalPort()
                                + " is taken (another SerialForwarder or gateway running?)");
            });
            g.close();
        }
    }

    @Test
    void deadClientNeverStallsTheReaderNorTheOthers() throws Exception {
        // A client that never reads: once its socket buffers are full its packets
        // are dropped, and after the stall timeout it is disconnected. The live client gets all.
        Gateway g = gateway(ephemeral().withTimeouts(Duration.ofSeconds(5), Duration.ofMillis(500)));
        RawSfClient live = client(g, SfVersion.V1);
        SfConnection dead = RawSfClient.silent(g.port(SfVersion.V2), 4096);
        open.add(dead);
        await("both clients").atMost(WAIT).until(() -> g.status().clients().size() == 2);
        int total = 0;
        byte[] chunk;
        {
            ByteArrayOutputStream b = new ByteArrayOutputStream();
            for (int i = 0; i < 2000; i++) {
                b.writeBytes(FrameEncoder.encode(Packet.tinyos1(0x34, 0x7E, 0x7D, new byte[29])));
            }
            chunk = b.toByteArray();
        }
        // Feed until the dead client has lost packets and, with traffic going on, has been
        // disconnected for not reading; each chunk waits for the live client only.
        long droppedDead = 0;
        while (g.status().clients().size() == 2) {
            feed(g, chunk);
            total += 2000;
            int expect = total;
            await("live client keeps up").atMost(WAIT).until(() -> live.packets.size() == expect);
            droppedDead = Math.max(droppedDead, droppedFor(g, SfVersion.V2));
            assertThat(total).as("dead client should be dropped").isLessThan(2_000_000);
        }
        assertThat(droppedDead).isPositive();
        assertThat(droppedFor(g, SfVersion.V1)).isZero();
        // the client is gone from the status before its leaving is logged (another thread)
        await("the dead client's leaving logged")
                .atMost(WAIT)
                .until(() -> log.stream().anyMatch(l -> l.contains("left (not reading for 0.5 s)")));
        GatewayStatus st = g.status();
        assertThat(st.dropped()).isPositive();
        assertThat(st.clients().get(0).sent()).isEqualTo(total);
    }

    private static long droppedFor(Gateway g, SfVersion v) {
        return g.status().clients().stream()
                .filter(c -> c.version() == v)
                .mapToLong(GatewayStatus.Client::dropped)
                .sum();
    }
}
