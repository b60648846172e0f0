package org.netconsole.link.dump;

import java.util.zip.CRC32C;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.text.AsciiBytes;
import org.netconsole.core.wire.PacketView;

/**
 * Decode's output buffer: the text bytes of {@link AsciiBytes} and the scratch its packet writers ({@link DumpFormat},
 * {@link ListenFormat}) use within one packet, so that formatting a packet allocates nothing. Not thread-safe: one
 * per worker.
 */
public final class AsciiBuffer extends AsciiBytes {
    private final PacketView view = new PacketView();
    private final byte[] content = new byte[PacketView.MAX_CONTENT];
    private final CRC32C crc = new CRC32C();
    private final byte[] tail = new byte[16];
    // A line's keys and numbers before appendPairs writes them: a TELEMETRY's 10 fields and 3 neighbours at most.
    private final byte[][] keys = new byte[32][];
    private final long[] values = new long[32];
    private final Repeats header = new Repeats();
    private final Repeats fields = new Repeats();

    public AsciiBuffer(int capacity) {
        super(Math.max(64, capacity));
    }

    /** The view {@link DumpFormat} and {@link ListenFormat} write a packet held as records through (its bytes in a scratch array). */
    PacketView view(ReceivedPacket p) {
        return view.of(p.offset(), p.timeMicros(), p.kind(), p.token(), p.packet(), content);
    }

    /** A CRC-32C for a writer's use within one append, reset by the writer. */
    CRC32C crc32c() {
        return crc;
    }

    /** Sixteen scratch bytes for a writer's use within one append (a line crc's offset and time). */
    byte[] tail() {
        return tail;
    }

    /** Scratch for a writer's keys within one append ({@link #appendPairs}). */
    byte[][] keys() {
        return keys;
    }

    /** Scratch for a writer's numbers within one append ({@link #appendPairs}). */
    long[] values() {
        return values;
    }

    /** What {@link #appendPairs(byte[][], long[], int, int, Repeats)} wrote last for the packet header. */
    Repeats header() {
        return header;
    }

    /** What {@link #appendPairs(byte[][], long[], int, int, Repeats)} wrote last for a payload's fields. */
    Repeats fields() {
        return fields;
    }

    /**
     * The pairs one call site wrote last and their text: a capture's lines mostly repeat the line before them in
     * their header (dialect, AM type, destination, group) and their payload's first fields (a NavMote's origin,
     * id, session and hops), so those are copied instead of written number by number. Same key, same value,
     * same text: the output does not change.
     */
    static final class Repeats {
        final byte[][] keys = new byte[32][];
        final long[] values = new long[32];
        /** The text's length after each pair. */
        final int[] ends = new int[32];

        byte[] text = new byte[512];
        int n;
    }

    /**
     * {@code keys[i]} then {@code values[i]} for {@code from <= i < n}, as {@link #appendPairs(byte[][], long[], int)},
     * the leading pairs equal to those {@code r} holds (the same key constant, the same value) copied from its text.
     */
    AsciiBuffer appendPairs(byte[][] keys, long[] values, int from, int n, Repeats r) {
        int count = n - from;
        int same = Math.min(count, r.n);
        int m = 0;
        while (m < same && keys[from + m] == r.keys[m] && values[from + m] == r.values[m]) {
            m++;
        }
        int kept = m > 0 ? r.ends[m - 1] : 0;
        append(r.text, 0, kept);
        if (m == count) {
            return this;
        }
        // Pairs past the first that differs cannot start a repeat the next time unless that one repeats too: only
        // it is remembered (a pair more each time it does), so a changing field costs a compare, not a copy.
        int start = size();
        append(keys[from + m]).append(values[from + m]);
        int end = kept + size() - start;
        if (end > r.text.length) {
            r.text = java.util.Arrays.copyOf(r.text, Math.max(2 * r.text.length, end));
        }
        copyTail(start, r.text, kept);
        if (r.keys[m] != keys[from + m]) {
            r.keys[m] = keys[from + m]; // a reference store has the collector's barrier: only when the key changes
        }
        r.values[m] = values[from + m];
        r.ends[m] = end;
        r.n = m + 1;
        for (int i = from + m + 1; i < n; i++) {
            append(keys[i]).append(values[i]);
        }
        return this;
    }

    /** {@code keys[i]} then {@code values[i]} in decimal, for each {@code i < n}: one loop, one number writer. */
    AsciiBuffer appendPairs(byte[][] keys, long[] values, int n) {
        for (int i = 0; i < n; i++) {
            append(keys[i]).append(values[i]);
        }
        return this;
    }
}
