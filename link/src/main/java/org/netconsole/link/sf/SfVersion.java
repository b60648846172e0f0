package org.netconsole.link.sf;

import org.netconsole.core.wire.Dialect;

/**
 * The two TinyOS SerialForwarder protocols. They are deliberately incompatible (TinyOS 2.x
 * net.tinyos.packet.SFProtocol says so), and each carries the packets of one serial dialect.
 */
public enum SfVersion {
    /** TinyOS 1.x: "T" + version, platform exchange with version '!', TOS_Msg packets. */
    V1('T', 9001, Dialect.TINYOS1, "TinyOS 1.x"),
    /** TinyOS 2.x: "U" + version ' ', no platform exchange, dispatch byte + serial AM packets. */
    V2('U', 9002, Dialect.TINYOS2, "TinyOS 2.x");

    private final byte magic;
    private final int defaultPort;
    private final Dialect dialect;
    private final String label;

    SfVersion(char magic, int defaultPort, Dialect dialect, String label) {
        this.magic = (byte) magic;
        this.defaultPort = defaultPort;
        this.dialect = dialect;
        this.label = label;
    }

    /** First handshake byte: 'T' (1.x) or 'U' (2.x). */
    public byte magic() {
        return magic;
    }

    /** Port the TinyOS SerialForwarder of this version listens on by default. */
    public int defaultPort() {
        return defaultPort;
    }

    /** The serial dialect whose packets this version carries. */
    public Dialect dialect() {
        return dialect;
    }

    /** "TinyOS 1.x" or "TinyOS 2.x", for messages. */
    public String label() {
        return label;
    }

    /** The version whose handshake starts with {@code b}, or null. */
    public static SfVersion ofMagic(int b) {
        for (SfVersion v : values()) {
            if (v.magic == (byte) b) {
                return v;
            }
        }
        return null;
    }
}
