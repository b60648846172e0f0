package org.netconsole.app.replay;

/**
 * Recorded bytes cut into chunks, each stamped with the data time its last byte arrived.
 * Times never decrease. Immutable; read from the replay thread.
 */
public interface Timeline {

    String describe();

    /** The file the recording was read from, if it was (the demo is generated). */
    default java.util.Optional<java.nio.file.Path> file() {
        return java.util.Optional.empty();
    }

    int size();

    /** Data time of chunk {@code i}, microseconds since the epoch. */
    long timeMicros(int i);

    /** Copies chunk {@code i} into {@code buf} (at least {@link #maxChunk()} long) and returns its length. */
    int chunk(int i, byte[] buf);

    int maxChunk();

    /** Total bytes over all chunks. */
    long bytes();

    /** The first chunk whose time is later than {@code timeMicros} ({@link #size()} when none). */
    default int indexAfter(long timeMicros) {
        int lo = 0;
        int hi = size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (timeMicros(mid) <= timeMicros) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }
}
