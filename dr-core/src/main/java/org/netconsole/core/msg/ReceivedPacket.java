package org.netconsole.core.msg;

import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.PacketView;

/**
 * A packet as it came off the stream, with where and when, and what it means.
 *
 * @param offset     byte offset of the frame's opening flag in the stream (or as recorded in a dump)
 * @param timeMicros when it was read (0 when the input carries no time, e.g. a bare capture file)
 * @param kind       PACKET or PACKET_ACK
 * @param token      the ack token of a PACKET_ACK frame, else -1
 * @param packet     the packet itself
 * @param message    its decoded payload (never null; {@link Message.Raw} / {@link Message.Malformed} when not ours)
 */
public record ReceivedPacket(long offset, long timeMicros, Frame.Kind kind, int token, Packet packet, Message message) {

    public static ReceivedPacket of(Frame frame) {
        return new ReceivedPacket(
                frame.offset(),
                frame.timeMicros(),
                frame.kind(),
                frame.token(),
                frame.packet(),
                MessageCodec.decode(frame.packet()));
    }

    public static ReceivedPacket of(PacketView v) {
        Packet p = v.packet();
        return new ReceivedPacket(v.offset(), v.timeMicros(), v.kind(), v.token(), p, MessageCodec.decode(p));
    }
}
