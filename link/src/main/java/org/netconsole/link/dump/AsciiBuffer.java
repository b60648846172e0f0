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

    /** {@code keys[i]} then {@code values[i]} in decimal, for each {@code i < n}: one loop, one number writer. */
    AsciiBuffer appendPairs(byte[][] keys, long[] values, int n) {
        for (int i = 0; i < n; i++) {
            append(keys[i]).append(values[i]);
        }
        return this;
    }
}
