package org.netconsole.core.msg;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HexFormat;
import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Builders;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.junit.jupiter.api.Test;
import org.netconsole.core.wire.Packet;

class MessageCodecTest {

    static Arbitrary<Integer> u8() {
        return Arbitraries.integers().between(0, 0xFF);
    }

    static Arbitrary<Integer> u16() {
        return Arbitraries.integers().between(0, 0xFFFF);
    }

    static Arbitrary<Integer> i16() {
        return Arbitraries.integers().between(Short.MIN_VALUE, Short.MAX_VALUE);
    }

    static Arbitrary<Integer> tick() {
        return Arbitraries.integers().between(0, Line.MAX_TICK);
    }

    @Provide
    Arbitrary<Line> lines() {
        Arbitrary<Line> header = Combinators.combine(
                        tick(),
                        u16(),
                        Arbitraries.integers().between(1, 0xFFFF),
                        i16(),
                        i16(),
                        Arbitraries.longs().between(0, 0xFFFFFFFFL))
                .as(Line.Header::new);
        Arbitrary<Line> sample = Combinators.combine(
                        Arbitraries.of(Line.SampleKind.class), tick(), i16(), i16(), i16(), i16(), i16(), i16())
                .as(Line.Sample::new);
        Arbitrary<Line> event = Combinators.combine(
                        tick(), Arbitraries.integers().between(1, 3))
                .as(Line.Event::new);
        return Arbitraries.oneOf(header, sample, event);
    }

    @Provide
    Arbitrary<Message> messages() {
        Arbitrary<Message.Neighbour> neighbour =
                Combinators.combine(u16(), u8()).as(Message.Neighbour::new);
        Arbitrary<Message> telemetry = Builders.withBuilder(() -> new Object[10])
                .use(u16())
                .in((a, v) -> {
                    a[0] = v;
                    return a;
                })
                .use(u16())
                .in((a, v) -> {
                    a[1] = v;
                    return a;
                })
                .use(u8())
                .in((a, v) -> {
                    a[2] = v;
                    return a;
                })
                .use(u8())
                .in((a, v) -> {
                    a[3] = v;
                    return a;
                })
                .use(u16())
                .in((a, v) -> {
                    a[4] = v;
                    return a;
                })
                .use(Arbitraries.longs().between(0, 0xFFFFFFFFL))
                .in((a, v) -> {
                    a[5] = v;
                    return a;
                })
                .use(i16())
                .in((a, v) -> {
                    a[6] = v;
                    return a;
                })
                .use(i16())
                .in((a, v) -> {
                    a[7] = v;
                    return a;
                })
                .use(u8())
                .in((a, v) -> {
                    a[8] = v;
                    return a;
                })
                .use(neighbour.list().ofMaxSize(3))
                .in((a, v) -> {
                    a[9] = v;
                    return a;
                })
                .build(a -> {
                    @SuppressWarnings("unchecked")
                    List<Message.Neighbour> n = (List<Message.Neighbour>) a[9];
                    return new Message.Telemetry(
                            (int) a[0],
                            (int) a[1],
                            (int) a[2],
                            (int) a[3],
                            (int) a[4],
                            (long) a[5],
                            (int) a[6],
                            (int) a[7],
                            (int) a[8],
                            n);
                });
        return Arbitraries.oneOf(
                Combinators.combine(u16(), u8(), u16(), u8()).as(Message.NavPing::new),
                Combinators.combine(u16(), u16(), u8()).as(Message.NavPingReply::new),
                Combinators.combine(u16(), u8(), u16(), lines()).as(Message.NavDump::new),
                Combinators.combine(u16(), u16(), u8(), u16()).as(Message.NavDumpAck::new),
                Combinators.combine(u16(), u16(), u8(), u8(), u16(), lines()).as(Message.Exfil::new),
                telemetry,
                Combinators.combine(u16(), u8(), u8(), u16(), i16(), i16()).as(Message.Control::new),
                Combinators.combine(u16(), u16(), u8(), u8()).as(Message.ControlAck::new));
    }

    @Property(tries = 2000)
    void everyMessageRoundTrips(@ForAll("messages") Message m) {
        byte[] payload = m.encodePayload();
        assertThat(payload.length).isLessThanOrEqualTo(29);
        Message back = MessageCodec.decode(m.am(), payload);
        assertThat(back).isEqualTo(m);
        assertThat(back.encodePayload()).isEqualTo(payload);
        assertThat(back.typeName()).isEqualTo(MessageCodec.typeName(m.am()));
    }

