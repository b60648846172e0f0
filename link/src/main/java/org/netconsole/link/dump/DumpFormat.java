package org.netconsole.link.dump;

import static org.netconsole.link.dump.AsciiBuffer.ascii;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.zip.CRC32C;
import org.netconsole.core.msg.Field;
import org.netconsole.core.msg.LineLayout;
import org.netconsole.core.msg.MessageType;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.PacketView;
import org.netconsole.core.wire.RawFrame;

/**
 * The decoded dump format: one JSON object per valid packet (JSON Lines), as `decode`, NetConsole
 * and the Listener write it, and one per frame that is not a packet (raw), each with its
 * {@code crc}. Documented in docs/DUMP_FORMAT.md. The {@code payload} hex is the authority;
 * {@code fields} is a readable decoding of it.
 *
 * <p>Written as bytes with pre-encoded keys (no generator, no String per packet): `decode` writes
 * hundreds of megabytes of it. A packet is written from its bytes where they lie ({@link PacketView}),
 * its {@code fields} by the layouts of {@link MessageType} and {@link LineLayout} (names, offsets,
 * widths, signs), so `decode` makes no record per packet. The output is byte for byte what Jackson's
 * compact generator wrote for the same objects (DumpFormatTest, DecodeGoldenTest). This is the one
 * place lines are written: `decode`, {@link CaptureBlocks} and the recorder all come here.
 */
public final class DumpFormat {
    private static final byte[] OFFSET = ascii("{\"offset\":");
    private static final byte[] T_US = ascii(",\"t_us\":");
    private static final byte[] DIALECT_1 = ascii(",\"dialect\":\"tinyos1\"");
    private static final byte[] DIALECT_2 = ascii(",\"dialect\":\"tinyos2\"");
    private static final byte[] DIALECT_NULL = ascii(",\"dialect\":null");
    private static final byte[] ACK_TOKEN = ascii(",\"ackToken\":");
    private static final byte[] AM = ascii(",\"am\":");
    private static final byte[] DEST = ascii(",\"dest\":");
    private static final byte[] SRC = ascii(",\"src\":");
    private static final byte[] SRC_NULL = ascii(",\"src\":null");
    private static final byte[] GROUP = ascii(",\"group\":");
    private static final byte[] PAYLOAD = ascii(",\"payload\":\"");
    private static final byte[] TYPE_NULL = ascii("\",\"type\":null");
    private static final byte[] FIELDS_NULL = ascii(",\"fields\":null");
    private static final byte[] FIELDS = ascii(",\"fields\":");
    private static final byte[] ERROR = ascii(",\"error\":");
    private static final byte[] FRAME = ascii(",\"frame\":\"");
    private static final byte[] CRC = ascii(",\"crc\":\"");
    private static final byte[] LINE_KIND = ascii(",\"" + MessageType.LINE + "\":{\"" + LineLayout.KIND + "\":\"");
    private static final byte[] TICK = ascii("\"," + "\"" + LineLayout.TICK.name() + "\":");
    private static final byte[] NEIGHBOURS = ascii(",\"" + MessageType.NEIGHBOURS + "\":[");
    // protocol byte, token, the longer (2.x) header, a 255-byte payload, offset and t_us
    static final int MAX_CRC_INPUT = PacketView.MAX_CONTENT + 16;
    private static final byte[][] TYPES = new byte[256][];
    /** Per message type, its fields' keys: {@code {"navmote":}, {@code ,"session":}, ... */
    private static final byte[][][] KEYS = new byte[MessageType.values().length][][];
    /** Per line kind, its fields' keys after the tick: {@code ,"ax":}, ... */
    private static final byte[][][] LINE_KEYS = new byte[LineLayout.values().length][][];

    private static final byte[][] NEIGHBOUR_KEYS = keys(MessageType.NEIGHBOUR, true);

