package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/**
 * Good-CRC frames that are not packets of PROTOCOL.md reach the listener with their bytes (a
 * SerialForwarder forwards them); the CRC, the in-place fast path and the buffered path agree.
 */
class RawFrameTest {

    static byte[] hex(String s) {
        return HexFormat.of().parseHex(s.replace(" ", ""));
    }

    /** Everything a decoder tells its listener, in order, as text. */
    static final class Recorder implements FrameListener {
        final List<String> events = new ArrayList<>();
        final List<RawFrame> raw = new ArrayList<>();

        @Override
        public void onFrame(Frame f) {
            events.add("frame " + f);
        }

        @Override
        public void onRejected(long offset, Rejection why) {
            events.add("rejected " + offset + " " + why);
        }

        @Override
        public void onRawFrame(RawFrame f) {
            raw.add(f);
            events.add("raw " + f);
        }
    }

    static Recorder decode(byte[] stream) {
        Recorder r = new Recorder();
        new FrameDecoder(r).feed(stream);
        return r;
    }

    @Test
    void everyGoodCrcFrameThatIsNotAPacketIsDeliveredRaw() {
        byte[][] contents = {
            hex("42 FF FF 0A 22 03 34 12"), // 1.x length field 3, two data bytes
            hex("42 01 00"), // 1.x shorter than its header
            hex("45 01 FF FF 00 00 02 7D 06 AA BB"), // 2.x dispatch 0x01, not AM
            hex("45 00 FF FF 00 00 09 7D 06 AA BB"), // 2.x AM length field 9, two bytes
            hex("44 07 00 FF"), // 2.x packet-with-ack, header cut
            hex("FF 42"), // unknown protocol (P_UNKNOWN answering 0x42)
            hex("40 01 02"), // 1.x ack with a byte too many
        };
        List<byte[]> wire = new ArrayList<>();
        for (byte[] c : contents) {
            wire.add(FrameEncoder.frame(c, b -> false));
        }
        byte[] longTosMsg = new byte[1 + 5 + 40];
        longTosMsg[0] = 0x42;
        longTosMsg[5] = 40; // a TOS_Msg of 40 data bytes: another platform's TOSH_DATA_LENGTH
        wire.add(FrameEncoder.frame(longTosMsg, b -> false));
        Recorder r = decode(FrameCodecTest.concat(wire.toArray(byte[][]::new)));
        assertThat(r.raw).hasSize(contents.length + 1);
        for (int i = 0; i < contents.length; i++) {
            assertThat(r.raw.get(i).content()).isEqualTo(contents[i]);
        }
        assertThat(r.raw.get(contents.length).content()).isEqualTo(longTosMsg);
        assertThat(r.raw)
                .extracting(RawFrame::reason)
                .containsExactly(
                        "TOS_Msg length field 3 does not match its 2 data bytes",
                        "TOS_Msg of 2 bytes is shorter than its 5-byte header",
                        "dispatch byte 0x01 is not an AM packet (0x00)",
                        "serial AM length field 9 does not match its 2 payload bytes",
                        "serial packet of 2 bytes is shorter than its dispatch byte and 7-byte AM header",
                        "unknown protocol byte 0xFF",
                        "tinyos1 ack frame of 3 bytes, expected protocol byte and token",
                        "TOS_Msg of 40 data bytes, more than the 29 of PROTOCOL.md");
        long offset = 0;
        for (int i = 0; i < wire.size(); i++) {
            assertThat(r.raw.get(i).offset()).isEqualTo(offset);
            offset += wire.get(i).length;
        }
        // The counters keep their meaning: these were and are malformed or unknown.
        FrameDecoder d = new FrameDecoder(f -> {});
        d.feed(FrameCodecTest.concat(wire.toArray(byte[][]::new)));
        assertThat(d.counters().malformed()).isEqualTo(6);
        assertThat(d.counters().unknownProtocol()).isEqualTo(2);
        assertThat(d.counters().frames()).isZero();
    }

