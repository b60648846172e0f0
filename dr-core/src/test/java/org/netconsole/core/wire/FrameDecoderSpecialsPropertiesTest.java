package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/**
 * The eight-bytes-a-step search of the unescaping marks exactly the bytes the byte-at-a-time state machine treats as
 * a flag or an escape: the old per-byte compares are the oracle, for every byte in every lane.
 */
class FrameDecoderSpecialsPropertiesTest {

    private static long oneByteAtATime(long v) {
        long marks = 0;
        for (int k = 0; k < 8; k++) {
            int b = (int) (v >>> (8 * k)) & 0xFF;
            if (b == FrameDecoder.FLAG || b == FrameDecoder.ESCAPE) {
                marks |= 0x80L << (8 * k);
            }
        }
        return marks;
    }

    @Example
    void everyByteValueInEveryLane() {
        for (int lane = 0; lane < 8; lane++) {
            for (int b = 0; b < 256; b++) {
                for (long around : new long[] {0, -1L, 0x7E7E7E7E7E7E7E7EL, 0x7D7D7D7D7D7D7D7DL, 0x7C7F7C7F7C7F7C7FL}) {
                    long v = around & ~(0xFFL << (8 * lane)) | (long) b << (8 * lane);
                    assertThat(FrameDecoder.specials(v)).as("%016x", v).isEqualTo(oneByteAtATime(v));
                }
            }
        }
    }

    @Property(tries = 3000)
    void wordsNearTheSpecialBytes(@ForAll("nearSpecial") long v) {
        assertThat(FrameDecoder.specials(v)).isEqualTo(oneByteAtATime(v));
    }

    @Property(tries = 3000)
    void anyWord(@ForAll long v) {
        assertThat(FrameDecoder.specials(v)).isEqualTo(oneByteAtATime(v));
    }

    /** Words whose bytes are mostly 7C-7F and FC-FF, the values the bit tests must tell apart. */
    @Provide
    Arbitrary<Long> nearSpecial() {
        Arbitrary<Integer> b = Arbitraries.frequencyOf(
                net.jqwik.api.Tuple.of(4, Arbitraries.integers().between(0x7C, 0x7F)),
                net.jqwik.api.Tuple.of(2, Arbitraries.integers().between(0xFC, 0xFF)),
                net.jqwik.api.Tuple.of(1, Arbitraries.integers().between(0, 255)));
        return b.list().ofSize(8).map(bytes -> {
            long v = 0;
            for (int k = 0; k < 8; k++) {
                v |= (long) bytes.get(k) << (8 * k);
            }
            return v;
        });
    }
}
