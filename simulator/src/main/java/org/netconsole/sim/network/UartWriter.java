package org.netconsole.sim.network;

import java.io.ByteArrayOutputStream;
import java.util.List;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.sim.Rng;

/**
 * A base station's UART: every packet it forwards becomes one frame of the chosen dialect
 * (FrameEncoder). Line noise may sit between frames and a frame may be corrupted (bit errors:
 * the CRC rejects it, so that copy never reaches the PC); the capture may start and end mid-frame.
 * Noise bytes never contain the flag and corrupted frames are checked to decode to nothing, so the
 * packets the PC decodes are exactly the ones reported as delivered.
 */
public final class UartWriter {

    /** A packet to put on the UART, as the base station forwards it. */
    public record Outgoing(double t, int am, int dest, int src, byte[] payload) {
        public static Outgoing of(double t, int src, int dest, Message m) {
            return new Outgoing(t, m.am(), dest, src, m.encodePayload());
        }
    }

    /**
     * The capture bytes and, per outgoing packet, whether its frame is intact and the offset where
     * its frame (with any noise burst before it) starts.
     */
    public record Result(byte[] bytes, boolean[] delivered, int[] offsets, long noiseBytes, int corruptedFrames) {}

    private UartWriter() {}

    public static Result write(
            List<Outgoing> packets,
            Dialect dialect,
            int group,
            double corruptFraction,
            double noisePerMinute,
            boolean truncatedEnds,
            Rng rng) {
        // (the capture may also start with the tail of a frame sent before it began)
        ByteArrayOutputStream out = new ByteArrayOutputStream(packets.size() * 40 + 64);
        boolean[] delivered = new boolean[packets.size()];
        int[] offsets = new int[packets.size()];
        long noise = 0;
        int corrupted = 0;
        int lastFrameLength = 0;
        if (truncatedEnds && !packets.isEmpty()) {
            byte[] f = frame(packets.get(0), dialect, group);
            int cut = 2 + rng.nextInt(Math.max(1, f.length - 3));
            out.write(f, cut, f.length - cut); // the tail of a frame that began before the capture
            // (counted with the first frame's bytes in the timeline)
        }
        double span = packets.isEmpty()
                ? 0
                : packets.get(packets.size() - 1).t() - packets.get(0).t();
        double noisePerFrame = packets.isEmpty() ? 0 : noisePerMinute * (span / 60) / packets.size();
        for (int i = 0; i < packets.size(); i++) {
            offsets[i] = out.size();
            if (rng.chance(noisePerFrame)) {
                byte[] n = noise(rng);
                out.writeBytes(n);
                noise += n.length;
            }
            byte[] f = frame(packets.get(i), dialect, group);
            if (rng.chance(corruptFraction)) {
                f = corrupt(f, rng);
                corrupted++;
            } else {
                delivered[i] = true;
            }
            out.writeBytes(f);
            lastFrameLength = f.length;
        }
        byte[] bytes = out.toByteArray();
        if (truncatedEnds && !packets.isEmpty()) {
            // the capture stopped while the last frame was on the wire
            int keep = 1 + rng.nextInt(lastFrameLength - 2);
            bytes = java.util.Arrays.copyOf(bytes, bytes.length - lastFrameLength + keep);
            delivered[packets.size() - 1] = false;
        }
        return new Result(bytes, delivered, offsets, noise, corrupted);
    }

    public static byte[] frame(Outgoing o, Dialect dialect, int group) {
        Packet p = dialect == Dialect.TINYOS1
                ? Packet.tinyos1(o.am(), o.dest(), group, o.payload())
                : Packet.tinyos2(o.am(), o.dest(), o.src() & 0xFFFF, group, o.payload());
        return FrameEncoder.encode(p);
    }

    /** A burst of 1..40 random non-flag bytes that, between two flags, decodes to no frame. */
    private static byte[] noise(Rng rng) {
        while (true) {
            byte[] b = new byte[1 + rng.nextInt(40)];
            for (int i = 0; i < b.length; i++) {
                int v;
                do {
                    v = rng.nextInt(256);
                } while (v == 0x7E);
                b[i] = (byte) v;
            }
            byte[] framed = new byte[b.length + 2];
            framed[0] = 0x7E;
            System.arraycopy(b, 0, framed, 1, b.length);
            framed[framed.length - 1] = 0x7E;
            if (validFrames(framed) == 0) {
                return b;
            }
        }
    }

    /** Flips one to three bits inside the frame (never the flags) until no valid frame is left. */
    private static byte[] corrupt(byte[] frame, Rng rng) {
        while (true) {
            byte[] f = frame.clone();
            int flips = 1 + rng.nextInt(3);
            for (int k = 0; k < flips; k++) {
                int pos = 1 + rng.nextInt(f.length - 2);
                f[pos] ^= (byte) (1 << rng.nextInt(8));
            }
            if (validFrames(f) == 0) {
                return f;
            }
        }
    }

    private static long validFrames(byte[] b) {
        long[] n = {0};
        FrameDecoder d = new FrameDecoder(fr -> n[0]++);
        d.feed(b);
        return n[0];
    }
}
