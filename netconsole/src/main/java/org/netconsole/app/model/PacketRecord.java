package org.netconsole.app.model;

import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Packet;

/**
 * One decoded packet as the packet log keeps it.
 *
 * @param index      0-based position in the log
 * @param timeMicros when its bytes arrived (live) or were recorded (replay), microseconds since the epoch
 * @param packet     the packet as framed
 * @param message    its decoded payload (never null; {@link Message.Raw} / {@link Message.Malformed} when not ours)
 * @param node       the mote the packet speaks for (telemetry node, EXFIL origin, ...), or -1 when none
 */
public record PacketRecord(long index, long timeMicros, Packet packet, Message message, int node) {

    /** The AM type name, or the AM number in hex when the protocol does not define it. */
    public String typeName() {
        String n = message.typeName();
        return n != null ? n : String.format("AM 0x%02X", packet.am());
    }

    public String summary() {
        return PacketSummaries.summary(message);
    }
}
