package org.netconsole.core.wire;

import java.io.ByteArrayOutputStream;
import java.util.function.IntPredicate;

/** Builds frames of either dialect: header, CRC (LSB first), escaping and flags. Pure functions. */
public final class FrameEncoder {
    private FrameEncoder() {}

    /** A mote-to-PC style frame: packet, no ack wanted. */
    public static byte[] encode(Packet p) {
        return frame(content(p.dialect().packetNoAckByte(), -1, p), b -> false);
    }

    /** A packet-with-ack frame carrying {@code token} (TinyOS 1.x token / 2.x sequence byte). */
    public static byte[] encodeWithAck(Packet p, int token) {
        return frame(content(p.dialect().packetAckByte(), token & 0xFF, p), b -> false);
    }

    /** The acknowledgement of a packet-with-ack frame. */
    public static byte[] encodeAck(Dialect d, int token) {
        return frame(new byte[] {(byte) d.ackByte(), (byte) token}, b -> false);
    }

    /**
     * The unescaped frame content (protocol byte, optional token, header, payload) without CRC.
     * {@code token < 0} means none.
     */
    public static byte[] content(int protocolByte, int token, Packet p) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(16 + p.payloadLength());
        out.write(protocolByte);
        if (token >= 0) {
            out.write(token);
        }
        if (p.dialect() == Dialect.TINYOS1) {
            out.write(p.dest() & 0xFF);
            out.write(p.dest() >>> 8);
            out.write(p.am());
            out.write(p.group());
            out.write(p.payloadLength());
        } else {
            out.write(0x00);
            out.write(p.dest() >>> 8);
            out.write(p.dest() & 0xFF);
            out.write(p.src() >>> 8);
            out.write(p.src() & 0xFF);
            out.write(p.payloadLength());
            out.write(p.group());
            out.write(p.am());
        }
        out.writeBytes(p.payload());
        return out.toByteArray();
    }

    /**
     * Appends the CRC, escapes and adds both flags. {@code extraEscape} names further byte values
     * to escape (the spec allows escaping any byte; 0x7E and 0x7D always are). 0x5E is never
     * escaped: its escaped form would put a literal flag on the wire.
     */
    public static byte[] frame(byte[] content, IntPredicate extraEscape) {
        int crc = Crc16.of(content);
        ByteArrayOutputStream out = new ByteArrayOutputStream(content.length * 2 + 6);
        out.write(FrameDecoder.FLAG);
        for (byte b : content) {
            put(out, b & 0xFF, extraEscape);
        }
        put(out, crc & 0xFF, extraEscape);
        put(out, crc >>> 8, extraEscape);
        out.write(FrameDecoder.FLAG);
        return out.toByteArray();
    }

    private static void put(ByteArrayOutputStream out, int b, IntPredicate extraEscape) {
        if (b == FrameDecoder.FLAG
                || b == FrameDecoder.ESCAPE
                || (b != (FrameDecoder.FLAG ^ 0x20) && extraEscape.test(b))) {
            out.write(FrameDecoder.ESCAPE);
            out.write(b ^ 0x20);
        } else {
            out.write(b);
        }
    }
}
