package org.netconsole.core.wire;

import java.util.Arrays;
import java.util.HexFormat;

/**
 * A frame with a good CRC that is not a packet or ack of PROTOCOL.md: an unknown protocol byte, a
 * header that does not fit its length, a TOS_Msg longer than 29 data bytes, a TinyOS 2.x dispatch
 * byte other than AM. A SerialForwarder forwards such frames all the same, so the gateway does, and
 * {@code decode} reports them with their bytes.
 *
 * @param offset     byte offset of the frame's opening flag in the stream
 * @param timeMicros time of the bytes that closed the frame
 * @param content    the unescaped bytes between the flags without the CRC, protocol byte first
 * @param reason     why it is not a packet, one line
 */
public record RawFrame(long offset, long timeMicros, byte[] content, String reason) {

    public RawFrame {
        if (content.length == 0) {
            throw new IllegalArgumentException("a frame has at least its protocol byte");
        }
        content = content.clone();
    }

    @Override
    public byte[] content() {
        return content.clone();
    }

    public int protocol() {
        return content[0] & 0xFF;
    }

    /** The dialect its protocol byte names, or null for an unknown protocol byte. */
    public Dialect dialect() {
        for (Dialect d : Dialect.values()) {
            int p = protocol();
            if (p == d.packetNoAckByte() || p == d.packetAckByte() || p == d.ackByte()) {
                return d;
            }
        }
        return null;
    }

    /** A packet or packet-with-ack frame of either dialect: one a SerialForwarder forwards. */
    public boolean isPacketFrame() {
        Dialect d = dialect();
        return d != null && protocol() != d.ackByte();
    }

    /** Whether the sender asked for a link-level ack (0x41 / 0x44 with its token). */
    public boolean wantsAck() {
        Dialect d = dialect();
        return d != null && protocol() == d.packetAckByte() && content.length >= 2;
    }

    /** The ack token of a packet-with-ack frame, else -1. */
    public int token() {
        return wantsAck() ? content[1] & 0xFF : -1;
    }

    /**
     * What follows the protocol byte (and the token of a packet-with-ack frame): the bytes TinyOS's
     * Packetizer hands up and a SerialForwarder sends.
     */
    public byte[] data() {
        return Arrays.copyOfRange(content, wantsAck() ? 2 : 1, content.length);
    }

    public String contentHex() {
        return HexFormat.of().formatHex(content);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof RawFrame r
                && r.offset == offset
                && r.timeMicros == timeMicros
                && Arrays.equals(r.content, content)
                && r.reason.equals(reason);
    }

    @Override
    public int hashCode() {
        return Long.hashCode(offset) * 31 + Arrays.hashCode(content);
    }

    @Override
    public String toString() {
        return "RawFrame[offset=" + offset + " content=" + contentHex() + " (" + reason + ")]";
    }
}