    @Test
    void rawFrameKnowsItsDialectTokenAndSerialForwarderBytes() {
        RawFrame withAck = new RawFrame(0, 0, hex("44 07 01 FF"), "x");
        assertThat(withAck.dialect()).isEqualTo(Dialect.TINYOS2);
        assertThat(withAck.isPacketFrame()).isTrue();
        assertThat(withAck.wantsAck()).isTrue();
        assertThat(withAck.token()).isEqualTo(7);
        assertThat(withAck.data()).isEqualTo(hex("01 FF"));
        RawFrame plain = new RawFrame(0, 0, hex("42 01 00"), "x");
        assertThat(plain.wantsAck()).isFalse();
        assertThat(plain.token()).isEqualTo(-1);
        assertThat(plain.data()).isEqualTo(hex("01 00"));
        RawFrame unknown = new RawFrame(0, 0, hex("FF 42"), "x");
        assertThat(unknown.dialect()).isNull();
        assertThat(unknown.isPacketFrame()).isFalse();
        assertThat(new RawFrame(0, 0, hex("40 01 02"), "x").isPacketFrame()).isFalse();
    }

    @Test
    void crcSlicedEightBytesAStepEqualsTheBitwiseDefinition() {
        SplittableRandom rnd = new SplittableRandom(3);
        for (int n = 0; n < 300; n++) {
            byte[] b = new byte[n];
            rnd.nextBytes(b);
            int off = n == 0 ? 0 : rnd.nextInt(n);
            assertThat(Crc16.of(b, off, n - off)).as("length %d", n - off).isEqualTo(bitwise(b, off, n - off));
        }
    }

    static int bitwise(byte[] b, int off, int len) {
        int crc = 0;
        for (int i = off; i < off + len; i++) {
            crc ^= (b[i] & 0xFF) << 8;
            for (int k = 0; k < 8; k++) {
                crc = (crc & 0x8000) != 0 ? (crc << 1) ^ 0x1021 : crc << 1;
            }
            crc &= 0xFFFF;
        }
        return crc;
    }

    @Test
    void inPlaceAndBufferedPathsTellTheListenerTheSameStory() {
        // Valid frames of both dialects, raw frames, escapes, 7D 7E, cut frames, oversize and noise,
        // fed whole (mostly in place), in random chunks and a byte at a time (always buffered).
        SplittableRandom rnd = new SplittableRandom(11);
        for (int round = 0; round < 40; round++) {
            byte[] stream = junkyStream(rnd, 400);
            Recorder whole = decode(stream);
            Recorder bytes = new Recorder();
            FrameDecoder one = new FrameDecoder(bytes);
            for (int i = 0; i < stream.length; i++) {
                one.feed(stream, i, 1, 0);
            }
            Recorder chunks = new Recorder();
            FrameDecoder ch = new FrameDecoder(chunks);
            for (int i = 0; i < stream.length; ) {
                int n = Math.min(stream.length - i, 1 + rnd.nextInt(90));
                ch.feed(stream, i, n, 0);
                i += n;
            }
            FrameDecoder w = new FrameDecoder(f -> {});
            w.feed(stream);
            assertThat(bytes.events).as("round %d byte by byte", round).isEqualTo(whole.events);
            assertThat(chunks.events).as("round %d in chunks", round).isEqualTo(whole.events);
            assertThat(ch.counters()).isEqualTo(w.counters());
            assertThat(one.counters()).isEqualTo(w.counters());
        }
    }

