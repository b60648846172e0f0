package org.netconsole.link.dump;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HexFormat;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.wire.FrameEncoder;

/** A capture decoded in blocks on several threads prints exactly what one decoder prints. */
class CaptureBlocksTest {
    @TempDir
    Path dir;

    static final CaptureBlocks.Format FORMAT = DumpFormat.LINES;

    @Test
    void blocksOnThreadsGiveTheOutputAndCountersOfOneDecoder() throws Exception {
        SplittableRandom rnd = new SplittableRandom(4);
        ByteArrayOutputStream cap = new ByteArrayOutputStream();
        cap.writeBytes(new byte[] {0x11, 0x7D, 0x22}); // noise before the first flag
        cap.writeBytes(EveryMessageCapture.capture());
        for (int i = 0; i < 200; i++) {
            byte[] content = new byte[1 + rnd.nextInt(30)];
            rnd.nextBytes(content);
            content[0] = (byte) (rnd.nextBoolean() ? 0x45 : 0x42);
            byte[] f = FrameEncoder.frame(content, b -> rnd.nextInt(4) == 0); // raw frames, escapes anywhere
            if (rnd.nextInt(10) == 0) {
                f = java.util.Arrays.copyOf(f, f.length - 2); // cut: the next flag follows an escape or data
            }
            cap.writeBytes(f);
        }
        byte[] stretch = new byte[5000]; // no flag to cut at for a while
        java.util.Arrays.fill(stretch, (byte) 0x33);
        cap.writeBytes(stretch);
        cap.writeBytes(EveryMessageCapture.capture());
        PacketInput.Summary one =
                assertBlocksDecodeAsOne(cap.toByteArray(), new int[] {37, 200, 1000, CaptureBlocks.BLOCK, 1 << 18});
        assertThat(one.rawFrames()).isPositive();
        assertThat(one.frames().noiseBytes()).isEqualTo(3);
    }

    @Test
    void aCaptureThatEndsInsideAFrameDecodesAsOneDecoderDecodesIt() throws Exception {
        byte[] whole = EveryMessageCapture.capture();
        byte[] frame = FrameEncoder.frame(HexFormat.of().parseHex("42ffff0a7d227e34"), b -> true); // escapes
        for (String end : new String[] {"", "7d", "7d7e", "7e7d", "7e42"}) {
            for (int cut = 1; cut < frame.length; cut += 3) {
                ByteArrayOutputStream cap = new ByteArrayOutputStream();
                cap.writeBytes(whole);
                cap.writeBytes(java.util.Arrays.copyOf(frame, cut)); // the last frame cut short
                cap.writeBytes(HexFormat.of().parseHex(end));
                assertBlocksDecodeAsOne(cap.toByteArray(), new int[] {37, 200, CaptureBlocks.BLOCK});
            }
        }
    }

    /** The output and counters of {@code capture} in blocks of each size, on 1 and 3 threads, are one decoder's. */
    private PacketInput.Summary assertBlocksDecodeAsOne(byte[] capture, int[] blocks) throws Exception {
        Path file = dir.resolve("c.uart");
        Files.write(file, capture);
        AsciiBuffer seq = new AsciiBuffer(1 << 16);
        PacketInput.Summary one = PacketInput.read(file, p -> FORMAT.packet(seq, p), f -> FORMAT.raw(seq, f), n -> {});
        for (int block : blocks) {
            for (int workers : new int[] {1, 3}) {
                ByteArrayOutputStream out = new ByteArrayOutputStream();
                PacketInput.Summary s = CaptureBlocks.decode(file, workers, FORMAT, out, block, 3000);
                assertThat(out.toString())
                        .as("block %d, %d workers, %d bytes", block, workers, capture.length)
                        .isEqualTo(seq.toString());
                assertThat(s).isEqualTo(one);
            }
        }
        return one;
    }
}
