package org.netconsole.core.wire;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class JunkStreamTest {

    @Test
    void hundredMegabytesOfJunkNeitherThrowsNorHangs() {
        SplittableRandom rnd = new SplittableRandom(42);
        long[] frames = {0};
        FrameDecoder d = new FrameDecoder(f -> frames[0]++);
        byte[] chunk = new byte[1 << 16];
        long total = 100L * 1024 * 1024;
        for (long fed = 0; fed < total; fed += chunk.length) {
            for (int i = 0; i < chunk.length; i += 8) {
                long r = rnd.nextLong();
                for (int k = 0; k < 8; k++) {
                    chunk[i + k] = (byte) (r >>> (8 * k));
                }
            }
            // Sprinkle flags and escapes so the junk exercises every decoder state.
            for (int k = 0; k < 600; k++) {
                chunk[rnd.nextInt(chunk.length)] = rnd.nextBoolean() ? (byte) 0x7E : (byte) 0x7D;
            }
            d.feed(chunk, 0, chunk.length, fed);
        }
        DecoderCounters c = d.counters();
        assertThat(c.bytes()).isEqualTo(total);
        assertThat(c.crcErrors() + c.oversize() + c.shortFrames()).isPositive();
        // A random candidate passes CRC-16 with p = 1/65536 and must then fit a header: rare.
        assertThat(c.packets()).isLessThan(c.crcErrors() / 1000 + 10);
    }
}
