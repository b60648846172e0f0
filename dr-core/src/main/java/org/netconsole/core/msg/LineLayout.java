package org.netconsole.core.msg;

import static org.netconsole.core.msg.Field.i16;
import static org.netconsole.core.msg.Field.u16;
import static org.netconsole.core.msg.Field.u24;
import static org.netconsole.core.msg.Field.u32;
import static org.netconsole.core.msg.Field.u8;

/**
 * The 16-byte line of PROTOCOL.md section 5, one layout per kind byte: after the kind (byte 0) and
 * {@link #TICK} (1..3), the kind's fields in wire order (the order of the record's components and
 * of the dump format's keys). {@link Line} decodes, encodes and checks with it; the dump writer
 * reads its names and values from it.
 */
public enum LineLayout {
    HEADER(
            'H',
            u16("navmote", 4),
            u16("rateCentiHz", 6).range("rateCentiHz", 1, 0xFFFF).scaled(0.01, "Hz"),
            i16("startXDm", 8).scaled(0.1, "m"),
            i16("startYDm", 10).scaled(0.1, "m"),
            u32("sessionStartGlobalMs", 12)),
    MAX('M', channels()),
    MIN('m', channels()),
    RAW('R', channels()),
    /** The code, then 11 zero bytes. */
    EVENT('E', u8("code", 4).range("event code", Line.Event.CALIBRATION_START, Line.Event.OPERATOR_MARK));

    /** The dump format's key of the kind byte, written as a one-character string. */
    public static final String KIND = "kind";

    public static final Field TICK = u24("tick", 1).range("tick", 0, Line.MAX_TICK);

    private static final LineLayout[] BY_KIND = new LineLayout[256];

    static {
        for (LineLayout l : values()) {
            BY_KIND[l.kind] = l;
        }
    }

    private final char kind;
    private final Fields fields;

    LineLayout(char kind, Field... fields) {
        this.kind = kind;
        this.fields = new Fields(fields);
    }

    /** ax, ay, az in milli-g, mx, my, mz in units of 10 nT. */
    private static Field[] channels() {
        return new Field[] {
            i16("ax", 4).scaled(0.001, "g"),
            i16("ay", 6).scaled(0.001, "g"),
            i16("az", 8).scaled(0.001, "g"),
            i16("mx", 10).scaled(10, "nT"),
            i16("my", 12).scaled(10, "nT"),
            i16("mz", 14).scaled(10, "nT")
        };
    }

    /** The layout of kind byte {@code kind}, or null for a kind the protocol does not define. */
    public static LineLayout of(int kind) {
        return BY_KIND[kind & 0xFF];
    }

    public char kind() {
        return kind;
    }

    public Fields fields() {
        return fields;
    }

    /** Why the 16 bytes at {@code b[off]} are not a valid line, or null when they are. */
    public static String problem(byte[] b, int off) {
        LineLayout l = of(b[off]);
        if (l == null) {
            return "unknown line kind 0x" + java.util.HexFormat.of().toHexDigits(b[off]);
        }
        if (l == EVENT) {
            for (int i = 5; i < Line.SIZE; i++) {
                if (b[off + i] != 0) {
                    return "event line has non-zero padding";
                }
            }
        }
        return l.fields.problem(b, off);
    }

    /** A line of this kind at {@code tick} with {@code values} in wire order. */
    byte[] encode(int tick, long... values) {
        byte[] b = new byte[Line.SIZE];
        b[0] = (byte) kind;
        TICK.write(b, 0, tick);
        for (int i = 0; i < values.length; i++) {
            fields.get(i).write(b, 0, values[i]);
        }
        return b;
    }
}
