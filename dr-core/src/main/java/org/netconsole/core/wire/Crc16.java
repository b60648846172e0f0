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

    private Crc16() {}

    /** CRC of {@code len} bytes of {@code data} from {@code off}. */
    public static int of(byte[] data, int off, int len) {
        final char[] t = T;
        int crc = 0;
        int i = off;
        for (int end8 = off + len - 7; i < end8; i += 8) {
            long v = (long) LONGS.get(data, i); // byte i in the low bits
            crc = t[7 * 256 + (((crc >>> 8) ^ (int) v) & 0xFF)]
                    ^ t[6 * 256 + ((crc ^ (int) (v >>> 8)) & 0xFF)]
                    ^ t[5 * 256 + ((int) (v >>> 16) & 0xFF)]
                    ^ t[4 * 256 + ((int) (v >>> 24) & 0xFF)]
                    ^ t[3 * 256 + ((int) (v >>> 32) & 0xFF)]
                    ^ t[2 * 256 + ((int) (v >>> 40) & 0xFF)]
                    ^ t[256 + ((int) (v >>> 48) & 0xFF)]
                    ^ t[(int) (v >>> 56)];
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
