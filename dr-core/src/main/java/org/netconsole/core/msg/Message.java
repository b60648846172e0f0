package org.netconsole.core.msg;

import java.util.Arrays;
import java.util.HexFormat;
import java.util.List;

/**
 * The application messages of PROTOCOL.md section 4, one record each, plus {@link Raw} for AM
 * types we do not know and {@link Malformed} for known types whose payload does not fit.
 * Every record validates its field ranges; {@link #encodePayload()} is the exact inverse of
 * {@link MessageCodec#decode}.
 */
public sealed interface Message {

    /** The AM type. */
    int am();

    /** The message name from PROTOCOL.md (NAV_PING, ...), or null for {@link Raw} and {@link Malformed}. */
    String typeName();

    byte[] encodePayload();

    int AM_NAV_PING = 0x30;
    int AM_NAV_PING_REPLY = 0x31;
    int AM_NAV_DUMP = 0x32;
    int AM_NAV_DUMP_ACK = 0x33;
    int AM_EXFIL = 0x34;
    int AM_TELEMETRY = 0x35;
    int AM_CONTROL = 0x36;
    int AM_CONTROL_ACK = 0x37;

    /** NavMote -> broadcast: looking for a NetMote to dump to. */
    record NavPing(int navmote, int session, int linesPending, int batteryDeciVolt) implements Message {
        public NavPing {
            MessageType.NAV_PING.fields().checkAll(navmote, session, linesPending, batteryDeciVolt);
        }

        public int am() {
            return AM_NAV_PING;
        }

        public String typeName() {
            return MessageType.NAV_PING.name();
        }

        public byte[] encodePayload() {
            return MessageType.NAV_PING.encode(0, navmote, session, linesPending, batteryDeciVolt);
        }
    }

    /** NetMote -> NavMote: I can take {@code freeLines} lines. */
    record NavPingReply(int netmote, int freeLines, int linkQuality) implements Message {
        public NavPingReply {
            MessageType.NAV_PING_REPLY.fields().checkAll(netmote, freeLines, linkQuality);
        }

        public int am() {
            return AM_NAV_PING_REPLY;
        }

        public String typeName() {
            return MessageType.NAV_PING_REPLY.name();
        }

        public byte[] encodePayload() {
            return MessageType.NAV_PING_REPLY.encode(0, netmote, freeLines, linkQuality);
        }
    }

    /** NavMote -> NetMote: one line of the session's dump. */
    record NavDump(int navmote, int session, int lineSeq, Line line) implements Message {
        public NavDump {
            MessageType.NAV_DUMP.fields().checkAll(navmote, session, 0, lineSeq);
            if (line == null) {
                throw new IllegalArgumentException("line is required");
            }
        }

        public int am() {
            return AM_NAV_DUMP;
        }

        public String typeName() {
            return MessageType.NAV_DUMP.name();
        }

        public byte[] encodePayload() {
            byte[] b = MessageType.NAV_DUMP.encode(0, navmote, session, 0, lineSeq);
            System.arraycopy(line.encode(), 0, b, MessageType.NAV_DUMP.lineAt(), Line.SIZE);
            return b;
        }
    }

    /** NetMote -> NavMote: line {@code lineSeq} is stored. */
    record NavDumpAck(int netmote, int navmote, int session, int lineSeq) implements Message {
        public NavDumpAck {
            MessageType.NAV_DUMP_ACK.fields().checkAll(netmote, navmote, session, lineSeq);
        }

        public int am() {
            return AM_NAV_DUMP_ACK;
        }

        public String typeName() {
            return MessageType.NAV_DUMP_ACK.name();
        }

        public byte[] encodePayload() {
            return MessageType.NAV_DUMP_ACK.encode(0, netmote, navmote, session, lineSeq);
        }
    }

    /** NetMote -> ... -> RelayMote: a stored line on its way out; {@code origin} is the NetMote that held it. */
    record Exfil(int origin, int navmote, int session, int hops, int lineSeq, Line line) implements Message {
        public Exfil {
            MessageType.EXFIL.fields().checkAll(origin, navmote, session, hops, lineSeq);
            if (line == null) {
                throw new IllegalArgumentException("line is required");
            }
        }

        /** The same packet carrying {@code other} (a line corrupted in a NetMote, as fault injection makes it). */
        public Exfil withLine(Line other) {
            return new Exfil(origin, navmote, session, hops, lineSeq, other);
        }

        public int am() {
            return AM_EXFIL;
        }

        public String typeName() {
            return MessageType.EXFIL.name();
        }

        public byte[] encodePayload() {
            byte[] b = MessageType.EXFIL.encode(0, origin, navmote, session, hops, lineSeq);
            System.arraycopy(line.encode(), 0, b, MessageType.EXFIL.lineAt(), Line.SIZE);
            return b;
        }
    }

    /** One neighbour in a TELEMETRY packet; an id with bit 15 set is a NavMote heard. */
    record Neighbour(int id, int quality) {
        public Neighbour {
            MessageType.NEIGHBOUR.get(0).check(id);
            MessageType.NEIGHBOUR.get(1).check(quality);
        }

