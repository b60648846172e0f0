package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/**
 * A frame's CRC check read as the CRC of all its bytes against a residue tells good frames from bad exactly as the
 * CRC of the bytes before the last two does, computed bit by bit ({@link RawFrameTest}'s oracle), at every offset
 * and length.
 */
class Crc16PropertiesTest {

    private static boolean oracle(byte[] b, int off, int n) {
        return n >= 2
                && RawFrameTest.bitwise(b, off, n - 2) == ((b[off + n - 2] & 0xFF) | (b[off + n - 1] & 0xFF) << 8);
    }

    @Property(tries = 2000)
    void agreesWithTheBitwiseCrcOnGoodAndBrokenFrames(
            @ForAll long seed, @ForAll @IntRange(max = 300) int n, @ForAll @IntRange(max = 12) int off) {
        Random rnd = new Random(seed);
        byte[] b = new byte[off + n + rnd.nextInt(3)];
        rnd.nextBytes(b);
        if (n >= 2 && rnd.nextInt(3) > 0) { // a good frame, then now and then one bit or byte wrong
            int crc = RawFrameTest.bitwise(b, off, n - 2);
            b[off + n - 2] = (byte) crc;
            b[off + n - 1] = (byte) (crc >>> 8);
            if (rnd.nextInt(4) == 0) {
                b[off + rnd.nextInt(n)] ^= (byte) (rnd.nextBoolean() ? 1 << rnd.nextInt(8) : rnd.nextInt(1, 256));
            }
        }
        assertThat(Crc16.endsInOwnCrc(b, off, n)).isEqualTo(oracle(b, off, n));
        assertThat(Crc16.of(b, off, n)).isEqualTo(RawFrameTest.bitwise(b, off, n));
    }

    @Property(tries = 500)
    void everyOneBitErrorIsCaught(@ForAll long seed, @ForAll @IntRange(min = 2, max = 64) int n) {
        Random rnd = new Random(seed);
        byte[] b = new byte[n];
        rnd.nextBytes(b);
        int crc = RawFrameTest.bitwise(b, 0, n - 2);
        b[n - 2] = (byte) crc;
        b[n - 1] = (byte) (crc >>> 8);
        assertThat(Crc16.endsInOwnCrc(b, 0, n)).isTrue();
        for (int bit = 0; bit < 8 * n; bit++) {
            b[bit >>> 3] ^= (byte) (1 << (bit & 7));
            assertThat(Crc16.endsInOwnCrc(b, 0, n)).as("bit %d", bit).isFalse();
            b[bit >>> 3] ^= (byte) (1 << (bit & 7));
        }
    }
}
