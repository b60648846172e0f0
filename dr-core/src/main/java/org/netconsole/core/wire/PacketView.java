package org.netconsole.core.wire;

import java.util.Arrays;

/**
 * A packet frame where its bytes lie, before any record is made ({@link FrameListener#onPacket}):
 * the unescaped frame content {@code bytes()[contentStart(), payloadEnd())} (protocol byte, token,
 * header, payload; no CRC), the header from {@link #headerStart()}, the payload from
 * {@link #payloadStart()}. The decoder reuses one view for every frame, so it is valid only during
 * the call; {@link #frame()} makes the records. Not thread-safe.
 */
public final class PacketView {
    private long offset;
    private long timeMicros;
    private Frame.Kind kind;
    private Dialect dialect;
    private int token;
    private byte[] bytes;
    private int contentStart;
    private int payloadStart;
    private int payloadEnd;
    private int am;
    private int dest;
    private int src;
    private int group;

    void set(
            long offset,
            long timeMicros,
            Frame.Kind kind,
            Dialect dialect,
            int token,
            byte[] bytes,
            int contentStart,
            int payloadStart,
            int payloadEnd,
            int am,
            int dest,
            int src,
            int group) {
        this.offset = offset;
        this.timeMicros = timeMicros;
        this.kind = kind;
        this.dialect = dialect;
        this.token = token;
        this.bytes = bytes;
        this.contentStart = contentStart;
        this.payloadStart = payloadStart;
        this.payloadEnd = payloadEnd;
        this.am = am;
        this.dest = dest;
        this.src = src;
        this.group = group;
    }

    /**
     * Points the view at a packet held as records: its frame content written into {@code scratch}
     * (at least {@link #MAX_CONTENT} bytes), as the wire carries it.
     */
    public PacketView of(long offset, long timeMicros, Frame.Kind kind, int token, Packet p, byte[] scratch) {
        int n = 0;
        boolean ack = kind == Frame.Kind.PACKET_ACK;
        Dialect d = p.dialect();
        scratch[n++] = (byte) (ack ? d.packetAckByte() : d.packetNoAckByte());
        if (ack) {
            scratch[n++] = (byte) token;
        }
        if (d == Dialect.TINYOS1) {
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
        int payload = n;
        for (int i = 0, len = p.payloadLength(); i < len; i++) {
            scratch[n++] = (byte) p.payloadByte(i);
        }
        set(
                offset,
                timeMicros,
                kind,
                d,
                ack ? token : -1,
                scratch,
                0,
                payload,
                n,
                p.am(),
                p.dest(),
                p.src(),
                p.group());
        return this;
    }

    /** The longest frame content: protocol byte, token, the 2.x header, a 255-byte payload. */
    public static final int MAX_CONTENT = 2 + 8 + 255;

    public long offset() {
        return offset;
    }

    public long timeMicros() {
        return timeMicros;
    }

    public Frame.Kind kind() {
        return kind;
    }

    public Dialect dialect() {
        return dialect;
    }

    /** The ack token of a PACKET_ACK frame, else -1. */
    public int token() {
        return token;
    }

    /** The array the bytes lie in (not a copy: read it during the call only, never change it). */
    public byte[] bytes() {
        return bytes;
    }

    public int contentStart() {
        return contentStart;
    }

    /** Where the dialect's header starts: after the protocol byte and the token. */
    public int headerStart() {
        return contentStart + (kind == Frame.Kind.PACKET_ACK ? 2 : 1);
    }

    public int payloadStart() {
        return payloadStart;
    }

    public int payloadEnd() {
        return payloadEnd;
    }

    public int payloadLength() {
        return payloadEnd - payloadStart;
    }

    public int am() {
        return am;
    }

    public int dest() {
        return dest;
    }

    /** The 2.x source address, or {@link Packet#NO_SRC}. */
    public int src() {
        return src;
    }

    public int group() {
        return group;
    }

    public Packet packet() {
        return new Packet(dialect, am, dest, src, group, Arrays.copyOfRange(bytes, payloadStart, payloadEnd));
    }

    public Frame frame() {
        return new Frame(offset, timeMicros, kind, dialect, token, packet());
    }
}
