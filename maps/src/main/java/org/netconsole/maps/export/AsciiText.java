package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;

/**
 * Text that is ASCII by construction (numbers, the trajectory files' names and flags) built as bytes: a day's CSV holds
 * 11 MB of it, and a StringBuilder through a Writer copies each character three times and encodes it once more.
 * Appending anything but ASCII is a programming error (it would not be UTF-8).
 */
final class AsciiText {
    private byte[] bytes;
    private int length;

    AsciiText(int capacity) {
        bytes = new byte[capacity];
    }

    int length() {
        return length;
    }

    void clear() {
        length = 0;
    }

    AsciiText append(char c) {
        room(1);
        bytes[length++] = (byte) c;
        return this;
    }

    /** {@code s}, all ASCII. */
    AsciiText append(String s) {
        int n = s.length();
        room(n);
        for (int i = 0; i < n; i++) {
            bytes[length++] = (byte) s.charAt(i);
        }
        return this;
    }

    AsciiText append(boolean b) {
        return append(b ? "true" : "false");
    }

    /** As {@link Long#toString(long)}. */
    AsciiText append(long v) {
        if (v == Long.MIN_VALUE) {
            return append(Long.toString(v));
        }
        if (v < 0) {
            append('-');
            v = -v;
        }
        int digits = 1;
        for (long p = 10; digits < 19 && v >= p; p *= 10) {
            digits++;
        }
        room(digits);
        for (int i = length + digits - 1; i >= length; i--) {
            bytes[i] = (byte) ('0' + v % 10);
            v /= 10;
        }
        length += digits;
        return this;
    }

    /** The text from {@code from} on, as characters, into {@code out} (at least that long). */
    void getChars(int from, char[] out) {
        for (int i = from; i < length; i++) {
            out[i - from] = (char) bytes[i];
        }
    }

    void writeTo(OutputStream out) throws IOException {
        out.write(bytes, 0, length);
    }

    private void room(int n) {
        if (length + n > bytes.length) {
            bytes = java.util.Arrays.copyOf(bytes, Math.max(2 * bytes.length, length + n));
        }
    }
}
