package org.netconsole.app.io;

import static org.netconsole.app.io.AsciiBuffer.ascii;

import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.RawFrame;

/**
 * The decoded dump format: one JSON object per valid packet (JSON Lines), as `decode`, NetConsole
 * and the Listener write it, and one per frame that is not a packet (raw), each with its
 * {@code crc}. Documented in docs/DUMP_FORMAT.md. The {@code payload} hex is the authority;
 * {@code fields} is a readable decoding of it.
 *
 * <p>Written as bytes with pre-encoded keys (no generator, no String per packet): `decode` writes
 * hundreds of megabytes of it. The output is byte for byte what Jackson's compact generator wrote
 * for the same objects (DumpFormatTest checks it against Jackson). This is the one place lines are
 * written: `decode`, {@link CaptureBlocks} and the recorder all come here.
 */
public final class DumpFormat {
    private static final byte[] OFFSET = ascii("{\"offset\":");
    private static final byte[] T_US = ascii(",\"t_us\":");
    private static final byte[] DIALECT_1 = ascii(",\"dialect\":\"tinyos1\"");
    private static final byte[] DIALECT_2 = ascii(",\"dialect\":\"tinyos2\"");
    private static final byte[] DIALECT_NULL = ascii(",\"dialect\":null");
    private static final byte[] ACK_TOKEN = ascii(",\"ackToken\":");
    private static final byte[][] AM_DEST = {ascii(",\"am\":"), ascii(",\"dest\":")};
    private static final byte[][] SRC_KEY = {ascii(",\"src\":")};
    private static final byte[] SRC_NULL = ascii(",\"src\":null");
    private static final byte[][] GROUP_KEY = {ascii(",\"group\":")};
    private static final byte[] PAYLOAD = ascii(",\"payload\":\"");
    private static final byte[] TYPE_NULL = ascii("\",\"type\":null");
    private static final byte[] FIELDS_NULL = ascii(",\"fields\":null");
    private static final byte[] FIELDS = ascii(",\"fields\":");
    private static final byte[] ERROR = ascii(",\"error\":");
    private static final byte[] FRAME = ascii(",\"frame\":\"");
    private static final byte[] CRC = ascii(",\"crc\":\"");
    // protocol byte, token, the longer (2.x) header, a 255-byte payload, offset and t_us
    static final int MAX_CRC_INPUT = 2 + 8 + 255 + 16;
    private static final byte[][] TYPES = new byte[256][];

    static {
        for (int am = 0; am < 256; am++) {
            String name = MessageCodec.typeName(am);
            TYPES[am] = name == null ? TYPE_NULL : ascii("\",\"type\":\"" + name + "\"");
        }
    }

    /** Key names of {@code fields}, pre-encoded: {@code {"navmote":} and {@code ,"session":}. */
    private static final class Keys {
        final byte[][] k;

        Keys(String... names) {
            k = new byte[names.length][];
            for (int i = 0; i < names.length; i++) {
                k[i] = ascii((i == 0 ? "{\"" : ",\"") + names[i] + "\":");
            }
        }
    }

    private static final Keys NAV_PING = new Keys("navmote", "session", "linesPending", "batteryDeciVolt");
    private static final Keys NAV_PING_REPLY = new Keys("netmote", "freeLines", "linkQuality");
    private static final Keys NAV_DUMP = new Keys("navmote", "session", "reserved", "lineSeq", "line");
    private static final Keys NAV_DUMP_ACK = new Keys("netmote", "navmote", "session", "lineSeq");
    private static final Keys EXFIL = new Keys("origin", "navmote", "session", "hops", "lineSeq", "line");
    private static final Keys TELEMETRY = new Keys("node", "parent", "hops", "rfPower", "seq", "globalTimeMs", "xDm",
            "yDm", "flags", "n", "neighbours");
    private static final Keys NEIGHBOUR = new Keys("id", "quality");
    private static final Keys CONTROL = new Keys("target", "command", "arg", "seq", "xDm", "yDm");
    private static final Keys CONTROL_ACK = new Keys("node", "seq", "command", "status");
    private static final Keys HEADER = new Keys("kind", "tick", "navmote", "rateCentiHz", "startXDm", "startYDm",
            "sessionStartGlobalMs");
    private static final Keys SAMPLE = new Keys("kind", "tick", "ax", "ay", "az", "mx", "my", "mz");
    private static final Keys EVENT = new Keys("kind", "tick", "code");

