package org.netconsole.core.wire;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;
import java.nio.ByteOrder;

/**
 * CRC-16/XMODEM (poly 0x1021, init 0, no reflection, no final XOR), as the TinyOS UART framing uses.
 * Eight bytes per step (slicing-by-8): the table lookups of one step do not wait on each other, so
 * a frame's CRC costs a fraction of the one-byte-at-a-time loop.
 */
public final class Crc16 {
    // T[k * 256 + x]: the CRC contribution of byte x followed by k zero bytes; one flat array so the
    // JIT sees its length and drops the bounds checks.
    private static final char[] T = new char[8 * 256];
    private static final VarHandle LONGS = MethodHandles.byteArrayViewVarHandle(long[].class, ByteOrder.LITTLE_ENDIAN);
    // RESIDUE[c]: the register after a message and its right CRC (low byte first) whose two bytes XOR to c.
    private static final char[] RESIDUE = new char[256];

    static {
        for (int i = 0; i < 256; i++) {
            int crc = i << 8;
            for (int b = 0; b < 8; b++) {
                crc = (crc & 0x8000) != 0 ? (crc << 1) ^ 0x1021 : crc << 1;
            }
            T[i] = (char) (crc & 0xFFFF);
        }
        for (int k = 1; k < 8; k++) {
            for (int i = 0; i < 256; i++) {
                int prev = T[(k - 1) * 256 + i];
                T[k * 256 + i] = (char) (((prev << 8) ^ T[prev >>> 8]) & 0xFFFF);
            }
        }
    }

    static {
        // Fed its CRC's bytes b0 b1 (as the high then low byte), the register r == (b1 b0) becomes
        // ((r ^ (b0 b1)) x^16) mod P = ((c c) x^16) mod P with c = b0 ^ b1: two zero bytes fed to (c c).
        for (int c = 0; c < 256; c++) {
            int crc = c << 8 | c;
            for (int z = 0; z < 2; z++) {
                crc = ((crc << 8) ^ T[(crc >>> 8) & 0xFF]) & 0xFFFF;
            }
            RESIDUE[c] = (char) crc;
        }
    }

    private Crc16() {}

    /**
     * Whether {@code len} bytes from {@code off} end in the CRC of the bytes before them, low byte first (a frame's
     * content): {@code of(data, off, len - 2)} equal to those two bytes, read as the CRC of all {@code len} bytes
     * against {@link #RESIDUE}. So the CRC's bytes need no tail of their own: a 1.x frame's 32 bytes are four
     * eight-byte steps, unrolled without a loop up to four.
     */
    public static boolean endsInOwnCrc(byte[] data, int off, int len) {
        if (len < 10) {
            return len >= 2
                    && of(data, off, len - 2) == ((data[off + len - 2] & 0xFF) | (data[off + len - 1] & 0xFF) << 8);
        }
        int end = off + len;
        int crc = step((long) LONGS.get(data, off), 0);
        int i = off + 8;
        if (end - i >= 8) {
            crc = step((long) LONGS.get(data, i), crc);
            i += 8;
            if (end - i >= 8) {
                crc = step((long) LONGS.get(data, i), crc);
                i += 8;
                if (end - i >= 8) {
                    crc = step((long) LONGS.get(data, i), crc);
                    i += 8;
                    while (end - i >= 8) {
                        crc = step((long) LONGS.get(data, i), crc);
                        i += 8;
                    }
                }
            }
        }
        int k = end - i;
        if (k > 0) {
            // The last k bytes as the top of the word that ends there, the register XORed in where they start; for
            // k == 1 the register's low byte falls off the word and is shifted in on its own.
            int shift = 8 * (8 - k);
            long w = ((long) LONGS.get(data, end - 8)) & (-1L << shift);
            long r = (long) ((crc >>> 8) | ((crc & 0xFF) << 8)) << shift;
            crc = step(w ^ r, 0) ^ (int) (((long) crc << (8 * k)) & 0xFFFF);
        }
        return crc == RESIDUE[(data[end - 2] ^ data[end - 1]) & 0xFF];
    }

    /**
     * One eight-byte step: the register {@code crc} after the bytes of {@code v} (byte 0 in the low bits). The six
     * look-ups that do not depend on the register are XORed first, as a tree, and the two that do last: the chain
     * from one step's register to the next is then two look-ups and two XORs, not two look-ups and seven XORs in a
     * row (the JIT keeps the source's order), and a frame's four steps are bound by that chain.
     */
    private static int step(long v, int crc) {
        final char[] t = T;
        int rest = (t[5 * 256 + ((int) (v >>> 16) & 0xFF)] ^ t[4 * 256 + ((int) (v >>> 24) & 0xFF)])
                ^ (t[3 * 256 + ((int) (v >>> 32) & 0xFF)] ^ t[2 * 256 + ((int) (v >>> 40) & 0xFF)])
                ^ (t[256 + ((int) (v >>> 48) & 0xFF)] ^ t[(int) (v >>> 56)]);
        return rest ^ (t[7 * 256 + (((crc >>> 8) ^ (int) v) & 0xFF)] ^ t[6 * 256 + ((crc ^ (int) (v >>> 8)) & 0xFF)]);
    }

    /** CRC of {@code len} bytes of {@code data} from {@code off}. */
    public static int of(byte[] data, int off, int len) {
        final char[] t = T;
        int crc = 0;
        int i = off;
        for (int end8 = off + len - 7; i < end8; i += 8) {
            crc = step((long) LONGS.get(data, i), crc); // byte i in the low bits
        }
        if (i < off + len - 3) {
            int v = data[i] & 0xFF ^ (crc >>> 8);
            crc = t[3 * 256 + v]
                    ^ t[2 * 256 + ((crc ^ data[i + 1]) & 0xFF)]
                    ^ t[256 + (data[i + 2] & 0xFF)]
                    ^ t[data[i + 3] & 0xFF];
            i += 4;
        }
        if (i < off + len - 1) {
            crc = t[256 + ((data[i] ^ (crc >>> 8)) & 0xFF)] ^ t[(crc ^ data[i + 1]) & 0xFF];
            i += 2;
        }
        for (int end = off + len; i < end; i++) {
            crc = ((crc << 8) ^ t[((crc >>> 8) ^ data[i]) & 0xFF]) & 0xFFFF;
        }
        return crc;
    }

    public static int of(byte[] data) {
        return of(data, 0, data.length);
    }
}
