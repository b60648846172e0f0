package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.function.IntSupplier;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;

/**
 * The decoder unescapes a frame that lies whole in one chunk in a single pass and leaves every other
 * case (a frame cut by the chunk's end, an oversize frame, a {@code 7D 7E}) to its byte-at-a-time
 * state machine. Fed one byte at a time every frame goes through the state machine; fed whole or
 * in random slices, most take the one pass: all must see the same frames, rejections, raw frames
 * and counters.
 */
class FrameDecoderSlicesPropertiesTest {

    /** What a decoder told its listener, in order, and its counters at the end. */
    record Decoded(List<Object> events, DecoderCounters counters) {}

    static Decoded decode(byte[] capture, IntSupplier sliceSize) {
        List<Object> events = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(new FrameListener() {
            @Override
            public void onFrame(Frame frame) {
                events.add(frame);
            }

            @Override
            public void onRejected(long offset, Rejection why) {
                events.add(why + "@" + offset);
            }

            @Override
            public void onRawFrame(RawFrame frame) {
                events.add(frame);
            }
        });
        for (int i = 0; i < capture.length; ) {
            int n = Math.min(capture.length - i, sliceSize.getAsInt());
            d.feed(capture, i, n, 0);
            i += n;
        }
        return new Decoded(events, d.counters());
    }

