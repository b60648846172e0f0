package org.netconsole.link.dump;

import java.io.ByteArrayOutputStream;
import java.util.SplittableRandom;
import org.netconsole.core.wire.FrameEncoder;

/**
 * A large deterministic capture built byte by byte, so it holds what an encoder of records cannot
 * make: payloads of every known AM type with random field values and random lengths, NAV_DUMPs with
 * a reserved byte set, lines of every kind and of unknown kinds, headers with rate 0, events with
 * bad codes or padding, TELEMETRY with 0..5 neighbours, both dialects, packets with ack, acks,
 * frames that are not packets (1.x length mismatch, 2.x dispatch not 0, unknown protocol bytes),
 * extra escapes, corrupted frames and noise. Its `decode` output before the table-driven writer is
 * the golden one (DecodeGoldenTest).
 */
public final class MixedCapture {
    private static final int[] LENGTHS = {6, 5, 22, 7, 24, -1, 10, 6};

    private MixedCapture() {}

    public static byte[] capture(int size, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        ByteArrayOutputStream out = new ByteArrayOutputStream(size + 512);
        while (out.size() < size) {
            byte[] content = content(rnd);
            int escapeMask = rnd.nextInt(8) == 0 ? rnd.nextInt(256) : -1;
            byte[] f = FrameEncoder.frame(content, b -> escapeMask >= 0 && (b & 0x0F) == (escapeMask & 0x0F));
            if (rnd.nextInt(150) == 0) {
                f[1 + rnd.nextInt(f.length - 2)] ^= 1 << rnd.nextInt(8);
            }
            if (rnd.nextInt(300) == 0) {
                f = java.util.Arrays.copyOf(f, 1 + rnd.nextInt(f.length - 1)); // cut short
            }
            out.writeBytes(f);
            if (rnd.nextInt(60) == 0) {
                byte[] noise = new byte[rnd.nextInt(1, 20)];
                rnd.nextBytes(noise);
                out.writeBytes(noise);
            }
        }
        return out.toByteArray();
    }

    private static byte[] content(SplittableRandom rnd) {
        int r = rnd.nextInt(100);
        if (r < 3) { // an ack
            return new byte[] {(byte) (rnd.nextBoolean() ? 0x40 : 0x43), (byte) rnd.nextInt(256)};
        }
        if (r < 5) { // an unknown protocol byte, or a short or odd frame
            byte[] b = new byte[rnd.nextInt(1, 12)];
            rnd.nextBytes(b);
            return b;
        }
        boolean v2 = rnd.nextInt(3) == 0;
        boolean ack = rnd.nextInt(6) == 0;
        int type = rnd.nextInt(10) < 6 ? 4 : rnd.nextInt(8);
        byte[] payload = payload(rnd, type);
        if (!v2 && payload.length > 29 && rnd.nextInt(4) != 0) {
            v2 = true;
        }
        ByteArrayOutputStream c = new ByteArrayOutputStream(payload.length + 12);
        c.write(v2 ? (ack ? 0x44 : 0x45) : (ack ? 0x41 : 0x42));
        if (ack) {
            c.write(rnd.nextInt(256));
        }
        int am = rnd.nextInt(20) == 0 ? rnd.nextInt(256) : 0x30 + type;
        int length = payload.length;
        if (rnd.nextInt(80) == 0) {
            length = rnd.nextInt(256); // a length field that disagrees: not a packet
        }
        if (v2) {
            c.write(rnd.nextInt(60) == 0 ? 1 + rnd.nextInt(255) : 0);
            c.write(rnd.nextInt(256));
            c.write(rnd.nextInt(256));
            c.write(rnd.nextInt(256));
            c.write(rnd.nextInt(256));
            c.write(length);
            c.write(rnd.nextInt(256));
            c.write(am);
        } else {
            c.write(rnd.nextInt(256));
            c.write(rnd.nextInt(256));
            c.write(am);
            c.write(rnd.nextInt(4) == 0 ? rnd.nextInt(256) : 0x7D);
            c.write(length);
        }
        c.writeBytes(payload);
        byte[] b = c.toByteArray();
        if (!v2 && am >= 0x30 && am <= 0x37 && rnd.nextInt(30) == 0) {
            b[3 + (ack ? 1 : 0)] = (byte) (0x30 + rnd.nextInt(8)); // another known AM on this payload
        }
        return b;
    }

    private static byte[] payload(SplittableRandom rnd, int type) {
        int length = LENGTHS[type];
        if (type == 5) { // TELEMETRY: 18 + 3n, n mostly 0..3
            int n = rnd.nextInt(10) == 0 ? rnd.nextInt(4, 6) : rnd.nextInt(4);
            length = 18 + 3 * n;
            byte[] p = random(rnd, length);
            p[17] = (byte) n;
            if (rnd.nextInt(20) == 0) {
                p[17] = (byte) rnd.nextInt(256);
            }
            return maybeResize(rnd, p);
        }
        byte[] p = random(rnd, length);
        if (type == 2) {
            p[3] = rnd.nextInt(20) == 0 ? (byte) rnd.nextInt(256) : 0;
            line(rnd, p, 6);
        } else if (type == 4) {
            line(rnd, p, 8);
        }
        return maybeResize(rnd, p);
    }

    private static void line(SplittableRandom rnd, byte[] p, int at) {
        int k = rnd.nextInt(100);
        byte kind = k < 35
                ? (byte) 'M'
                : k < 70
                        ? (byte) 'm'
                        : k < 80 ? (byte) 'R' : k < 88 ? (byte) 'H' : k < 96 ? (byte) 'E' : (byte) rnd.nextInt(256);
        p[at] = kind;
        if (kind == 'H' && rnd.nextInt(10) == 0) {
            p[at + 6] = 0;
            p[at + 7] = 0; // rate 0
        } else if (kind == 'E') {
            p[at + 4] = (byte) (rnd.nextInt(8) == 0 ? rnd.nextInt(256) : 1 + rnd.nextInt(3));
            for (int i = 5; i < 16; i++) {
                p[at + i] = 0;
            }
            if (rnd.nextInt(8) == 0) {
                p[at + 5 + rnd.nextInt(11)] = (byte) rnd.nextInt(1, 256);
            }
        }
    }

    private static byte[] maybeResize(SplittableRandom rnd, byte[] p) {
        if (rnd.nextInt(40) != 0) {
            return p;
        }
        return java.util.Arrays.copyOf(p, Math.max(0, p.length + rnd.nextInt(-3, 4)));
    }

    private static byte[] random(SplittableRandom rnd, int n) {
        byte[] b = new byte[n];
        rnd.nextBytes(b);
        return b;
    }
}
