package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import org.junit.jupiter.api.Test;

class FrameCodecTest {

    static byte[] hex(String s) {
        return HexFormat.of().parseHex(s.replace(" ", ""));
    }

    static List<Frame> decodeAll(byte[] bytes, FrameDecoder[] out) {
        List<Frame> frames = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(frames::add);
        d.feed(bytes);
        if (out != null) {
            out[0] = d;
        }
        return frames;
    }

    @Test
    void crcCheckValue() {
        assertThat(Crc16.of("123456789".getBytes(StandardCharsets.US_ASCII))).isEqualTo(0x31C3);
    }

    @Test
    void tinyos1ExampleFromProtocolMd() {
        byte[] wire = hex("7E 42 FF FF 0A 22 02 34 12 72 81 7E");
        List<Frame> frames = decodeAll(wire, null);
        assertThat(frames).hasSize(1);
        Frame f = frames.get(0);
        assertThat(f.offset()).isZero();
        assertThat(f.kind()).isEqualTo(Frame.Kind.PACKET);
        Packet p = f.packet();
        assertThat(p).isEqualTo(Packet.tinyos1(0x0A, 0xFFFF, 0x22, hex("3412")));
        assertThat(p.hasSrc()).isFalse();
        assertThat(FrameEncoder.encode(p)).isEqualTo(wire);
    }

    @Test
    void tinyos2ExampleFromProtocolMd() {
        byte[] wire = hex("7E 45 00 BE EF 00 00 05 7D 5D 06 01 02 03 04 05 B6 8B 7E");
        List<Frame> frames = decodeAll(wire, null);
        assertThat(frames).hasSize(1);
        Packet p = frames.get(0).packet();
        assertThat(p).isEqualTo(Packet.tinyos2(6, 0xBEEF, 0, 0x7D, hex("0102030405")));
        assertThat(FrameEncoder.encode(p)).isEqualTo(wire);
    }

    @Test
    void bothDialectsInterleavedOnOneStreamWithOffsets() {
        byte[] a = hex("7E 42 FF FF 0A 22 02 34 12 72 81 7E");
        byte[] b = hex("7E 45 00 BE EF 00 00 05 7D 5D 06 01 02 03 04 05 B6 8B 7E");
        byte[] noise = hex("01 02 03");
        byte[] stream = concat(a, noise, b, a);
        List<Frame> frames = decodeAll(stream, null);
        assertThat(frames)
                .extracting(Frame::dialect)
                .containsExactly(Dialect.TINYOS1, Dialect.TINYOS2, Dialect.TINYOS1);
        assertThat(frames)
                .extracting(Frame::offset)
                .containsExactly(0L, (long) a.length + noise.length, (long) a.length + noise.length + b.length);
    }

    @Test
    void aFrameMaySpanChunksDownToSingleBytes() {
        byte[] wire = hex("7E 45 00 BE EF 00 00 05 7D 5D 06 01 02 03 04 05 B6 8B 7E");
        List<Frame> frames = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(frames::add);
        for (int i = 0; i < wire.length; i++) {
            d.feed(wire, i, 1, 1000L + i);
        }
        assertThat(frames).hasSize(1);
        assertThat(frames.get(0).timeMicros()).isEqualTo(1000L + wire.length - 1);
    }

    @Test
    void badCrcIsCountedAndTheNextFrameStillDecodes() {
        byte[] bad = hex("7E 42 FF FF 0A 22 02 34 13 72 81 7E");
        byte[] good = hex("7E 42 FF FF 0A 22 02 34 12 72 81 7E");
        FrameDecoder[] d = new FrameDecoder[1];
        List<Frame> frames = decodeAll(concat(bad, good), d);
        assertThat(frames).hasSize(1);
        assertThat(d[0].counters().crcErrors()).isEqualTo(1);
        assertThat(d[0].counters().frames()).isEqualTo(1);
    }

    @Test
    void oversizeFrameIsDiscardedAndDecoderResynchronises() {
        byte[] huge = new byte[300];
        java.util.Arrays.fill(huge, (byte) 0x11);
        byte[] good = hex("7E 42 FF FF 0A 22 02 34 12 72 81 7E");
        FrameDecoder[] d = new FrameDecoder[1];
        List<Frame> frames = decodeAll(concat(hex("7E"), huge, good), d);
        assertThat(frames).hasSize(1);
        assertThat(d[0].counters().oversize()).isEqualTo(1);
    }

    @Test
    void frameOfExactly256UnescapedBytesIsKept() {
        // 2.x: proto(1) + dispatch(1) + header(7) + payload(245) + crc(2) = 256
        Packet p = Packet.tinyos2(0x40, 1, 2, 0x7D, new byte[245]);
        List<Frame> frames = decodeAll(FrameEncoder.encode(p), null);
        assertThat(frames).extracting(Frame::packet).containsExactly(p);
        Packet tooBig = Packet.tinyos2(0x40, 1, 2, 0x7D, new byte[246]);
        FrameDecoder[] d = new FrameDecoder[1];
        assertThat(decodeAll(FrameEncoder.encode(tooBig), d)).isEmpty();
        assertThat(d[0].counters().oversize()).isEqualTo(1);
    }

    @Test
    void truncatedFrameCostsOnlyItself() {
        byte[] good = hex("7E 42 FF FF 0A 22 02 34 12 72 81 7E");
        byte[] cut = java.util.Arrays.copyOf(good, 7); // opening flag and part of the header, then a new frame
        FrameDecoder[] d = new FrameDecoder[1];
        List<Frame> frames = decodeAll(concat(cut, good), d);
        assertThat(frames).hasSize(1);
        assertThat(d[0].counters().crcErrors()).isEqualTo(1);
    }

