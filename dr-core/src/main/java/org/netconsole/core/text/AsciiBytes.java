package org.netconsole.core.text;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * A growable byte buffer for text written byte by byte (constants, decimal numbers, hex, JSON strings) with no String
 * or char[] in between: decode's JSON Lines and hex (about ten bytes of text per capture byte) and the trajectory CSV
 * and GeoJSON (11 MB for a day) are built in one. Appending a non-ASCII char or String is a programming error (it
 * would not be UTF-8); {@link #appendJsonString} encodes any text. Not thread-safe. The methods are final: the JIT
 * binds every call straight to them (decode's compiler directive names some of them, {@code Launcher}).
 */
public class AsciiBytes {
    private static final byte[] HEX_LOWER = "0123456789abcdef".getBytes(StandardCharsets.US_ASCII);
    // Both hex digits of each byte value: one table look-up per byte.
    private static final byte[] HEX_PAIRS = new byte[512];
    // Two ASCII digits for each of 0..99: half as many divisions as one digit at a time.
    private static final byte[] PAIRS = new byte[200];
    private static final int[] POWERS_OF_TEN = {
        1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000
    };

    static {
        for (int i = 0; i < 256; i++) {
            HEX_PAIRS[2 * i] = HEX_LOWER[i >>> 4];
            HEX_PAIRS[2 * i + 1] = HEX_LOWER[i & 0xF];
        }
        for (int i = 0; i < 100; i++) {
            PAIRS[2 * i] = (byte) ('0' + i / 10);
            PAIRS[2 * i + 1] = (byte) ('0' + i % 10);
        }
    }

    private byte[] buf;
    private int size;

    public AsciiBytes(int capacity) {
        buf = new byte[Math.max(16, capacity)];
    }

    /** The bytes of an ASCII constant, for the {@code append(byte[])} fast path. */
    public static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    public final int size() {
        return size;
    }

    public final void reset() {
        size = 0;
    }

    /** Room for {@code n} more bytes. */
    public final void ensure(int n) {
        if (size + n > buf.length) {
            grow(n); // apart: ensure stays under C1's inlining limit, called for every value written
        }
    }

    private void grow(int n) {
        buf = Arrays.copyOf(buf, Math.max(buf.length * 2, size + n));
    }

    public final AsciiBytes append(byte[] constant) {
        ensure(constant.length);
        System.arraycopy(constant, 0, buf, size, constant.length);
        size += constant.length;
        return this;
    }

    /** {@code n} bytes of ASCII text from {@code text[off]}. */
    public final AsciiBytes append(byte[] text, int off, int n) {
        ensure(n);
        System.arraycopy(text, off, buf, size, n);
        size += n;
        return this;
    }

    /** The text from {@code from} to the end into {@code dst} at {@code at} (at least that much room). */
    public final void copyTail(int from, byte[] dst, int at) {
        System.arraycopy(buf, from, dst, at, size - from);
    }

    public final AsciiBytes append(char ascii) {
        ensure(1);
        buf[size] = (byte) ascii; // not buf[size++]: fewer stack slots, which C1 counts against inlining
        size++;
        return this;
    }

    /** {@code s}, all ASCII. */
    public final AsciiBytes append(String s) {
        int n = s.length();
        ensure(n);
        for (int i = 0; i < n; i++) {
            buf[size++] = (byte) s.charAt(i);
        }
        return this;
    }

    public final AsciiBytes append(boolean b) {
        return append(b ? "true" : "false");
    }

    /** Decimal, as Long.toString writes it. */
    public final AsciiBytes append(long v) {
        if (v == (int) v) {
            return append((int) v); // nearly every field: int arithmetic, digits counted by comparisons
        }
        ensure(20);
        if (v < 0) {
            if (v == Long.MIN_VALUE) {
                return append(ascii(Long.toString(v)));
            }
            buf[size++] = '-';
            v = -v;
        }
        int digits = 1;
        for (long p = 10; digits < 19 && v >= p; p *= 10) {
            digits++;
        }
        int at = size + digits;
        size = at;
        while (v >= 100) {
            int r = (int) (v % 100);
            v /= 100;
            buf[--at] = PAIRS[2 * r + 1];
            buf[--at] = PAIRS[2 * r];
        }
        if (v >= 10) {
            buf[--at] = PAIRS[2 * (int) v + 1];
            buf[--at] = PAIRS[2 * (int) v];
        } else {
            buf[--at] = (byte) ('0' + v);
        }
        return this;
    }

    /** Decimal, as Integer.toString writes it. */
    public final AsciiBytes append(int v) {
        if (v == Integer.MIN_VALUE) {
            return append(ascii(Integer.toString(v)));
        }
        ensure(11);
        byte[] out = buf;
        int at = size;
        if (v < 0) {
            out[at++] = '-';
            v = -v;
        }
        int end = at + digits(v);
        int p = end;
        while (v >= 100) {
            int q = v / 100;
            int r = 2 * (v - 100 * q);
            v = q;
            out[--p] = PAIRS[r + 1];
            out[--p] = PAIRS[r];
        }
        if (v >= 10) {
            out[--p] = PAIRS[2 * v + 1];
            out[--p] = PAIRS[2 * v];
        } else {
            out[--p] = (byte) ('0' + v);
        }
        size = end;
        return this;
    }

    /**
     * How many decimal digits {@code v >= 0} has, from its bit length (log10 2 ~ 1233 / 4096) and one
     * comparison. Not a chain of comparisons: the JIT compiles a branch a run has not yet taken as a
     * trap, and the first offset with one more digit (past 10 MB of a capture) would then send every
     * writer back to the interpreter to be compiled again.
     */
    static int digits(int v) {
        int t = (32 - Integer.numberOfLeadingZeros(v | 1)) * 1233 >>> 12;
        return Math.max(1, t + (v >= POWERS_OF_TEN[t] ? 1 : 0));
    }

    /** One byte as two lowercase hex digits. */
    public final AsciiBytes appendHex(int b) {
        ensure(2);
        buf[size++] = HEX_LOWER[(b >>> 4) & 0xF];
        buf[size++] = HEX_LOWER[b & 0xF];
        return this;
    }

    /** {@code v} as eight lowercase hex digits, most significant first. */
    public final AsciiBytes appendHex32(int v) {
        ensure(8);
        byte[] out = buf;
        int at = size;
        for (int shift = 24; shift >= 0; shift -= 8) {
            int x = 2 * ((v >>> shift) & 0xFF);
            out[at] = HEX_PAIRS[x];
            out[at + 1] = HEX_PAIRS[x + 1];
            at += 2;
        }
        size = at;
        return this;
    }

    public final AsciiBytes appendHex(byte[] bytes) {
        return appendHex(bytes, 0, bytes.length);
    }

    /** {@code n} bytes from {@code bytes[off]} as lowercase hex. */
    public final AsciiBytes appendHex(byte[] bytes, int off, int n) {
        ensure(2 * n);
        byte[] out = buf;
        int at = size;
        for (int i = off, end = off + n; i < end; i++) {
            int x = 2 * (bytes[i] & 0xFF);
            out[at] = HEX_PAIRS[x];
            out[at + 1] = HEX_PAIRS[x + 1];
            at += 2;
        }
        size = at;
        return this;
    }

    /**
     * A JSON string with its quotes, escaped as Jackson escapes it (quote, backslash, control
     * characters; other characters as UTF-8), so output stays byte-identical to Jackson's.
     */
    public final AsciiBytes appendJsonString(String s) {
        ensure(2 + s.length());
        buf[size++] = '"';
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (c >= 0x20 && c < 0x80 && c != '"' && c != '\\') {
                ensure(1);
                buf[size++] = (byte) c;
            } else if (c == '"' || c == '\\') {
                ensure(2);
                buf[size++] = '\\';
                buf[size++] = (byte) c;
            } else if (c < 0x20) {
                char shortForm = switch (c) {
                    case '\b' -> 'b';
                    case '\t' -> 't';
                    case '\n' -> 'n';
                    case '\f' -> 'f';
                    case '\r' -> 'r';
                    default -> 0;
                };
                if (shortForm != 0) {
                    ensure(2);
                    buf[size++] = '\\';
                    buf[size++] = (byte) shortForm;
                } else {
                    ensure(6);
                    buf[size++] = '\\';
                    buf[size++] = 'u';
                    buf[size++] = '0';
                    buf[size++] = '0';
                    appendHexUpper(c);
                }
            } else {
                int end = Character.isHighSurrogate(c) && i + 1 < s.length() ? i + 2 : i + 1;
                append(s.substring(i, end).getBytes(StandardCharsets.UTF_8));
                i = end - 1;
            }
        }
        ensure(1);
        buf[size++] = '"';
        return this;
    }

    private void appendHexUpper(int b) {
        buf[size++] = (byte) "0123456789ABCDEF".charAt((b >>> 4) & 0xF);
        buf[size++] = (byte) "0123456789ABCDEF".charAt(b & 0xF);
    }

    /** The text from {@code from} on, as characters, into {@code out} (at least that long). */
    public final void getChars(int from, char[] out) {
        for (int i = from; i < size; i++) {
            out[i - from] = (char) buf[i];
        }
    }

    /** Writes everything and empties the buffer. */
    public final void writeTo(OutputStream out) throws IOException {
        out.write(buf, 0, size);
        size = 0;
    }

    public final byte[] toByteArray() {
        return Arrays.copyOf(buf, size);
    }

    @Override
    public final String toString() {
        return new String(buf, 0, size, StandardCharsets.UTF_8);
    }
}