    private DumpFormat() {
    }

    /** JSON Lines: each packet and raw frame as its object and a newline, for {@link CaptureBlocks}. */
    public static final CaptureBlocks.Format LINES = new CaptureBlocks.Format() {
        @Override
        public void packet(AsciiBuffer b, ReceivedPacket p) {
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
        Packet p = rp.packet();
        b.append(OFFSET).append(rp.offset());
        if (rp.timeMicros() != 0) {
            b.append(T_US).append(rp.timeMicros());
        }
        b.append(p.dialect() == Dialect.TINYOS1 ? DIALECT_1 : DIALECT_2);
        if (rp.kind() == Frame.Kind.PACKET_ACK) {
            b.append(ACK_TOKEN).append(rp.token());
        }
        long[] v = b.values();
        v[0] = p.am();
        v[1] = p.dest();
        b.appendPairs(AM_DEST, 0, 2);
        if (p.hasSrc()) {
            v[0] = p.src();
            b.appendPairs(SRC_KEY, 0, 1);
        } else {
            b.append(SRC_NULL);
        }
        v[0] = p.group();
        b.appendPairs(GROUP_KEY, 0, 1).append(PAYLOAD);
        b.ensure(2 * p.payloadLength());
        for (int i = 0, n = p.payloadLength(); i < n; i++) {
            b.appendHex(p.payloadByte(i));
        }
        b.append(TYPES[p.am()]);
        Message m = rp.message();
        if (m instanceof Message.Malformed bad) {
            b.append(FIELDS_NULL).append(ERROR).appendJsonString(bad.reason());
        } else if (m instanceof Message.Raw) {
            b.append(FIELDS_NULL);
        } else {
            b.append(FIELDS);
            appendFields(b, m);
        }
        appendCrc(b, crc(rp.kind(), rp.token(), p, rp.offset(), rp.timeMicros(), b.scratch(MAX_CRC_INPUT)));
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
        appendCrc(b, crc(content, content.length, f.offset(), f.timeMicros()));
        b.append('}');
    }

    private static void appendCrc(AsciiBuffer b, int crc) {
        b.append(CRC).appendHex(crc >>> 24).appendHex((crc >>> 16) & 0xFF).appendHex((crc >>> 8) & 0xFF)
                .appendHex(crc & 0xFF).append('"');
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
        int n = 0;
        boolean ack = kind == Frame.Kind.PACKET_ACK;
        scratch[n++] = (byte) (ack ? p.dialect().packetAckByte() : p.dialect().packetNoAckByte());
        if (ack) {
            scratch[n++] = (byte) token;
        }
        if (p.dialect() == Dialect.TINYOS1) {
            scratch[n++] = (byte) p.dest();
            scratch[n++] = (byte) (p.dest() >>> 8);
            scratch[n++] = (byte) p.am();
            scratch[n++] = (byte) p.group();
            scratch[n++] = (byte) p.payloadLength();
        } else {
            scratch[n++] = 0;
            scratch[n++] = (byte) (p.dest() >>> 8);
            scratch[n++] = (byte) p.dest();
            scratch[n++] = (byte) (p.src() >>> 8);
            scratch[n++] = (byte) p.src();
            scratch[n++] = (byte) p.payloadLength();
            scratch[n++] = (byte) p.group();
            scratch[n++] = (byte) p.am();
        }
        for (int i = 0, len = p.payloadLength(); i < len; i++) {
            scratch[n++] = (byte) p.payloadByte(i);
        }
        return crc(scratch, n, offset, timeMicros);
    }

    /**
     * The crc of a frame whose content is the first {@code n} bytes of {@code content}; offset and
     * time go into the array after them when it has the room (else into a copy).
     */
    static int crc(byte[] content, int n, long offset, long timeMicros) {
        byte[] b = content.length >= n + 16 ? content : java.util.Arrays.copyOf(content, n + 16);
        for (int shift = 56; shift >= 0; shift -= 8) {
            b[n++] = (byte) (offset >>> shift);
        }
        for (int shift = 56; shift >= 0; shift -= 8) {
            b[n++] = (byte) (timeMicros >>> shift);
        }
        java.util.zip.CRC32C c = new java.util.zip.CRC32C();
        c.update(b, 0, n);
        return (int) c.getValue();
    }

    /** Writes one packet through a generator (the recorder's line), the same bytes as {@link #append}. */
    public static void write(JsonGenerator g, ReceivedPacket rp) throws IOException {
        AsciiBuffer b = new AsciiBuffer(512);
        append(b, rp);
        g.writeRaw(new String(b.toByteArray(), StandardCharsets.UTF_8));
    }

    // One small method per message type: each compiles on its own, the common ones early. The
    // numbers go through appendPairs: one loop, not a number writer per field.
    private static void appendFields(AsciiBuffer b, Message m) {
        long[] v = b.values();
        if (m instanceof Message.Exfil x) {
            v[0] = x.origin();
            v[1] = x.navmote();
            v[2] = x.session();
            v[3] = x.hops();
            v[4] = x.lineSeq();
            b.appendPairs(EXFIL.k, 0, 5).append(EXFIL.k[5]);
            appendLine(b, x.line());
        } else if (m instanceof Message.Telemetry x) {
            telemetry(b, x);
        } else if (m instanceof Message.NavDump x) {
            v[0] = x.navmote();
            v[1] = x.session();
            v[2] = 0;
            v[3] = x.lineSeq();
            b.appendPairs(NAV_DUMP.k, 0, 4).append(NAV_DUMP.k[4]);
            appendLine(b, x.line());
        } else if (m instanceof Message.NavPing x) {
            v[0] = x.navmote();
            v[1] = x.session();
            v[2] = x.linesPending();
            v[3] = x.batteryDeciVolt();
            b.appendPairs(NAV_PING.k, 0, 4);
        } else if (m instanceof Message.NavPingReply x) {
            v[0] = x.netmote();
            v[1] = x.freeLines();
            v[2] = x.linkQuality();
            b.appendPairs(NAV_PING_REPLY.k, 0, 3);
        } else if (m instanceof Message.NavDumpAck x) {
            v[0] = x.netmote();
            v[1] = x.navmote();
            v[2] = x.session();
            v[3] = x.lineSeq();
            b.appendPairs(NAV_DUMP_ACK.k, 0, 4);
        } else if (m instanceof Message.Control x) {
            v[0] = x.target();
            v[1] = x.command();
            v[2] = x.arg();
            v[3] = x.seq();
            v[4] = x.xDm();
            v[5] = x.yDm();
            b.appendPairs(CONTROL.k, 0, 6);
        } else if (m instanceof Message.ControlAck x) {
            v[0] = x.node();
            v[1] = x.seq();
            v[2] = x.command();
            v[3] = x.status();
            b.appendPairs(CONTROL_ACK.k, 0, 4);
        } else {
            b.append('{');
        }
        b.append('}');
    }

    private static void telemetry(AsciiBuffer b, Message.Telemetry x) {
        long[] v = b.values();
        v[0] = x.node();
        v[1] = x.parent();
        v[2] = x.hops();
        v[3] = x.rfPower();
        v[4] = x.seq();
        v[5] = x.globalTimeMs();
        v[6] = x.xDm();
        v[7] = x.yDm();
        v[8] = x.flags();
        v[9] = x.neighbours().size();
        b.appendPairs(TELEMETRY.k, 0, 10).append(TELEMETRY.k[10]).append('[');
        boolean first = true;
        for (Message.Neighbour n : x.neighbours()) {
            if (!first) {
                b.append(',');
            }
            first = false;
            v[0] = n.id();
            v[1] = n.quality();
            b.appendPairs(NEIGHBOUR.k, 0, 2).append('}');
        }
        b.append(']');
    }

    private static void appendLine(AsciiBuffer b, Line line) {
        long[] v = b.values();
        v[0] = line.tick();
        int n;
        byte[][] k;
        if (line instanceof Line.Sample s) {
            k = SAMPLE.k;
            v[1] = s.ax();
            v[2] = s.ay();
            v[3] = s.az();
            v[4] = s.mx();
            v[5] = s.my();
            v[6] = s.mz();
            n = 7;
        } else if (line instanceof Line.Header h) {
            k = HEADER.k;
            v[1] = h.navmote();
            v[2] = h.rateCentiHz();
            v[3] = h.startXDm();
            v[4] = h.startYDm();
            v[5] = h.sessionStartGlobalMs();
            n = 6;
        } else {
            k = EVENT.k;
            v[1] = ((Line.Event) line).code();
            n = 2;
        }
        b.append(k[0]).append('"').append(line.kind()).append('"').appendPairs(k, 1, n).append('}');
    }

}
