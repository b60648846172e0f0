package org.netconsole.link.sf;

import java.util.Arrays;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.RawFrame;

/**
 * What a SerialForwarder packet holds: the serial frame's content after the protocol byte, without
 * CRC: for 1.x the TOS_Msg (addr LE, type, group, length, data), for 2.x the dispatch byte, the
 * serial AM header (dest BE, src BE, length, group, type) and the payload. Pure functions.
 */
public final class SfPackets {
    private SfPackets() {}

    /** The SF packet bytes of {@code p} in its own dialect. */
    public static byte[] toSf(Packet p) {
        byte[] content = FrameEncoder.content(p.dialect().packetNoAckByte(), -1, p);
        return Arrays.copyOfRange(content, 1, content.length);
    }

    /**
     * What a client of version {@code v} gets for a packet from the serial link: its own bytes in
     * its own dialect, else its form in {@code v}'s (a 1.x packet gets src 0x0000, the RelayMote),
     * or null when {@code v}'s dialect cannot carry it (a 2.x payload over the 29 bytes of a TOS_Msg).
     */
    public static byte[] forVersion(Packet p, SfVersion v) {
        try {
            return toSf(p.inDialect(v.dialect(), 0));
        } catch (IllegalArgumentException e) {
            return null;
        }
    }

    /**
     * What a client of version {@code v} gets for a good-CRC frame that is not a packet of
     * PROTOCOL.md, as a SerialForwarder forwards it: in its own dialect the bytes as they came;
     * a 1.x TOS_Msg longer than 29 data bytes (its length field consistent) also in 2.x form; null
     * for anything else (no other dialect's form, or no bytes to send).
     */
    public static byte[] forVersion(RawFrame f, SfVersion v) {
        if (!f.isPacketFrame()) {
            return null;
        }
        byte[] data = f.data();
        if (data.length == 0 || data.length > SfConnection.MAX_PACKET) {
            return null;
        }
        if (f.dialect() == v.dialect()) {
            return data;
        }
        boolean tosMsg = f.dialect() == Dialect.TINYOS1 && data.length >= 5 && (data[4] & 0xFF) == data.length - 5;
        if (!tosMsg || data.length - 5 + 8 > SfConnection.MAX_PACKET) {
            return null;
        }
        byte[] v2 = new byte[data.length + 3];
        // dispatch 0 (AM), dest BE, src 0x0000 (the RelayMote), length, group, type, payload
        v2[1] = data[1];
        v2[2] = data[0];
        v2[5] = data[4];
        v2[6] = data[3];
        v2[7] = data[2];
        System.arraycopy(data, 5, v2, 8, data.length - 5);
        return v2;
    }

    /**
     * The HDLC frame a serial line would have carried for this SF packet (protocol byte "packet, no
     * ack" of the version's dialect, CRC, escapes, flags). The bytes are not checked: the frame
     * decoder downstream validates and counts them as it does for serial data.
     */
    public static byte[] toFrame(SfVersion version, byte[] sf) {
        byte[] content = new byte[sf.length + 1];
        content[0] = (byte) version.dialect().packetNoAckByte();
        System.arraycopy(sf, 0, content, 1, sf.length);
        return FrameEncoder.frame(content, b -> false);
    }

    /**
     * Parses an SF packet into a packet of the version's dialect.
     *
     * @throws IllegalArgumentException with a one-line reason when the bytes are not a packet
     */
    public static Packet parse(SfVersion version, byte[] sf) {
        if (version == SfVersion.V1) {
            if (sf.length < 5) {
                throw new IllegalArgumentException(
                        "TOS_Msg of " + sf.length + " bytes is shorter than its 5-byte header");
            }
            int length = sf[4] & 0xFF;
            if (length != sf.length - 5) {
                throw new IllegalArgumentException(
                        "TOS_Msg length field " + length + " does not match its " + (sf.length - 5) + " data bytes");
            }
            return Packet.tinyos1(
                    sf[2] & 0xFF,
                    (sf[0] & 0xFF) | (sf[1] & 0xFF) << 8,
                    sf[3] & 0xFF,
                    Arrays.copyOfRange(sf, 5, sf.length));
        }
        if (sf.length < 8) {
            throw new IllegalArgumentException(
                    "serial packet of " + sf.length + " bytes is shorter than its 8-byte header");
        }
        if (sf[0] != 0) {
            throw new IllegalArgumentException(
                    "dispatch byte 0x" + Integer.toHexString(sf[0] & 0xFF) + " is not an AM packet (0x00)");
        }
        int length = sf[5] & 0xFF;
        if (length != sf.length - 8) {
            throw new IllegalArgumentException(
                    "serial AM length field " + length + " does not match its " + (sf.length - 8) + " payload bytes");
        }
        return Packet.tinyos2(
                sf[7] & 0xFF,
                (sf[1] & 0xFF) << 8 | (sf[2] & 0xFF),
                (sf[3] & 0xFF) << 8 | (sf[4] & 0xFF),
                sf[6] & 0xFF,
                Arrays.copyOfRange(sf, 8, sf.length));
    }
}
