package org.netconsole.link.sf;

/**
 * TinyOS 1.x platform ids exchanged by the '!' SerialForwarder handshake
 * (net.tinyos.packet.Platform: "avrmote,1" for mica/mica2/mica2dot, "telos,2", micaz 3).
 * The id names the TOS_Msg layout on the wire: only mica2 (1) has the addr/type/group/length header of
 * PROTOCOL.md; micaz (3) and telos (2) put a CC2420 header (length, fcf, dsn, destpan) first
 * (tos/platform/micaz/AM.h).
 */
public final class SfPlatform {
    private SfPlatform() {}

    /** "Not specified"; TinyOS refuses to connect when both sides say so. */
    public static final int UNKNOWN = 0;
    /** mica, mica2, mica2dot: the MICA2 RelayMote's TOS_Msg layout. */
    public static final int MICA2 = 1;

    public static final int TELOS = 2;
    public static final int MICAZ = 3;

    public static String name(int id) {
        return switch (id) {
            case UNKNOWN -> "unknown";
            case MICA2 -> "mica2/avrmote";
            case TELOS -> "telos";
            case MICAZ -> "micaz";
            default -> "platform " + id;
        };
    }

    /** Whether TOS_Msg packets of this platform have the addr/type/group/length header we read. */
    public static boolean hasMica2Layout(int id) {
        return id == MICA2;
    }
}