    @Property(tries = 1000)
    void everyLineRoundTripsByteForByte(@ForAll("lines") Line line) {
        byte[] b = line.encode();
        assertThat(b).hasSize(Line.SIZE);
        assertThat(Line.decode(b)).isEqualTo(line);
    }

    @Property(tries = 2000)
    void randomPayloadsNeverThrow(@ForAll("amTypes") int am, @ForAll byte[] payload) {
        Message m = MessageCodec.decode(am, payload);
        assertThat(m).isNotNull();
        if (!(m instanceof Message.Malformed)) {
            assertThat(m.encodePayload()).isEqualTo(payload); // strict decoding is a bijection
        }
    }

    @Provide
    Arbitrary<Integer> amTypes() {
        return Arbitraries.integers().between(0x2E, 0x39);
    }

    @Test
    void exfilFieldsAtTheirProtocolOffsets() {
        // origin 0x0102, navmote 0x8001, session 3, hops 2, lineSeq 0x1234, line 'M' tick 0x000102
        byte[] p = HexFormat.of()
                .parseHex("0201" + "0180" + "03" + "02" + "3412" + "4d" + "020100" + "e803" + "0000" + "3000" + "f401"
                        + "0000" + "9cff");
        Message m = MessageCodec.decode(Message.AM_EXFIL, p);
        assertThat(m)
                .isEqualTo(new Message.Exfil(
                        0x0102,
                        0x8001,
                        3,
                        2,
                        0x1234,
                        new Line.Sample(Line.SampleKind.MAX, 0x102, 1000, 0, 48, 500, 0, -100)));
    }

    @Test
    void telemetryWithNeighboursIncludingANavMote() {
        Message.Telemetry t = new Message.Telemetry(
                101,
                0,
                1,
                0x0F,
                7,
                123456L,
                100,
                10,
                1,
                List.of(new Message.Neighbour(0, 250), new Message.Neighbour(0x8001, 90)));
        byte[] p = t.encodePayload();
        assertThat(p).hasSize(18 + 6);
        Message.Telemetry back = (Message.Telemetry) MessageCodec.decode(Message.AM_TELEMETRY, p);
        assertThat(back.neighbours().get(1).isNavMote()).isTrue();
        assertThat(back.flag(Message.Telemetry.FLAG_RECEIVING_DUMP)).isTrue();
    }

    @Test
    void malformedPayloadsAreValuesNotExceptions() {
        assertThat(MessageCodec.decode(Message.AM_EXFIL, new byte[23])).isInstanceOf(Message.Malformed.class);
        byte[] badKind = new Message.Exfil(1, 0x8001, 1, 1, 5, new Line.Event(3, 1)).encodePayload();
        badKind[8] = 'Z';
        assertThat(((Message.Malformed) MessageCodec.decode(Message.AM_EXFIL, badKind)).reason())
                .contains("unknown line kind");
        byte[] tooManyNeighbours = new byte[18 + 12];
        tooManyNeighbours[17] = 4;
        assertThat(MessageCodec.decode(Message.AM_TELEMETRY, tooManyNeighbours)).isInstanceOf(Message.Malformed.class);
        byte[] reserved = new Message.NavDump(1, 1, 1, new Line.Event(0, 2)).encodePayload();
        reserved[3] = 1;
        assertThat(MessageCodec.decode(Message.AM_NAV_DUMP, reserved)).isInstanceOf(Message.Malformed.class);
        assertThat(MessageCodec.decode(0x99, new byte[] {1, 2})).isEqualTo(new Message.Raw(0x99, new byte[] {1, 2}));
    }

    @Test
    void packetDecoderCountsMalformedAndUnknown() {
        java.util.List<ReceivedPacket> got = new java.util.ArrayList<>();
        PacketDecoder d = new PacketDecoder(got::add);
        byte[] a = org.netconsole.core.wire.FrameEncoder.encode(Packet.tinyos1(Message.AM_EXFIL, 0, 0x7D, new byte[5]));
        byte[] b = org.netconsole.core.wire.FrameEncoder.encode(Packet.tinyos1(0x99, 0, 0x7D, new byte[5]));
        d.onBytes(a, 0, a.length, 1);
        d.onBytes(b, 0, b.length, 2);
        assertThat(got).hasSize(2);
        assertThat(d.malformedMessages()).isEqualTo(1);
        assertThat(d.unknownAm()).isEqualTo(1);
        assertThat(got.get(1).timeMicros()).isEqualTo(2);
    }
}
