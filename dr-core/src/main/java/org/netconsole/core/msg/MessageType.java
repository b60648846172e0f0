package org.netconsole.core.msg;

import static org.netconsole.core.msg.Field.i16;
import static org.netconsole.core.msg.Field.u16;
import static org.netconsole.core.msg.Field.u32;
import static org.netconsole.core.msg.Field.u8;

import java.util.List;

/**
 * The payload layout of each message of PROTOCOL.md section 4, in one table: its AM type, its
 * length, its fields in wire order (the order of the record's components and of the dump format's
 * keys), where a line lies in it, and TELEMETRY's neighbour list. {@link MessageCodec} decodes and
 * the records encode and check with it; the dump writer and the summaries read their names, values
 * and scales from it. {@link #problem} is the one validity rule: a payload it finds nothing wrong
 * with decodes to a record, any other is {@link Message.Malformed} with its reason.
 */
public enum MessageType {
    NAV_PING(
            Message.AM_NAV_PING,
            6,
            -1,
            u16("navmote", 0),
            u8("session", 2),
            u16("linesPending", 3),
            u8("batteryDeciVolt", 5).scaled(0.1, "V")),
    NAV_PING_REPLY(Message.AM_NAV_PING_REPLY, 5, -1, u16("netmote", 0), u16("freeLines", 2), u8("linkQuality", 4)),
    NAV_DUMP(
            Message.AM_NAV_DUMP,
            22,
            6,
            u16("navmote", 0),
            u8("session", 2),
            u8("reserved", 3).range("reserved byte", 0, 0),
            u16("lineSeq", 4)),
    NAV_DUMP_ACK(
            Message.AM_NAV_DUMP_ACK, 7, -1, u16("netmote", 0), u16("navmote", 2), u8("session", 4), u16("lineSeq", 5)),
    EXFIL(
            Message.AM_EXFIL,
            24,
            8,
            u16("origin", 0),
            u16("navmote", 2),
            u8("session", 4),
            u8("hops", 5),
            u16("lineSeq", 6)),
    /** 18 bytes, then {@code n} (its last field) neighbours of {@link #NEIGHBOUR} at 18. */
    TELEMETRY(
            Message.AM_TELEMETRY,
            18,
            -1,
            u16("node", 0),
            u16("parent", 2),
            u8("hops", 4),
            u8("rfPower", 5),
            u16("seq", 6),
            u32("globalTimeMs", 8),
            i16("xDm", 12).scaled(0.1, "m"),
            i16("yDm", 14).scaled(0.1, "m"),
            u8("flags", 16),
            u8("n", 17).range("neighbour count", 0, Message.Telemetry.MAX_NEIGHBOURS)),
    CONTROL(
            Message.AM_CONTROL,
            10,
            -1,
            u16("target", 0),
            u8("command", 2),
            u8("arg", 3),
            u16("seq", 4),
            i16("xDm", 6).scaled(0.1, "m"),
            i16("yDm", 8).scaled(0.1, "m")),
    CONTROL_ACK(Message.AM_CONTROL_ACK, 6, -1, u16("node", 0), u16("seq", 2), u8("command", 4), u8("status", 5));

    /** The dump format's key of a message's line. */
    public static final String LINE = "line";
    /** The dump format's key of TELEMETRY's neighbour list. */
    public static final String NEIGHBOURS = "neighbours";
    /** One TELEMETRY neighbour, at {@code 18 + 3 i}. */
    public static final List<Field> NEIGHBOUR =
            List.of(u16("id", 0).range("neighbour id", 0, 0xFFFF), u8("quality", 2));

    public static final int NEIGHBOUR_SIZE = 3;

    private static final MessageType[] BY_AM = new MessageType[256];

    static {
        for (MessageType t : values()) {
            BY_AM[t.am] = t;
        }
    }

    private final int am;
    private final int length;
    private final int lineAt;
    private final Fields fields;

    MessageType(int am, int length, int lineAt, Field... fields) {
        this.am = am;
        this.length = length;
        this.lineAt = lineAt;
        this.fields = new Fields(fields);
    }

    /** The layout of AM type {@code am}, or null when the protocol does not define it. */
    public static MessageType of(int am) {
        return am >= 0 && am < 256 ? BY_AM[am] : null;
    }

    public int am() {
        return am;
    }

    /** The payload's length; TELEMETRY's without its neighbours. */
    public int length() {
        return length;
    }

    /** Where the 16-byte line starts in the payload, or -1 when the message carries none. */
    public int lineAt() {
        return lineAt;
    }

    public Fields fields() {
        return fields;
    }

    /**
     * Why the payload {@code p[off, off + len)} is not a valid message of this type, or null when
     * it is: its length, a field outside its range, its line ({@link LineLayout#problem}).
     */
    public String problem(byte[] p, int off, int len) {
        if (this == TELEMETRY) {
            if (len < length) {
                return "TELEMETRY needs at least 18 bytes, got " + len;
            }
            int n = p[off + 17] & 0xFF;
            if (n > Message.Telemetry.MAX_NEIGHBOURS) {
                return "TELEMETRY lists " + n + " neighbours, at most 3 allowed";
            }
            return len == length + NEIGHBOUR_SIZE * n ? null : lengthProblem(len, length + NEIGHBOUR_SIZE * n);
        }
        if (len != length) {
            return lengthProblem(len, length);
        }
        String why = fields.problem(p, off);
        if (why != null) {
            return why;
        }
        if (lineAt >= 0) {
            why = LineLayout.problem(p, off + lineAt);
            if (why != null) {
                return "bad line: " + why;
            }
        }
        return null;
    }

    private static String lengthProblem(int len, int expected) {
        return "payload of " + len + " bytes, expected " + expected;
    }

    /** A payload of this type's length (TELEMETRY's fixed part: add the neighbours) with {@code values} in wire order. */
    byte[] encode(int extra, long... values) {
        byte[] b = new byte[length + extra];
        for (int i = 0; i < fields.count(); i++) {
            fields.get(i).write(b, 0, values[i]);
        }
        return b;
    }
}
