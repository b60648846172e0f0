package org.netconsole.core.msg;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.wire.Packet;

/**
 * Payload bytes to typed messages, by the layouts of {@link MessageType} (records encode with the
 * same). Never throws on bad input: it returns {@link Message.Malformed} with the reason
 * {@link MessageType#problem} gives.
 */
public final class MessageCodec {
    private MessageCodec() {}

    /** The PROTOCOL.md name of an AM type, or null when the protocol does not define it. */
    public static String typeName(int am) {
        MessageType t = MessageType.of(am);
        return t == null ? null : t.name();
    }

    public static Message decode(Packet packet) {
        // No copy: decode reads the array, and Raw and Malformed copy what they keep.
        return packet.readPayload(MessageCodec::decode);
    }

    public static Message decode(int am, byte[] p) {
        MessageType t = MessageType.of(am);
        if (t == null) {
            return new Message.Raw(am, p);
        }
        String why = t.problem(p, 0, p.length);
        if (why != null) {
            return new Message.Malformed(am, p, why);
        }
        try {
            return switch (t) {
                case NAV_PING ->
                    new Message.NavPing(
                            t.fields().read(0, p, 0),
                            t.fields().read(1, p, 0),
                            t.fields().read(2, p, 0),
                            t.fields().read(3, p, 0));
                case NAV_PING_REPLY ->
                    new Message.NavPingReply(
                            t.fields().read(0, p, 0),
                            t.fields().read(1, p, 0),
                            t.fields().read(2, p, 0));
                case NAV_DUMP ->
                    new Message.NavDump(
                            t.fields().read(0, p, 0),
                            t.fields().read(1, p, 0),
                            t.fields().read(3, p, 0),
                            Line.decodeValid(p, t.lineAt()));
                case NAV_DUMP_ACK ->
                    new Message.NavDumpAck(
                            t.fields().read(0, p, 0),
                            t.fields().read(1, p, 0),
                            t.fields().read(2, p, 0),
                            t.fields().read(3, p, 0));
                case EXFIL ->
                    new Message.Exfil(
                            t.fields().read(0, p, 0),
                            t.fields().read(1, p, 0),
                            t.fields().read(2, p, 0),
                            t.fields().read(3, p, 0),
                            t.fields().read(4, p, 0),
                            Line.decodeValid(p, t.lineAt()));
                case TELEMETRY -> telemetry(t, p);
                case CONTROL ->
                    new Message.Control(
                            t.fields().read(0, p, 0),
                            t.fields().read(1, p, 0),
                            t.fields().read(2, p, 0),
                            t.fields().read(3, p, 0),
                            t.fields().read(4, p, 0),
                            t.fields().read(5, p, 0));
                case CONTROL_ACK ->
                    new Message.ControlAck(
                            t.fields().read(0, p, 0),
                            t.fields().read(1, p, 0),
                            t.fields().read(2, p, 0),
                            t.fields().read(3, p, 0));
            };
        } catch (IllegalArgumentException e) { // a record's own check; the table's should have caught it
            return new Message.Malformed(am, p, e.getMessage());
        }
    }

    private static Message.Telemetry telemetry(MessageType t, byte[] p) {
        int n = t.fields().read(9, p, 0);
        List<Message.Neighbour> neighbours = new ArrayList<>(n);
        Field id = MessageType.NEIGHBOUR.get(0);
        Field quality = MessageType.NEIGHBOUR.get(1);
        for (int i = 0; i < n; i++) {
            int at = t.length() + MessageType.NEIGHBOUR_SIZE * i;
            neighbours.add(new Message.Neighbour(id.readInt(p, at), quality.readInt(p, at)));
        }
        return new Message.Telemetry(
                t.fields().read(0, p, 0),
                t.fields().read(1, p, 0),
                t.fields().read(2, p, 0),
                t.fields().read(3, p, 0),
                t.fields().read(4, p, 0),
                t.fields().get(5).read(p, 0),
                t.fields().read(6, p, 0),
                t.fields().read(7, p, 0),
                t.fields().read(8, p, 0),
                neighbours);
    }
}
