package org.netconsole.link.dump;

import static org.netconsole.core.text.AsciiBytes.ascii;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.zip.CRC32C;
import org.netconsole.core.msg.Field;
import org.netconsole.core.msg.Fields;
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
    private static final byte[] AM = ascii(",\"am\":");
    // The keys before a packet's numbers, with the constants between them.
    private static final byte[] DIALECT_1_AM = ascii(",\"dialect\":\"tinyos1\",\"am\":");
    private static final byte[] DIALECT_2_AM = ascii(",\"dialect\":\"tinyos2\",\"am\":");
    private static final byte[] DIALECT_1_ACK = ascii(",\"dialect\":\"tinyos1\",\"ackToken\":");
    private static final byte[] DIALECT_2_ACK = ascii(",\"dialect\":\"tinyos2\",\"ackToken\":");
    private static final byte[] DEST = ascii(",\"dest\":");
    private static final byte[] SRC = ascii(",\"src\":");
    private static final byte[] GROUP = ascii(",\"group\":");
    private static final byte[] SRC_NULL_GROUP = ascii(",\"src\":null,\"group\":");
    private static final byte[] PAYLOAD = ascii(",\"payload\":\"");
    private static final byte[] TYPE_NULL = ascii("\",\"type\":null");
    private static final byte[] FIELDS_NULL = ascii(",\"fields\":null");
    private static final byte[] ERROR = ascii(",\"error\":");
    private static final byte[] FRAME = ascii(",\"frame\":\"");
    private static final byte[] CRC = ascii(",\"crc\":\"");
    private static final byte[] LINE_END = ascii("}}");
    private static final byte[] FIELDS_END = ascii("}");
    private static final byte[] FIRST_NEIGHBOUR = ascii(",\"" + MessageType.NEIGHBOURS + "\":[{\"id\":");
    private static final byte[] NEXT_NEIGHBOUR = ascii("},{\"id\":");
    private static final byte[] NEIGHBOURS_END = ascii("}]}");
    private static final byte[] NO_NEIGHBOURS = ascii(",\"" + MessageType.NEIGHBOURS + "\":[]}");
    // protocol byte, token, the longer (2.x) header, a 255-byte payload, offset and t_us
    static final int MAX_CRC_INPUT = PacketView.MAX_CONTENT + 16;
    private static final byte[][] TYPES = new byte[256][];
    /** Per message type, its fields' keys: {@code ","type":"NAV_PING","fields":{"navmote":}, {@code ,"session":}, ... */
    private static final byte[][][] KEYS = new byte[MessageType.values().length][][];
    /** Per line kind, its fields' keys after the tick: {@code ,"ax":}, ... */
    private static final byte[][][] LINE_KEYS = new byte[LineLayout.values().length][][];
    /** Per line kind, the key of its tick: {@code ,"line":{"kind":"M","tick":}. */
    private static final byte[][] LINE_TICK = new byte[LineLayout.values().length][];

    private static final byte[][] NEIGHBOUR_KEYS = keys(MessageType.NEIGHBOUR, true);

    static {
        for (int am = 0; am < 256; am++) {
            MessageType t = MessageType.of(am);
            TYPES[am] = t == null ? TYPE_NULL : ascii("\",\"type\":\"" + t.name() + "\"");
        }
        for (MessageType t : MessageType.values()) {
            byte[][] k = keys(t.fields().list(), true);
            k[0] = ascii("\",\"type\":\"" + t.name() + "\",\"fields\":" + new String(k[0], StandardCharsets.US_ASCII));
            KEYS[t.ordinal()] = k;
        }
        for (LineLayout l : LineLayout.values()) {
            LINE_KEYS[l.ordinal()] = keys(l.fields().list(), false);
            LINE_TICK[l.ordinal()] = ascii(",\"" + MessageType.LINE + "\":{\"" + LineLayout.KIND + "\":\"" + l.kind()
                    + "\",\"" + LineLayout.TICK.name() + "\":");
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
        public boolean packet(AsciiBuffer b, PacketView p) {
            boolean malformed = append(b, p);
            b.append('\n');
            return malformed;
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

    /**
     * One packet where its bytes lie, as one JSON object, no newline; returns whether it is of a known type
     * whose payload does not fit (its {@code error}). Its numbers and the keys before them are gathered first
     * and written by one loop ({@link AsciiBuffer#appendPairs}), the numbers before the payload and those after
     * it: the JIT compiles one copy of the number writer instead of one per key, which is most of what a whole
     * `decode` run spends compiling. (One loop with the payload's hex inside was measured 10-15 % slower once
     * compiled.)
     */
    public static boolean append(AsciiBuffer b, PacketView v) {
        byte[][] k = b.keys();
        long[] x = b.values();
        int n = 0;
        k[n] = OFFSET;
        x[n++] = v.offset();
        if (v.timeMicros() != 0) {
            k[n] = T_US;
            x[n++] = v.timeMicros();
        }
        int header = n;
        boolean one = v.dialect() == Dialect.TINYOS1;
        if (v.kind() == Frame.Kind.PACKET_ACK) {
            k[n] = one ? DIALECT_1_ACK : DIALECT_2_ACK;
            x[n++] = v.token();
            k[n] = AM;
        } else {
            k[n] = one ? DIALECT_1_AM : DIALECT_2_AM;
        }
        x[n++] = v.am();
        k[n] = DEST;
        x[n++] = v.dest();
        if (v.src() != Packet.NO_SRC) {
            k[n] = SRC;
            x[n++] = v.src();
            k[n] = GROUP;
        } else {
            k[n] = SRC_NULL_GROUP;
        }
        x[n++] = v.group();
        byte[] bytes = v.bytes();
        int p = v.payloadStart();
        int len = v.payloadLength();
        b.appendPairs(k, x, header)
                .appendPairs(k, x, header, n, b.header())
                .append(PAYLOAD)
                .appendHex(bytes, p, len);
        MessageType t = MessageType.of(v.am());
        String bad = t == null ? null : t.problem(bytes, p, len);
        if (t == null) {
            b.append(TYPES[v.am()]).append(FIELDS_NULL);
        } else if (bad != null) {
            b.append(TYPES[v.am()]).append(FIELDS_NULL).append(ERROR).appendJsonString(bad);
        } else {
            n = fields(k, x, t, bytes, p);
            b.appendPairs(k, x, 0, n, b.fields()).append(k[n]);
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
        return bad != null;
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
        b.append(CRC).appendHex32(crc).append('"');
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

    /**
     * A valid payload's keys and numbers, from {@code ","type":"...","fields":{"first":} on, by its
     * type's layout (then its line's, or TELEMETRY's neighbours'), into {@code k} and {@code x};
     * returns how many, {@code n}, with what closes them in {@code k[n]} (the line's object, the neighbour
     * list, the fields' object): read here, where the neighbours are counted once.
     */
    private static int fields(byte[][] k, long[] x, MessageType t, byte[] bytes, int p) {
        byte[][] keys = KEYS[t.ordinal()];
        Fields f = t.fields();
        int n = 0;
        for (int i = 0, count = f.count(); i < count; i++) {
            k[n] = keys[i];
            x[n++] = f.get(i).read(bytes, p);
        }
        if (t.lineAt() >= 0) {
            int at = p + t.lineAt();
            LineLayout l = LineLayout.of(bytes[at]);
            k[n] = LINE_TICK[l.ordinal()];
            x[n++] = LineLayout.TICK.read(bytes, at);
            byte[][] lineKeys = LINE_KEYS[l.ordinal()];
            Fields lf = l.fields();
            for (int i = 0, count = lf.count(); i < count; i++) {
                k[n] = lineKeys[i];
                x[n++] = lf.get(i).read(bytes, at);
            }
            k[n] = LINE_END;
        } else if (t == MessageType.TELEMETRY) {
            int count = (int) x[n - 1]; // the last field counts the neighbours
            for (int j = 0; j < count; j++) {
                int at = p + t.length() + MessageType.NEIGHBOUR_SIZE * j;
                for (int i = 0; i < NEIGHBOUR_KEYS.length; i++) {
                    k[n] = i > 0 ? NEIGHBOUR_KEYS[i] : j > 0 ? NEXT_NEIGHBOUR : FIRST_NEIGHBOUR;
                    x[n++] = MessageType.NEIGHBOUR.get(i).read(bytes, at);
                }
            }
            k[n] = count > 0 ? NEIGHBOURS_END : NO_NEIGHBOURS;
        } else {
            k[n] = FIELDS_END;
        }
        return n;
    }
}