    /**
     * A capture with what a serial line carries and what goes wrong on it: packets of both dialects
     * with and without ack, acks, extra escapes, every byte escaped, frames of any content and length
     * (short, malformed, unknown protocol, oversize), {@code 7D 7E} inside and at the end of frames,
     * bit flips, frames cut short, noise, lone flags and escapes.
     */
    static byte[] capture(Random rnd, int pieces) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (int k = 0; k < pieces; k++) {
            byte[] f;
            switch (rnd.nextInt(12)) {
                case 0, 1, 2 -> {
                    byte[] payload = new byte[rnd.nextInt(0, 30)];
                    rnd.nextBytes(payload);
                    f = FrameEncoder.encode(Packet.tinyos1(rnd.nextInt(256), rnd.nextInt(0x10000), 0x7D, payload));
                }
                case 3, 4 -> {
                    byte[] payload = new byte[rnd.nextInt(0, 60)];
                    rnd.nextBytes(payload);
                    Packet p = Packet.tinyos2(rnd.nextInt(256), rnd.nextInt(0x10000), 101, 0x7D, payload);
                    f = rnd.nextBoolean() ? FrameEncoder.encode(p) : FrameEncoder.encodeWithAck(p, rnd.nextInt(256));
                }
                case 5 ->
                    f = FrameEncoder.encodeAck(rnd.nextBoolean() ? Dialect.TINYOS1 : Dialect.TINYOS2, rnd.nextInt(256));
                case 6 -> {
                    byte[] payload = new byte[rnd.nextInt(0, 30)];
                    rnd.nextBytes(payload);
                    f = FrameCodecTest.escapeEverything(
                            FrameEncoder.encode(Packet.tinyos1(rnd.nextInt(256), 0xFFFF, 0x7D, payload)));
                }
                case 7 -> {
                    // any content of any length, 0x5E among the escaped values now and then
                    byte[] content = new byte[rnd.nextInt(0, 300)];
                    rnd.nextBytes(content);
                    if (content.length > 0 && rnd.nextBoolean()) {
                        content[0] = (byte) (0x40 + rnd.nextInt(6));
                    }
                    int every = rnd.nextInt(1, 9);
                    f = FrameEncoder.frame(content, b -> b % every == 0);
                }
                case 8 -> {
                    f = new byte[rnd.nextInt(1, 40)];
                    rnd.nextBytes(f); // noise
                }
                case 9 -> f = new byte[] {0x7D, 0x7E}; // an escape cut by a flag, or an escaped 0x5E
                case 10 -> f = new byte[] {(byte) (rnd.nextBoolean() ? 0x7E : 0x7D)};
                default -> {
                    byte[] payload = new byte[rnd.nextInt(0, 30)];
                    rnd.nextBytes(payload);
                    byte[] whole = FrameEncoder.encode(Packet.tinyos1(1, 2, 0x7D, payload));
                    f = java.util.Arrays.copyOf(whole, rnd.nextInt(1, whole.length)); // cut short
                }
            }
            if (rnd.nextInt(10) == 0) {
                f[rnd.nextInt(f.length)] ^= (byte) (1 << rnd.nextInt(8)); // a bit error
            }
            out.writeBytes(f);
        }
        return out.toByteArray();
    }

    @Property(tries = 400)
    void randomSlicesDecodeAsTheWholeCaptureAndAsOneByteAtATime(@ForAll long seed) {
        Random rnd = new Random(seed);
        byte[] capture = capture(rnd, rnd.nextInt(1, 60));
        Decoded whole = decode(capture, () -> capture.length);
        assertThat(decode(capture, () -> rnd.nextInt(1, 80))).isEqualTo(whole);
        assertThat(decode(capture, () -> 1)).isEqualTo(whole);
    }

    @Example
    void aLongCaptureDecodesTheSameInAnySlices() {
        Random rnd = new Random(13);
        byte[] capture = capture(rnd, 20_000);
        Decoded whole = decode(capture, () -> capture.length);
        assertThat(whole.counters().packets()).isGreaterThan(5_000);
        assertThat(whole.counters().crcErrors()).isPositive();
        assertThat(whole.counters().oversize()).isPositive();
        assertThat(whole.counters().malformed()).isPositive();
        assertThat(whole.counters().unknownProtocol()).isPositive();
        assertThat(whole.counters().shortFrames()).isPositive();
        assertThat(decode(capture, () -> rnd.nextInt(1, 600))).isEqualTo(whole);
        assertThat(decode(capture, () -> 1)).isEqualTo(whole);
    }

    /**
     * The one pass's edges: frames near {@link FrameDecoder#MAX_FRAME} (where its word scan stops eight bytes
     * short of the frame's room), escapes in a frame's last words and as a chunk's last byte, {@code 7D 7E} in
     * every position of a word, all cut in slices that end right after an escape or a few bytes before a flag.
     */
    @Property(tries = 200)
    void framesAtTheOnePasssEdgesDecodeAsOneByteAtATime(@ForAll long seed) {
        Random rnd = new Random(seed);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (int k = rnd.nextInt(1, 12); k > 0; k--) {
            byte[] content = new byte[rnd.nextInt(FrameDecoder.MAX_FRAME - 20, FrameDecoder.MAX_FRAME + 3)];
            rnd.nextBytes(content);
            content[0] = 0x42;
            for (int e = rnd.nextInt(0, 4); e > 0; e--) {
                content[content.length - 1 - rnd.nextInt(Math.min(24, content.length))] = 0x7D; // escaped on the wire
            }
            byte[] f = FrameEncoder.frame(content, b -> false);
            if (rnd.nextInt(3) == 0) {
                int at = rnd.nextInt(1, f.length - 1);
                f[at] = 0x7D; // an escape the next byte cannot follow: a flag or the chunk's end
                f[at + 1] = 0x7E;
            }
            out.writeBytes(f);
        }
        byte[] capture = out.toByteArray();
        Decoded bytewise = decode(capture, () -> 1);
        assertThat(decode(capture, () -> capture.length)).isEqualTo(bytewise);
        // slices that end at an escape, or within eight bytes of a special byte
        int[] from = {0};
        IntSupplier edges = () -> {
            int i = from[0];
            int next = i + 1;
            while (next < capture.length && capture[next - 1] != 0x7D && rnd.nextInt(40) != 0) {
                next++;
            }
            next = Math.min(capture.length, next + (rnd.nextBoolean() ? 0 : rnd.nextInt(0, 9)));
            from[0] = next;
            return next - i;
        };
        assertThat(decode(capture, edges)).isEqualTo(bytewise);
    }

    /**
     * Frames with runs of one to four extra flags between them, cut into slices that end right after a flag, inside a
     * run or right after it: the one pass skips a run up to the slice's end (its masked test) and must name the same
     * frame starts (rejection offsets) and frames as the byte-at-a-time state machine.
     */
    @Property(tries = 300)
    void flagRunsAtSliceEndsDecodeAsOneByteAtATime(@ForAll long seed) {
        Random rnd = new Random(seed);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        List<Integer> flags = new ArrayList<>();
        for (int k = 0; k < 60; k++) {
            byte[] payload = new byte[rnd.nextInt(0, 30)];
            rnd.nextBytes(payload);
            byte[] f = FrameEncoder.encode(Packet.tinyos1(rnd.nextInt(256), rnd.nextInt(0x10000), 0x7D, payload));
            if (rnd.nextInt(4) == 0) {
                f[rnd.nextInt(1, f.length - 1)] ^= 0x01; // a CRC error: rejected at its frame start
            }
            out.writeBytes(f);
            for (int n = rnd.nextInt(0, 5); n > 0; n--) {
                out.write(0x7E);
            }
        }
        byte[] capture = out.toByteArray();
        for (int i = 0; i < capture.length; i++) {
            if (capture[i] == 0x7E) {
                flags.add(i + 1);
            }
        }
        int[] cuts = {0};
        Decoded sliced = decode(capture, () -> {
            // the next slice ends just after a randomly chosen later flag
            int from = cuts[0];
            int later = flags.stream()
                    .filter(e -> e > from)
                    .skip(rnd.nextInt(0, 4))
                    .findFirst()
                    .orElse(capture.length);
            cuts[0] = later;
            return Math.max(1, later - from);
        });
        assertThat(sliced).isEqualTo(decode(capture, () -> 1));
    }
}
