package org.netconsole.app.io;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * A growable byte buffer for text output written byte by byte: constants, decimal numbers, hex and
 * JSON strings, with no String or char[] in between. Not thread-safe.
 */
public final class AsciiBuffer {
    private static final byte[] HEX_LOWER = "0123456789abcdef".getBytes(StandardCharsets.US_ASCII);
    // Two ASCII digits for each of 0..99: half as many divisions as one digit at a time.
    private static final byte[] PAIRS = new byte[200];

    static {
        for (int i = 0; i < 100; i++) {
            PAIRS[2 * i] = (byte) ('0' + i / 10);
            PAIRS[2 * i + 1] = (byte) ('0' + i % 10);
        }
    }

    private byte[] buf;
    private int size;
    private final long[] values = new long[16];
    private byte[] scratch = new byte[0];

    public AsciiBuffer(int capacity) {
        buf = new byte[Math.max(64, capacity)];
    }

    /** The bytes of an ASCII constant, for the {@code append(byte[])} fast path. */
    public static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    public int size() {
        return size;
    }

    public void reset() {
        size = 0;
    }

    /** Room for {@code n} more bytes. */
    public void ensure(int n) {
        if (size + n > buf.length) {
            buf = Arrays.copyOf(buf, Math.max(buf.length * 2, size + n));
        }
    }

    public AsciiBuffer append(byte[] constant) {
        ensure(constant.length);
        System.arraycopy(constant, 0, buf, size, constant.length);
        size += constant.length;
        return this;
    }

    public AsciiBuffer append(char ascii) {
        ensure(1);
        buf[size++] = (byte) ascii;
        return this;
    }

    /** Decimal, as Long.toString writes it. */
    public AsciiBuffer append(long v) {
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

    /** A scratch array for {@link #appendPairs}: fill it, then write the key/value pairs in one loop. */
    public long[] values() {
        return values;
    }

    /** A scratch array of at least {@code n} bytes for a writer's own use within one append (a line's crc input). */
    public byte[] scratch(int n) {
        if (scratch.length < n) {
            scratch = new byte[n];
        }
        return scratch;
    }

    /**
     * {@code keys[from + i]} then {@code values()[i]} in decimal, for i in 0..n-1: one loop for a
     * message's fields instead of a number writer inlined at each, so the JIT has less to compile.
     */
    public AsciiBuffer appendPairs(byte[][] keys, int from, int n) {
        for (int i = 0; i < n; i++) {
            append(keys[from + i]).append(values[i]);
        }
        return this;
    }

    /** One byte as two lowercase hex digits. */
    public AsciiBuffer appendHex(int b) {
        ensure(2);
        buf[size++] = HEX_LOWER[(b >>> 4) & 0xF];
        buf[size++] = HEX_LOWER[b & 0xF];
        return this;
    }

    public AsciiBuffer appendHex(byte[] bytes) {
        ensure(2 * bytes.length);
        for (byte b : bytes) {
            buf[size++] = HEX_LOWER[(b >>> 4) & 0xF];
            buf[size++] = HEX_LOWER[b & 0xF];
        }
        return this;
    }

    /**
     * A JSON string with its quotes, escaped as Jackson escapes it (quote, backslash, control
     * characters; other characters as UTF-8), so output stays byte-identical to Jackson's.
     */
    public AsciiBuffer appendJsonString(String s) {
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

    /** Writes everything and empties the buffer. */
    public void writeTo(OutputStream out) throws IOException {
        out.write(buf, 0, size);
        size = 0;
    }

    public byte[] toByteArray() {
        return Arrays.copyOf(buf, size);
    }

    @Override
    public String toString() {
        return new String(buf, 0, size, StandardCharsets.UTF_8);
    }
}