    @Test
    void shortFramesAreIgnoredAndUnknownProtocolCounted() {
        byte[] unknown = FrameEncoder.frame(new byte[] {(byte) 0xFF, 1, 2}, b -> false);
        FrameDecoder[] d = new FrameDecoder[1];
        List<Frame> frames = decodeAll(concat(hex("7E 01 02 7E"), unknown), d);
        assertThat(frames).isEmpty();
        assertThat(d[0].counters().shortFrames()).isEqualTo(1);
        assertThat(d[0].counters().unknownProtocol()).isEqualTo(1);
    }

    @Test
    void lengthFieldThatDisagreesWithTheFrameIsMalformed() {
        byte[] content = hex("42 FF FF 0A 22 03 34 12"); // says 3 bytes, carries 2
        FrameDecoder[] d = new FrameDecoder[1];
        assertThat(decodeAll(FrameEncoder.frame(content, b -> false), d)).isEmpty();
        assertThat(d[0].counters().malformed()).isEqualTo(1);
    }

    @Test
    void ackFramesAndPacketsWithAckCarryTheirToken() {
        Packet p = Packet.tinyos1(0x36, 0x0101, 0x7D, new byte[10]);
        List<Frame> frames = decodeAll(
                concat(
                        FrameEncoder.encodeWithAck(p, 0x7E),
                        FrameEncoder.encodeAck(Dialect.TINYOS1, 0x7E),
                        FrameEncoder.encodeAck(Dialect.TINYOS2, 5)),
                null);
        assertThat(frames)
                .extracting(Frame::kind)
                .containsExactly(Frame.Kind.PACKET_ACK, Frame.Kind.ACK, Frame.Kind.ACK);
        assertThat(frames).extracting(Frame::token).containsExactly(0x7E, 0x7E, 5);
        assertThat(frames.get(0).packet()).isEqualTo(p);
    }

    @Test
    void escapingOfAnyByteIsAccepted() {
        Packet p = Packet.tinyos2(0x34, 0, 0x0102, 0x7D, hex("7e7d00ff20"));
        byte[] wire = FrameEncoder.frame(FrameEncoder.content(0x45, -1, p), b -> true);
        assertThat(decodeAll(wire, null)).extracting(Frame::packet).containsExactly(p);
    }

    static byte[] concat(byte[]... parts) {
        int n = 0;
        for (byte[] p : parts) {
            n += p.length;
        }
        byte[] out = new byte[n];
        int o = 0;
        for (byte[] p : parts) {
            System.arraycopy(p, 0, out, o, p.length);
            o += p.length;
        }
        return out;
    }

    /** Escapes every byte of the frame body, 0x5E included (7D 7E on the wire), as some encoders may. */
    static byte[] escapeEverything(byte[] wire) {
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        out.write(0x7E);
        byte[] body = java.util.Arrays.copyOfRange(wire, 1, wire.length - 1);
        java.util.List<Integer> plain = new java.util.ArrayList<>();
        for (int i = 0; i < body.length; i++) {
            int b = body[i] & 0xFF;
            plain.add(b == 0x7D ? (body[++i] & 0xFF) ^ 0x20 : b);
        }
        for (int b : plain) {
            out.write(0x7D);
            out.write(b ^ 0x20);
        }
        out.write(0x7E);
        return out.toByteArray();
    }

    @Test
    void anEscaped5EWhichPutsA7EOnTheWireIsStillData() {
        Packet p = Packet.tinyos1(0x5E, 0x5E5E, 0x5E, hex("5e7e5e7d5e"));
        byte[] wire = escapeEverything(FrameEncoder.encode(p));
        assertThat(wire).containsSequence(0x7D, 0x7E);
        FrameDecoder[] d = new FrameDecoder[1];
        List<Frame> frames = decodeAll(concat(wire, wire), d);
        assertThat(frames).extracting(Frame::packet).containsExactly(p, p);
        assertThat(frames.get(1).offset()).isEqualTo(wire.length);
        assertThat(d[0].counters().crcErrors()).isZero();
    }

    @Test
    void aFrameCutRightAfterAnEscapeLosesOnlyItself() {
        byte[] good = hex("7E 45 00 BE EF 00 00 05 7D 5D 06 01 02 03 04 05 B6 8B 7E");
        int cut = 9; // ... 7D | (5D never came): the next frame's flag follows the escape
        byte[] stream = concat(java.util.Arrays.copyOf(good, cut), good, good);
        FrameDecoder[] d = new FrameDecoder[1];
        List<Frame> frames = decodeAll(stream, d);
        assertThat(frames).hasSize(2);
        assertThat(frames).extracting(Frame::offset).containsExactly((long) cut, (long) cut + good.length);
        assertThat(d[0].counters().crcErrors()).isEqualTo(1);
    }

    @Test
    void aCutEscapeBeforeAMaximalFrameStillYieldsTheFrame() {
        Packet big = Packet.tinyos2(0x40, 1, 2, 0x11, new byte[245]); // 256 unescaped bytes
        byte[] wire = FrameEncoder.encode(big);
        byte[] stream = concat(hex("7E 45 00 01 7D"), wire);
        List<Frame> frames = decodeAll(stream, null);
        assertThat(frames).extracting(Frame::packet).containsExactly(big);
    }
}
