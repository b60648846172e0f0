package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.IntRange;

/** Properties of the framing over random packets, chunkings, noise and bit errors. */
class FrameCodecPropertiesTest {

    @Provide
    Arbitrary<Packet> packets() {
        Arbitrary<Packet> v1 = Combinators.combine(
                        Arbitraries.integers().between(0, 255),
                        Arbitraries.integers().between(0, 0xFFFF),
                        Arbitraries.integers().between(0, 255),
                        Arbitraries.bytes().array(byte[].class).ofMaxSize(Dialect.TINYOS1_MAX_PAYLOAD))
                .as(Packet::tinyos1);
        Arbitrary<Packet> v2 = Combinators.combine(
                        Arbitraries.integers().between(0, 255),
                        Arbitraries.integers().between(0, 0xFFFF),
                        Arbitraries.integers().between(0, 0xFFFF),
                        Arbitraries.integers().between(0, 255),
                        Arbitraries.bytes().array(byte[].class).ofMaxSize(40))
                .as(Packet::tinyos2);
        return Arbitraries.oneOf(v1, v2);
    }

    @Provide
    Arbitrary<List<Packet>> packetLists() {
        return packets().list().ofMaxSize(20);
    }

    @Property(tries = 300)
    void randomPacketsSurviveRandomChunkingAndNoise(@ForAll("packetLists") List<Packet> packets, @ForAll long seed) {
        Random rnd = new Random(seed);
        ByteArrayOutputStream stream = new ByteArrayOutputStream();
        for (Packet p : packets) {
            if (rnd.nextInt(3) == 0) {
                // noise between frames, then a flag so the noise cannot swallow the next frame's start
                byte[] noise = new byte[rnd.nextInt(20)];
                rnd.nextBytes(noise);
                stream.writeBytes(noise);
            }
            int style = rnd.nextInt(3);
            stream.writeBytes(
                    style == 0
                            ? FrameEncoder.encode(p)
                            : style == 1
                                    ? FrameEncoder.frame(
                                            FrameEncoder.content(p.dialect().packetNoAckByte(), -1, p),
                                            b -> rnd.nextInt(8) == 0)
                                    : FrameCodecTest.escapeEverything(FrameEncoder.encode(p)));
        }
        byte[] bytes = stream.toByteArray();
        List<Packet> got = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(f -> got.add(f.packet()));
        for (int i = 0; i < bytes.length; ) {
            int n = Math.min(bytes.length - i, 1 + rnd.nextInt(40));
            d.feed(bytes, i, n, 0);
            i += n;
        }
        // Noise may, very rarely, form a frame of its own; it can never replace or reorder ours.
        assertThat(got).containsSubsequence(packets);
        assertThat(got.size() - packets.size()).isLessThanOrEqualTo(packets.size() / 10 + 1);
    }

    /**
     * CRC-16-CCITT catches every one- and two-bit error of the unstuffed frame. Flips that make or break a flag
     * (0x7E) or an escape (0x7D) are outside that guarantee, as in every HDLC-framed link (TinyOS's too): a closing
     * flag hit merges the frame with the next one and the CRC then rejects the merge only with probability
     * 1 - 2^-16 (a seed found such a merge, the payload plus the first CRC byte, accepted). So they are left out.
     */
    @Property(tries = 60)
    void noSingleOrDoubleBitErrorIsAccepted(@ForAll("packets") Packet p) {
        byte[] wire = FrameEncoder.encode(p);
        int bits = wire.length * 8;
        for (int i = 0; i < bits; i++) {
            byte[] one = flip(wire, i, -1);
            if (keepsFraming(wire, one)) {
                assertNoAcceptedCorruption(one, p);
            }
            for (int j = i + 1; j < bits; j++) {
                byte[] two = flip(wire, i, j);
                if (keepsFraming(wire, two)) {
                    assertNoAcceptedCorruption(two, p);
                }
            }
        }
    }

    /** No byte is, or becomes, a flag or an escape: the corruption is a bit error of the unstuffed frame. */
    private static boolean keepsFraming(byte[] wire, byte[] corrupted) {
        for (int k = 0; k < wire.length; k++) {
            if (wire[k] != corrupted[k] && (framing(wire[k]) || framing(corrupted[k]))) {
                return false;
            }
        }
        return true;
    }

    private static boolean framing(byte b) {
        return b == 0x7E || b == 0x7D;
    }

    @Property(tries = 200)
    void messagesRoundTripThroughEncoder(@ForAll("packets") Packet p, @ForAll @IntRange(max = 255) int token) {
        List<Frame> frames = new ArrayList<>();
        FrameDecoder d = new FrameDecoder(frames::add);
        d.feed(FrameEncoder.encode(p));
        d.feed(FrameEncoder.encodeWithAck(p, token));
        assertThat(frames).extracting(Frame::packet).containsExactly(p, p);
        assertThat(frames.get(1).token()).isEqualTo(token);
    }

    private static byte[] flip(byte[] wire, int bitA, int bitB) {
        byte[] c = wire.clone();
        c[bitA >> 3] ^= (byte) (1 << (bitA & 7));
        if (bitB >= 0) {
            c[bitB >> 3] ^= (byte) (1 << (bitB & 7));
        }
        return c;
    }

    private static void assertNoAcceptedCorruption(byte[] corrupted, Packet original) {
        FrameDecoder d = new FrameDecoder(f -> {
            if (f.hasPacket()) {
                assertThat(f.packet()).as("a corrupted frame was accepted").isEqualTo(original);
            }
        });
        d.feed(corrupted);
        d.feed(new byte[] {0x7E}); // a following flag closes whatever the corruption left open
    }
}
