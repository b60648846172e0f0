package org.netconsole.core.reassembly;

import java.util.AbstractList;
import java.util.Arrays;
import java.util.List;
import java.util.RandomAccess;
import org.netconsole.core.msg.Line;

/**
 * An immutable list of lines held as their 16 bytes (two longs, 16 bytes a line against 52 for a {@link Line}
 * record and its reference: a day's session has 350,000 lines), each decoded again when read; the accessors
 * ({@link #tick}, {@link #kind}, {@link #i16}) read one field without decoding.
 */
final class LineColumns extends AbstractList<Line> implements RandomAccess {
    private final long[] lo;
    private final long[] hi;

    private LineColumns(long[] lo, long[] hi) {
        this.lo = lo;
        this.hi = hi;
    }

    /**
     * {@code lines} as columns (itself if it is already). Every {@link Line} decodes back from its bytes (its
     * components are checked as the wire's are); one that did not would be a bug, refused here.
     */
    static LineColumns copyOf(List<Line> lines) {
        if (lines instanceof LineColumns c) {
            return c;
        }
        Builder b = new Builder(lines.size());
        for (Line l : lines) {
            byte[] bytes = l.encode();
            if (!Line.decode(bytes, 0).equals(l)) {
                throw new IllegalArgumentException("line does not decode back to itself: " + l);
            }
            b.add(bytes);
        }
        return b.build();
    }

    /** These lines at indices {@code at}, ascending, without decoding them. */
    LineColumns subset(int[] at) {
        Builder b = new Builder(at.length);
        for (int i : at) {
            b.add(lo[i], hi[i]);
        }
        return b.build();
    }

    @Override
    public Line get(int i) {
        return Line.decode(bytes(lo[i], hi[i]), 0);
    }

    @Override
    public int size() {
        return lo.length;
    }

    /** Line {@code i}'s tick without decoding it (bytes 1..3, little-endian; PROTOCOL.md section 5). */
    int tick(int i) {
        return tickOf(lo[i]);
    }

    /** Line {@code i}'s kind byte ('H', 'M', 'm', 'R', 'E') without decoding it. */
    char kind(int i) {
        return (char) (lo[i] >>> 56);
    }

    /**
     * Line {@code i}'s signed 16-bit little-endian field at byte {@code off} (4..14, even; PROTOCOL.md section 5):
     * a sample's channel, read from the packed longs.
     */
    int i16(int i, int off) {
        return (short) (byteAt(i, off + 1) << 8 | byteAt(i, off)); // this order: four stack slots, C1 inlines it
    }

    /** Line {@code i}'s unsigned byte {@code off}. */
    int byteAt(int i, int off) {
        return off < 8 ? loByte(i, off) : hiByte(i, off); // in halves of four stack slots: C1 inlines them
    }

    private int loByte(int i, int off) {
        return (int) (lo[i] >>> (7 - off << 3)) & 0xFF; // the shift 56 - 8 off
    }

    private int hiByte(int i, int off) {
        return (int) (hi[i] >>> (15 - off << 3)) & 0xFF; // the shift 120 - 8 off
    }

    static int tickOf(long lo) {
        // bytes 1..3 little-endian: bytes 0..3 as an int, reversed, without byte 0; small enough for C1 to inline
        return Integer.reverseBytes((int) (lo >>> 32)) >>> 8;
    }

    static long high(byte[] line, int off) {
        long v = 0;
        for (int i = 0; i < 8; i++) {
            v = v << 8 | (line[off + i] & 0xFF);
        }
        return v;
    }

    static byte[] bytes(long lo, long hi) {
        byte[] b = new byte[Line.SIZE];
        for (int i = 0; i < 8; i++) {
            b[i] = (byte) (lo >>> (56 - 8 * i));
            b[8 + i] = (byte) (hi >>> (56 - 8 * i));
        }
        return b;
    }

    /** Lines appended as their bytes (already known to decode), then {@link #build()}. */
    static final class Builder {
        private long[] lo;
        private long[] hi;
        private int size;

        Builder(int capacity) {
            lo = new long[Math.max(1, capacity)];
            hi = new long[Math.max(1, capacity)];
        }

        void add(byte[] line) {
            add(high(line, 0), high(line, 8));
        }

        void add(long l, long h) {
            if (size == lo.length) {
                lo = Arrays.copyOf(lo, 2 * size);
                hi = Arrays.copyOf(hi, 2 * size);
            }
            lo[size] = l;
            hi[size++] = h;
        }

        LineColumns build() {
            return new LineColumns(
                    size == lo.length ? lo : Arrays.copyOf(lo, size), size == hi.length ? hi : Arrays.copyOf(hi, size));
        }
    }
}
