package org.netconsole.app.model;

import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.dump.PacketSummaries;

/**
 * One decoded packet as the packet log keeps it.
 *
 * @param index    0-based position in the log
 * @param received the packet with its stream offset, data time (microseconds since the epoch) and message
 * @param node     the mote the packet speaks for (telemetry node, EXFIL origin, ...), or -1 when none
 */
public record PacketRecord(long index, ReceivedPacket received, int node) {

    public long timeMicros() {
        return received.timeMicros();
    }

    public Packet packet() {
        return received.packet();
    }

    public Message message() {
        return received.message();
    }

    /** The AM type name, or the AM number in hex when the protocol does not define it. */
    public String typeName() {
        String n = message().typeName();
        return n != null ? n : String.format("AM 0x%02X", packet().am());
    }

    public String summary() {
        return PacketSummaries.summary(message());
    }
}
