package org.netconsole.core.source;

/**
 * Receives a byte source's data. Called on the source's own reader thread (never the EDT), in
 * stream order; the array is only valid during the call.
 */
public interface ByteSink {

    /**
     * @param timeMicros when the bytes were read (live: wall clock in microseconds since the
     *                   epoch; replay: the time recorded with them), so replay and live share one path
     */
    void onBytes(byte[] data, int off, int len, long timeMicros);

    /** The source connected, lost its link, is retrying, or ended. Same thread as {@link #onBytes}. */
    default void onStatus(SourceStatus status) {}
}
