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
            Bytes.check("navmote", navmote, 0, 0xFFFF);
            Bytes.check("session", session, 0, 0xFF);
            Bytes.check("linesPending", linesPending, 0, 0xFFFF);
            Bytes.check("batteryDeciVolt", batteryDeciVolt, 0, 0xFF);
        }

        public int am() {
            return AM_NAV_PING;
        }

        public String typeName() {
            return "NAV_PING";
        }

        public byte[] encodePayload() {
            byte[] b = new byte[6];
            Bytes.put16(b, 0, navmote);
            Bytes.put8(b, 2, session);
            Bytes.put16(b, 3, linesPending);
            Bytes.put8(b, 5, batteryDeciVolt);
            return b;
        }
    }

    /** NetMote -> NavMote: I can take {@code freeLines} lines. */
    record NavPingReply(int netmote, int freeLines, int linkQuality) implements Message {
        public NavPingReply {
            Bytes.check("netmote", netmote, 0, 0xFFFF);
            Bytes.check("freeLines", freeLines, 0, 0xFFFF);
            Bytes.check("linkQuality", linkQuality, 0, 0xFF);
        }

        public int am() {
            return AM_NAV_PING_REPLY;
        }

        public String typeName() {
            return "NAV_PING_REPLY";
        }

        public byte[] encodePayload() {
            byte[] b = new byte[5];
            Bytes.put16(b, 0, netmote);
            Bytes.put16(b, 2, freeLines);
            Bytes.put8(b, 4, linkQuality);
            return b;
        }
    }

    /** NavMote -> NetMote: one line of the session's dump. */
    record NavDump(int navmote, int session, int lineSeq, Line line) implements Message {
        public NavDump {
            Bytes.check("navmote", navmote, 0, 0xFFFF);
            Bytes.check("session", session, 0, 0xFF);
            Bytes.check("lineSeq", lineSeq, 0, 0xFFFF);
            if (line == null) {
                throw new IllegalArgumentException("line is required");
            }
        }

        public int am() {
            return AM_NAV_DUMP;
        }

        public String typeName() {
            return "NAV_DUMP";
        }

        public byte[] encodePayload() {
            byte[] b = new byte[22];
            Bytes.put16(b, 0, navmote);
            Bytes.put8(b, 2, session);
            // byte 3 reserved, 0
            Bytes.put16(b, 4, lineSeq);
            System.arraycopy(line.encode(), 0, b, 6, Line.SIZE);
            return b;
        }
    }

    /** NetMote -> NavMote: line {@code lineSeq} is stored. */
    record NavDumpAck(int netmote, int navmote, int session, int lineSeq) implements Message {
        public NavDumpAck {
            Bytes.check("netmote", netmote, 0, 0xFFFF);
            Bytes.check("navmote", navmote, 0, 0xFFFF);
            Bytes.check("session", session, 0, 0xFF);
            Bytes.check("lineSeq", lineSeq, 0, 0xFFFF);
        }

        public int am() {
            return AM_NAV_DUMP_ACK;
        }

        public String typeName() {
            return "NAV_DUMP_ACK";
        }

        public byte[] encodePayload() {
            byte[] b = new byte[7];
            Bytes.put16(b, 0, netmote);
            Bytes.put16(b, 2, navmote);
            Bytes.put8(b, 4, session);
            Bytes.put16(b, 5, lineSeq);
            return b;
        }
    }

    /** NetMote -> ... -> RelayMote: a stored line on its way out; {@code origin} is the NetMote that held it. */
    record Exfil(int origin, int navmote, int session, int hops, int lineSeq, Line line) implements Message {
        public Exfil {
            Bytes.check("origin", origin, 0, 0xFFFF);
            Bytes.check("navmote", navmote, 0, 0xFFFF);
            Bytes.check("session", session, 0, 0xFF);
            Bytes.check("hops", hops, 0, 0xFF);
            Bytes.check("lineSeq", lineSeq, 0, 0xFFFF);
            if (line == null) {
                throw new IllegalArgumentException("line is required");
            }
        }

        public int am() {
            return AM_EXFIL;
        }

        public String typeName() {
            return "EXFIL";
        }

        public byte[] encodePayload() {
            byte[] b = new byte[24];
            Bytes.put16(b, 0, origin);
            Bytes.put16(b, 2, navmote);
            Bytes.put8(b, 4, session);
            Bytes.put8(b, 5, hops);
            Bytes.put16(b, 6, lineSeq);
            System.arraycopy(line.encode(), 0, b, 8, Line.SIZE);
            return b;
        }
    }

    /** One neighbour in a TELEMETRY packet; an id with bit 15 set is a NavMote heard. */
    record Neighbour(int id, int quality) {
        public Neighbour {
            Bytes.check("neighbour id", id, 0, 0xFFFF);
            Bytes.check("quality", quality, 0, 0xFF);
        }

        public boolean isNavMote() {
            return (id & 0x8000) != 0;
        }
    }

    /** NetMote -> ... -> RelayMote: the node's view of the network. */
    record Telemetry(int node, int parent, int hops, int rfPower, int seq, long globalTimeMs, int xDm, int yDm,
                     int flags, List<Neighbour> neighbours) implements Message {
        public static final int NO_PARENT = 0xFFFF;
        public static final int FLAG_RECEIVING_DUMP = 1;
        public static final int FLAG_EXFILTRATING = 2;
        public static final int FLAG_EEPROM_FULL = 4;
        public static final int FLAG_LOW_BATTERY = 8;
        public static final int MAX_NEIGHBOURS = 3;

        public Telemetry {
            Bytes.check("node", node, 0, 0xFFFF);
            Bytes.check("parent", parent, 0, 0xFFFF);
            Bytes.check("hops", hops, 0, 0xFF);
            Bytes.check("rfPower", rfPower, 0, 0xFF);
            Bytes.check("seq", seq, 0, 0xFFFF);
            Bytes.check("globalTimeMs", globalTimeMs, 0, 0xFFFFFFFFL);
            Bytes.check("xDm", xDm, Short.MIN_VALUE, Short.MAX_VALUE);
            Bytes.check("yDm", yDm, Short.MIN_VALUE, Short.MAX_VALUE);
            Bytes.check("flags", flags, 0, 0xFF);
            neighbours = List.copyOf(neighbours);
            Bytes.check("neighbour count", neighbours.size(), 0, MAX_NEIGHBOURS);
        }

        public int am() {
            return AM_TELEMETRY;
        }

        public String typeName() {
            return "TELEMETRY";
        }

        public boolean hasParent() {
            return parent != NO_PARENT;
        }

        public boolean flag(int bit) {
            return (flags & bit) != 0;
        }

        public byte[] encodePayload() {
            byte[] b = new byte[18 + 3 * neighbours.size()];
            Bytes.put16(b, 0, node);
            Bytes.put16(b, 2, parent);
            Bytes.put8(b, 4, hops);
            Bytes.put8(b, 5, rfPower);
            Bytes.put16(b, 6, seq);
            Bytes.put32(b, 8, globalTimeMs);
            Bytes.put16(b, 12, xDm);
            Bytes.put16(b, 14, yDm);
            Bytes.put8(b, 16, flags);
            Bytes.put8(b, 17, neighbours.size());
            for (int i = 0; i < neighbours.size(); i++) {
                Bytes.put16(b, 18 + 3 * i, neighbours.get(i).id());
                Bytes.put8(b, 20 + 3 * i, neighbours.get(i).quality());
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
            Bytes.check("target", target, 0, 0xFFFF);
            Bytes.check("command", command, 0, 0xFF);
            Bytes.check("arg", arg, 0, 0xFF);
            Bytes.check("seq", seq, 0, 0xFFFF);
            Bytes.check("xDm", xDm, Short.MIN_VALUE, Short.MAX_VALUE);
            Bytes.check("yDm", yDm, Short.MIN_VALUE, Short.MAX_VALUE);
        }

        public int am() {
            return AM_CONTROL;
        }

        public String typeName() {
            return "CONTROL";
        }

        public byte[] encodePayload() {
            byte[] b = new byte[10];
            Bytes.put16(b, 0, target);
            Bytes.put8(b, 2, command);
            Bytes.put8(b, 3, arg);
            Bytes.put16(b, 4, seq);
            Bytes.put16(b, 6, xDm);
            Bytes.put16(b, 8, yDm);
            return b;
        }
    }

    /** mote -> PC: answer to a CONTROL; status 0 ok, 1 unknown command, 2 bad argument. */
    record ControlAck(int node, int seq, int command, int status) implements Message {
        public static final int OK = 0;
        public static final int UNKNOWN_COMMAND = 1;
        public static final int BAD_ARGUMENT = 2;

        public ControlAck {
            Bytes.check("node", node, 0, 0xFFFF);
            Bytes.check("seq", seq, 0, 0xFFFF);
            Bytes.check("command", command, 0, 0xFF);
            Bytes.check("status", status, 0, 0xFF);
        }

        public int am() {
            return AM_CONTROL_ACK;
        }

        public String typeName() {
            return "CONTROL_ACK";
        }

        public byte[] encodePayload() {
            byte[] b = new byte[6];
            Bytes.put16(b, 0, node);
            Bytes.put16(b, 2, seq);
            Bytes.put8(b, 4, command);
            Bytes.put8(b, 5, status);
            return b;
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
            return "Raw[am=0x" + Integer.toHexString(am) + ", payload=" + HexFormat.of().formatHex(payload) + "]";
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
            return o instanceof Malformed m && m.am == am && Arrays.equals(m.payload, payload)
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
