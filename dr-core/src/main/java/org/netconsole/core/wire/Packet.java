package org.netconsole.core.wire;

import java.util.Arrays;
import java.util.HexFormat;

/**
 * One AM packet as either dialect carries it. {@code src} is {@link #NO_SRC} for TinyOS 1.x,
 * whose header has no source address.
 *
 * <p>The canonical constructor takes the payload array as it is, without a copy (the frame
 * decoder makes hundreds of thousands of packets a second from arrays no one else holds): a caller
 * must not change the array afterwards. {@link #tinyos1} and {@link #tinyos2} copy theirs, and
 * {@link #payload()} hands out a copy, so the record is immutable to everyone else.
 */
public record Packet(Dialect dialect, int am, int dest, int src, int group, byte[] payload) {
    public static final int NO_SRC = -1;

    public Packet {
        if (dialect == null) {
            throw new IllegalArgumentException("dialect is required");
        }
        checkRange("am", am, 0xFF);
        checkRange("dest", dest, 0xFFFF);
        checkRange("group", group, 0xFF);
        if (dialect == Dialect.TINYOS1 ? src != NO_SRC : (src < 0 || src > 0xFFFF)) {
            throw new IllegalArgumentException("src " + src + " does not fit " + dialect.id());
        }
        int max = dialect == Dialect.TINYOS1 ? Dialect.TINYOS1_MAX_PAYLOAD : 0xFF;
        if (payload.length > max) {
            throw new IllegalArgumentException("payload of " + payload.length + " bytes exceeds " + max);
        }
    }

    public static Packet tinyos1(int am, int dest, int group, byte[] payload) {
        return new Packet(Dialect.TINYOS1, am, dest, NO_SRC, group, payload.clone());
    }

    public static Packet tinyos2(int am, int dest, int src, int group, byte[] payload) {
        return new Packet(Dialect.TINYOS2, am, dest, src, group, payload.clone());
    }

    private static void checkRange(String name, int v, int max) {
        if (v < 0 || v > max) {
            throw new IllegalArgumentException(name + " " + v + " is outside 0.." + max);
        }
    }

    @Override
    public byte[] payload() {
        return payload.clone();
    }

    /** Reads a packet's AM type and payload; see {@link #readPayload}. */
    @FunctionalInterface
    public interface PayloadReader<T> {
        T read(int am, byte[] payload);
    }

    /**
     * Applies {@code reader} to the AM type and the payload itself, not a copy (the message
     * decoder's read): the reader must neither keep nor change the array.
     */
    public <T> T readPayload(PayloadReader<T> reader) {
        return reader.read(am, payload);
    }

    public int payloadLength() {
        return payload.length;
    }

    /** Payload byte {@code i} as 0..255, without copying the payload. */
    public int payloadByte(int i) {
        return payload[i] & 0xFF;
    }

    public boolean hasSrc() {
        return src != NO_SRC;
    }

    public String payloadHex() {
        return HexFormat.of().formatHex(payload);
    }

    /** The same packet carried by the other dialect (src becomes 0x0000 or is dropped). */
    public Packet inDialect(Dialect target, int srcIfNone) {
        if (target == dialect) {
            return this;
        }
        return target == Dialect.TINYOS1
                ? new Packet(target, am, dest, NO_SRC, group, payload)
                : new Packet(target, am, dest, srcIfNone, group, payload);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Packet p
                && p.dialect == dialect
                && p.am == am
                && p.dest == dest
                && p.src == src
                && p.group == group
                && Arrays.equals(p.payload, payload);
    }

    @Override
    public int hashCode() {
        return ((((dialect.hashCode() * 31 + am) * 31 + dest) * 31 + src) * 31 + group) * 31 + Arrays.hashCode(payload);
    }

    @Override
    public String toString() {
        return "Packet[" + dialect.id() + " am=0x" + Integer.toHexString(am) + " dest=0x" + Integer.toHexString(dest)
                + (hasSrc() ? " src=0x" + Integer.toHexString(src) : "") + " group=0x" + Integer.toHexString(group)
                + " payload=" + payloadHex() + "]";
    }
}