        public boolean isNavMote() {
            return (id & 0x8000) != 0;
        }
    }

    /** NetMote -> ... -> RelayMote: the node's view of the network. */
    record Telemetry(
            int node,
            int parent,
            int hops,
            int rfPower,
            int seq,
            long globalTimeMs,
            int xDm,
            int yDm,
            int flags,
            List<Neighbour> neighbours)
            implements Message {
        public static final int NO_PARENT = 0xFFFF;
        public static final int FLAG_RECEIVING_DUMP = 1;
        public static final int FLAG_EXFILTRATING = 2;
        public static final int FLAG_EEPROM_FULL = 4;
        public static final int FLAG_LOW_BATTERY = 8;
        public static final int MAX_NEIGHBOURS = 3;

        public Telemetry {
            MessageType.TELEMETRY.fields().checkAll(node, parent, hops, rfPower, seq, globalTimeMs, xDm, yDm, flags);
            neighbours = List.copyOf(neighbours);
            MessageType.TELEMETRY.fields().check(9, neighbours.size());
        }

        public int am() {
            return AM_TELEMETRY;
        }

        public String typeName() {
            return MessageType.TELEMETRY.name();
        }

        public boolean hasParent() {
            return parent != NO_PARENT;
        }

        public boolean flag(int bit) {
            return (flags & bit) != 0;
        }

        public byte[] encodePayload() {
            MessageType t = MessageType.TELEMETRY;
            int n = neighbours.size();
            byte[] b = t.encode(
                    MessageType.NEIGHBOUR_SIZE * n, node, parent, hops, rfPower, seq, globalTimeMs, xDm, yDm, flags, n);
            for (int i = 0; i < n; i++) {
                int at = t.length() + MessageType.NEIGHBOUR_SIZE * i;
                MessageType.NEIGHBOUR.get(0).write(b, at, neighbours.get(i).id());
                MessageType.NEIGHBOUR.get(1).write(b, at, neighbours.get(i).quality());
            }
            return b;
        }
    }

    /** PC -> motes: a command; see the command constants. */
    record Control(int target, int command, int arg, int seq, int xDm, int yDm) implements Message {
        public static final int RESTART = 0x01;
        public static final int SET_RF_POWER = 0x02;
        public static final int NAV_RESET = 0x03;
        public static final int TELEMETRY_INTERVAL = 0x04;

        public Control {
            MessageType.CONTROL.fields().checkAll(target, command, arg, seq, xDm, yDm);
        }

        public int am() {
            return AM_CONTROL;
        }

        public String typeName() {
            return MessageType.CONTROL.name();
        }

        public byte[] encodePayload() {
            return MessageType.CONTROL.encode(0, target, command, arg, seq, xDm, yDm);
        }
    }

    /** mote -> PC: answer to a CONTROL; status 0 ok, 1 unknown command, 2 bad argument. */
    record ControlAck(int node, int seq, int command, int status) implements Message {
        public static final int OK = 0;
        public static final int UNKNOWN_COMMAND = 1;
        public static final int BAD_ARGUMENT = 2;

        public ControlAck {
            MessageType.CONTROL_ACK.fields().checkAll(node, seq, command, status);
        }

        public int am() {
            return AM_CONTROL_ACK;
        }

        public String typeName() {
            return MessageType.CONTROL_ACK.name();
        }

        public byte[] encodePayload() {
            return MessageType.CONTROL_ACK.encode(0, node, seq, command, status);
        }
    }

    /** A packet of an AM type this protocol does not define, kept as it came. */
    record Raw(int am, byte[] payload) implements Message {
        public Raw {
            payload = payload.clone();
        }

        public String typeName() {
            return null;
        }

        public byte[] encodePayload() {
            return payload.clone();
        }

        @Override
        public byte[] payload() {
            return payload.clone();
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof Raw r && r.am == am && Arrays.equals(r.payload, payload);
        }

        @Override
        public int hashCode() {
            return am * 31 + Arrays.hashCode(payload);
        }

        @Override
        public String toString() {
            return "Raw[am=0x" + Integer.toHexString(am) + ", payload="
                    + HexFormat.of().formatHex(payload) + "]";
        }
    }

    /** A known AM type whose payload does not fit its layout: counted, never thrown. */
    record Malformed(int am, byte[] payload, String reason) implements Message {
        public Malformed {
            payload = payload.clone();
        }

        public String typeName() {
            return null;
        }

        public byte[] encodePayload() {
            return payload.clone();
        }

        @Override
        public byte[] payload() {
            return payload.clone();
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof Malformed m
                    && m.am == am
                    && Arrays.equals(m.payload, payload)
                    && m.reason.equals(reason);
        }

        @Override
        public int hashCode() {
            return am * 31 + Arrays.hashCode(payload);
        }

        @Override
        public String toString() {
            return "Malformed[am=0x" + Integer.toHexString(am) + ", " + reason + ", payload="
                    + HexFormat.of().formatHex(payload) + "]";
        }
    }
}
