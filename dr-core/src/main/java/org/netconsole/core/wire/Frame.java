package org.netconsole.core.wire;

/**
 * One valid (CRC-checked) frame from the stream.
 *
 * @param offset     byte offset of the frame's opening flag in the stream
 * @param timeMicros time of the bytes that closed the frame, as the byte source stamped them
 * @param kind       what the protocol byte says
 * @param dialect    the dialect the protocol byte belongs to
 * @param token      ack token / sequence byte for {@link Kind#PACKET_ACK} and {@link Kind#ACK}, else -1
 * @param packet     the packet for the packet kinds, else null
 */
public record Frame(long offset, long timeMicros, Kind kind, Dialect dialect, int token, Packet packet) {

    public enum Kind {
        /** 0x42 / 0x45: a packet, no ack wanted. */
        PACKET,
        /** 0x41 / 0x44 + token: a packet the receiver must acknowledge. */
        PACKET_ACK,
        /** 0x40 / 0x43 + token: acknowledges a PACKET_ACK. */
        ACK
    }

    public boolean hasPacket() {
        return packet != null;
    }
}
