package org.netconsole.core.wire;

/**
 * Receives what a {@link FrameDecoder} finds. Called on the thread that calls
 * {@link FrameDecoder#feed}, in stream order; implementations must not block for long.
 */
public interface FrameListener {

    /** Why a frame candidate was thrown away. */
    enum Rejection {
        CRC,
        OVERSIZE,
        UNKNOWN_PROTOCOL,
        MALFORMED
    }

    void onFrame(Frame frame);

    /**
     * A packet frame, before any record is made: by default its {@link Frame} goes to {@link #onFrame}.
     * A listener that formats or decodes the bytes itself overrides this (the view is valid during
     * the call only).
     */
    default void onPacket(PacketView packet) {
        onFrame(packet.frame());
    }

    /** A frame candidate that was dropped; by default ignored (the counters keep the tally). */
    default void onRejected(long offset, Rejection why) {}

    /**
     * A good-CRC frame that is not a packet or ack we read (after {@link #onRejected} with
     * UNKNOWN_PROTOCOL or MALFORMED for it); by default ignored.
     */
    default void onRawFrame(RawFrame frame) {}
}