    static {
        for (int am = 0; am < 256; am++) {
            MessageType t = MessageType.of(am);
            TYPES[am] = t == null ? TYPE_NULL : ascii("\",\"type\":\"" + t.name() + "\"");
        }
        for (MessageType t : MessageType.values()) {
            KEYS[t.ordinal()] = keys(t.fields().list(), true);
        }
        for (LineLayout l : LineLayout.values()) {
            LINE_KEYS[l.ordinal()] = keys(l.fields().list(), false);
        }
    }

    private static byte[][] keys(java.util.List<Field> fields, boolean opens) {
        byte[][] k = new byte[fields.size()][];
        for (int i = 0; i < k.length; i++) {
            k[i] = ascii((i == 0 && opens ? "{\"" : ",\"") + fields.get(i).name() + "\":");
        }
        return k;
    }

    private DumpFormat() {}

    /** JSON Lines: each packet and raw frame as its object and a newline, for {@link CaptureBlocks}. */
    public static final CaptureBlocks.Format LINES = new CaptureBlocks.Format() {
        @Override
        public void packet(AsciiBuffer b, PacketView p) {
            append(b, p);
            b.append('\n');
        }

        @Override
        public void raw(AsciiBuffer b, RawFrame f) {
            append(b, f);
            b.append('\n');
        }
    };

    /** One packet as one JSON object, no newline. */
    public static void append(AsciiBuffer b, ReceivedPacket rp) {
        append(b, b.view(rp));
    }

    /** One packet where its bytes lie, as one JSON object, no newline. */
    public static void append(AsciiBuffer b, PacketView v) {
        b.append(OFFSET).append(v.offset());
        if (v.timeMicros() != 0) {
            b.append(T_US).append(v.timeMicros());
        }
        b.append(v.dialect() == Dialect.TINYOS1 ? DIALECT_1 : DIALECT_2);
        if (v.kind() == Frame.Kind.PACKET_ACK) {
            b.append(ACK_TOKEN).append(v.token());
        }
        b.append(AM).append(v.am()).append(DEST).append(v.dest());
        if (v.src() != Packet.NO_SRC) {
            b.append(SRC).append(v.src());
        } else {
            b.append(SRC_NULL);
        }
        byte[] bytes = v.bytes();
        int p = v.payloadStart();
        int n = v.payloadLength();
        b.append(GROUP).append(v.group()).append(PAYLOAD).appendHex(bytes, p, n).append(TYPES[v.am()]);
        MessageType t = MessageType.of(v.am());
        String bad = t == null ? null : t.problem(bytes, p, n);
        if (t == null) {
            b.append(FIELDS_NULL);
        } else if (bad != null) {
            b.append(FIELDS_NULL).append(ERROR).appendJsonString(bad);
        } else {
            b.append(FIELDS);
            appendFields(b, t, bytes, p);
        }
        appendCrc(
                b,
                crc(
                        b.crc32c(),
                        b.tail(),
                        bytes,
                        v.contentStart(),
                        v.payloadEnd() - v.contentStart(),
                        v.offset(),
                        v.timeMicros()));
        b.append('}');
    }

    /** A good-CRC frame that is not a packet: where, its bytes (protocol byte first, no CRC), why. */
    public static void append(AsciiBuffer b, RawFrame f) {
        b.append(OFFSET).append(f.offset());
        if (f.timeMicros() != 0) {
            b.append(T_US).append(f.timeMicros());
        }
        Dialect d = f.dialect();
        b.append(d == null ? DIALECT_NULL : d == Dialect.TINYOS1 ? DIALECT_1 : DIALECT_2);
        byte[] content = f.content();
        b.append(FRAME).appendHex(content).append('"');
        b.append(ERROR).appendJsonString(f.reason());
        appendCrc(b, crc(b.crc32c(), b.tail(), content, 0, content.length, f.offset(), f.timeMicros()));
        b.append('}');
    }