    @Test
    void aCaptureCutAtBlockStartsDecodesAsOneStream() {
        // Cut wherever lastBlockStart allows, each block to its own decoder: the same frames, raw
        // frames, rejections, offsets and summed counters as one decoder over the whole stream.
        SplittableRandom rnd = new SplittableRandom(17);
        for (int round = 0; round < 40; round++) {
            byte[] stream = junkyStream(rnd, 300);
            Recorder whole = decode(stream);
            FrameDecoder w = new FrameDecoder(f -> {});
            w.feed(stream);
            Recorder blocks = new Recorder();
            DecoderCounters sum = DecoderCounters.ZERO;
            int start = 0;
            boolean first = true;
            while (true) {
                int want = Math.min(stream.length, start + 1 + rnd.nextInt(400));
                int cut = want >= stream.length ? -1 : FrameDecoder.lastBlockStart(stream, start + 1, want);
                int end = cut < 0 ? stream.length : cut + 1;
                if (cut < 0 && want < stream.length) {
                    continue; // no place to cut yet: a longer block
                }
                FrameDecoder d = first ? new FrameDecoder(blocks) : new FrameDecoder(blocks, start);
                d.feed(stream, first ? start : start + 1, end - (first ? start : start + 1), 0);
                sum = sum.plus(d.counters());
                if (cut < 0) {
                    break;
                }
                start = cut;
                first = false;
            }
            assertThat(blocks.events).as("round %d", round).isEqualTo(whole.events);
            assertThat(sum).isEqualTo(w.counters());
        }
    }

    @Test
    void noBlockStartsRightAfterAnEscape() {
        assertThat(FrameDecoder.lastBlockStart(hex("7E 01 7D 7E 02"), 0, 5)).isEqualTo(-1);
        assertThat(FrameDecoder.lastBlockStart(hex("7E 01 7E 7D 7E"), 1, 5)).isEqualTo(2);
    }

    static byte[] junkyStream(SplittableRandom rnd, int items) {
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        for (int k = 0; k < items; k++) {
            int kind = rnd.nextInt(12);
            byte[] payload = new byte[rnd.nextInt(kind == 0 ? 246 : 30)];
            rnd.nextBytes(payload);
            byte[] f = switch (kind) {
                case 0 -> FrameEncoder.encode(Packet.tinyos2(rnd.nextInt(256), rnd.nextInt(65536), 3, 0x7D, payload));
                case 1, 2, 3 ->
                    FrameEncoder.encode(Packet.tinyos1(
                            rnd.nextInt(256),
                            rnd.nextInt(65536),
                            0x7D,
                            java.util.Arrays.copyOf(payload, Math.min(payload.length, 29))));
                case 4 -> FrameEncoder.encodeWithAck(Packet.tinyos2(0x34, 1, 2, 0x7D, payload), rnd.nextInt(256));
                case 5 -> { // raw: random content with a good CRC
                    byte[] c = new byte[1 + rnd.nextInt(40)];
                    rnd.nextBytes(c);
                    c[0] = (byte) new int[] {0x42, 0x45, 0x41, 0x44, 0x40, 0xFF}[rnd.nextInt(6)];
                    yield FrameEncoder.frame(c, b -> false);
                }
                case 6 ->
                    FrameCodecTest.escapeEverything(FrameEncoder.encode(Packet.tinyos1(
                            0x5E, 0x5E7E, 0x7D, java.util.Arrays.copyOf(payload, Math.min(payload.length, 29)))));
                case 7 -> { // cut short, possibly right after an escape
                    byte[] whole = FrameEncoder.encode(Packet.tinyos2(0x7D, 0x7E7D, 0x7E, 0x7D, payload));
                    yield java.util.Arrays.copyOf(whole, 1 + rnd.nextInt(whole.length - 1));
                }
                case 8 -> { // oversize
                    byte[] big = new byte[258 + rnd.nextInt(40)];
                    rnd.nextBytes(big);
                    for (int i = 0; i < big.length; i++) {
                        if (big[i] == 0x7E) {
                            big[i] = 0x11;
                        }
                    }
                    big[0] = 0x7E;
                    yield big;
                }
                case 9 -> { // corrupted
                    byte[] g = FrameEncoder.encode(Packet.tinyos1(
                            0x34, 0, 0x7D, java.util.Arrays.copyOf(payload, Math.min(payload.length, 29))));
                    g[1 + rnd.nextInt(g.length - 2)] ^= (byte) (1 << rnd.nextInt(8));
                    yield g;
                }
                case 10 -> { // noise
                    byte[] noise = new byte[rnd.nextInt(20)];
                    rnd.nextBytes(noise);
                    yield noise;
                }
                default -> hex("7E 7E 7D 7E");
            };
            out.writeBytes(f);
        }
        return out.toByteArray();
    }
}
