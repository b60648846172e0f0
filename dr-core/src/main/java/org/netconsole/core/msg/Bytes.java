package org.netconsole.core.msg;

/** Little-endian field access for payloads and lines (PROTOCOL.md: all payload fields are LE). */
final class Bytes {
    private Bytes() {
    }

    static int u8(byte[] b, int i) {
        return b[i] & 0xFF;
    }

    static int u16(byte[] b, int i) {
        return (b[i] & 0xFF) | (b[i + 1] & 0xFF) << 8;
    }

    static int i16(byte[] b, int i) {
        return (short) u16(b, i);
    }

    static int u24(byte[] b, int i) {
        return u16(b, i) | (b[i + 2] & 0xFF) << 16;
    }

    static long u32(byte[] b, int i) {
        return (u16(b, i) | (long) u16(b, i + 2) << 16) & 0xFFFFFFFFL;
    }

    static void put8(byte[] b, int i, int v) {
        b[i] = (byte) v;
    }

    static void put16(byte[] b, int i, int v) {
        b[i] = (byte) v;
        b[i + 1] = (byte) (v >>> 8);
    }

    static void put24(byte[] b, int i, int v) {
        put16(b, i, v);
        b[i + 2] = (byte) (v >>> 16);
    }

    static void put32(byte[] b, int i, long v) {
        put16(b, i, (int) v);
        put16(b, i + 2, (int) (v >>> 16));
    }

    static void check(String name, long v, long min, long max) {
        if (v < min || v > max) {
            throw new IllegalArgumentException(name + " " + v + " is outside " + min + ".." + max);
        }
    }
}