    private static void appendCrc(AsciiBuffer b, int crc) {
        b.append(CRC)
                .appendHex(crc >>> 24)
                .appendHex((crc >>> 16) & 0xFF)
                .appendHex((crc >>> 8) & 0xFF)
                .appendHex(crc & 0xFF)
                .append('"');
    }

    /**
     * A dump line's {@code crc}: CRC-32C of the frame content as it was on the wire, unescaped and
     * without its CRC-16 (protocol byte, the token of a packet-with-ack frame, the dialect's header,
     * the payload; a raw frame's {@code frame} bytes), then {@code offset} and {@code t_us} (0 when
     * absent) as 8-byte big-endian integers; written as 8 lowercase hex digits. Everything a reader
     * takes from the line is covered (docs/DUMP_FORMAT.md). {@code scratch} holds at least
     * {@link #MAX_CRC_INPUT} bytes: no array per line.
     */
    static int crc(Frame.Kind kind, int token, Packet p, long offset, long timeMicros, byte[] scratch) {
        PacketView v = new PacketView().of(offset, timeMicros, kind, token, p, scratch);
        return crc(new CRC32C(), new byte[16], scratch, 0, v.payloadEnd(), offset, timeMicros);
    }

    /** The crc of a frame whose content is the first {@code n} bytes of {@code content}. */
    static int crc(byte[] content, int n, long offset, long timeMicros) {
        return crc(new CRC32C(), new byte[16], content, 0, n, offset, timeMicros);
    }

    private static int crc(CRC32C c, byte[] tail, byte[] content, int from, int n, long offset, long timeMicros) {
        for (int i = 0; i < 8; i++) {
            tail[i] = (byte) (offset >>> (56 - 8 * i));
            tail[8 + i] = (byte) (timeMicros >>> (56 - 8 * i));
        }
        c.reset();
        c.update(content, from, n);
        c.update(tail, 0, 16);
        return (int) c.getValue();
    }

    /** Writes one packet through a generator (the recorder's line), the same bytes as {@link #append}. */
    public static void write(JsonGenerator g, ReceivedPacket rp) throws IOException {
        AsciiBuffer b = new AsciiBuffer(512);
        append(b, rp);
        g.writeRaw(new String(b.toByteArray(), StandardCharsets.UTF_8));
    }

    /** A valid payload's {@code fields} object, by its type's layout. */
    private static void appendFields(AsciiBuffer b, MessageType t, byte[] bytes, int p) {
        byte[][] keys = KEYS[t.ordinal()];
        for (int i = 0, n = t.fields().count(); i < n; i++) {
            b.append(keys[i]).append(t.fields().get(i).read(bytes, p));
        }
        if (t.lineAt() >= 0) {
            appendLine(b, bytes, p + t.lineAt());
        } else if (t == MessageType.TELEMETRY) {
            b.append(NEIGHBOURS);
            int count = (int) t.fields().get(t.fields().count() - 1).read(bytes, p);
            for (int k = 0; k < count; k++) {
                if (k > 0) {
                    b.append(',');
                }
                int at = p + t.length() + MessageType.NEIGHBOUR_SIZE * k;
                for (int i = 0; i < NEIGHBOUR_KEYS.length; i++) {
                    b.append(NEIGHBOUR_KEYS[i])
                            .append(MessageType.NEIGHBOUR.get(i).read(bytes, at));
                }
                b.append('}');
            }
            b.append(']');
        }
        b.append('}');
    }

    /** A valid line at {@code bytes[at]}: {@code ,"line":{"kind":"M","tick":...}}. */
    private static void appendLine(AsciiBuffer b, byte[] bytes, int at) {
        LineLayout l = LineLayout.of(bytes[at]);
        b.append(LINE_KIND).append(l.kind()).append(TICK).append(LineLayout.TICK.read(bytes, at));
        byte[][] keys = LINE_KEYS[l.ordinal()];
        for (int i = 0, n = l.fields().count(); i < n; i++) {
            b.append(keys[i]).append(l.fields().get(i).read(bytes, at));
        }
        b.append('}');
    }
}
