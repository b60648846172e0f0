package org.netconsole.app.sf;

import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

import java.util.Arrays;

/**
 * What a SerialForwarder packet holds: the serial frame's content after the protocol byte, without
 * CRC: for 1.x the TOS_Msg (addr LE, type, group, length, data), for 2.x the dispatch byte, the
 * serial AM header (dest BE, src BE, length, group, type) and the payload. Pure functions.
 */
public final class SfPackets {
    private SfPackets() {
    }

    /** The SF packet bytes of {@code p} in its own dialect. */
    public static byte[] toSf(Packet p) {
        byte[] content = FrameEncoder.content(p.dialect().packetNoAckByte(), -1, p);
        return Arrays.copyOfRange(content, 1, content.length);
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
                throw new IllegalArgumentException("TOS_Msg of " + sf.length + " bytes is shorter than its 5-byte header");
            }
            int length = sf[4] & 0xFF;
            if (length != sf.length - 5) {
                throw new IllegalArgumentException("TOS_Msg length field " + length + " does not match its "
                        + (sf.length - 5) + " data bytes");
            }
            return Packet.tinyos1(sf[2] & 0xFF, (sf[0] & 0xFF) | (sf[1] & 0xFF) << 8, sf[3] & 0xFF,
                    Arrays.copyOfRange(sf, 5, sf.length));
        }
        if (sf.length < 8) {
            throw new IllegalArgumentException("serial packet of " + sf.length + " bytes is shorter than its 8-byte header");
        }
        if (sf[0] != 0) {
            throw new IllegalArgumentException("dispatch byte 0x" + Integer.toHexString(sf[0] & 0xFF)
                    + " is not an AM packet (0x00)");
        }
        int length = sf[5] & 0xFF;
        if (length != sf.length - 8) {
            throw new IllegalArgumentException("serial AM length field " + length + " does not match its "
                    + (sf.length - 8) + " payload bytes");
        }
        return Packet.tinyos2(sf[7] & 0xFF, (sf[1] & 0xFF) << 8 | (sf[2] & 0xFF), (sf[3] & 0xFF) << 8 | (sf[4] & 0xFF),
                sf[6] & 0xFF, Arrays.copyOfRange(sf, 8, sf.length));
    }
}
