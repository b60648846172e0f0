package org.netconsole.core.wire;

/**
 * The two TinyOS serial framings that share one stream (PROTOCOL.md section 2).
 * The protocol byte of each frame says which one it is.
 */
public enum Dialect {
    /** TinyOS 1.x: TOS_Msg header (addr LE, type, group, length), what the MICA2 RelayMote sends. */
    TINYOS1("tinyos1", 0x42, 0x41, 0x40),
    /** TinyOS 2.x: dispatch 0x00 then the serial AM header (dest BE, src BE, length, group, type). */
    TINYOS2("tinyos2", 0x45, 0x44, 0x43);

    /** Largest payload a TinyOS 1.x TOS_Msg carries. */
    public static final int TINYOS1_MAX_PAYLOAD = 29;
    /** TinyOS 1.x default AM group. */
    public static final int DEFAULT_GROUP = 0x7D;

    private final String id;
    private final int packetNoAck;
    private final int packetAck;
    private final int ack;

    Dialect(String id, int packetNoAck, int packetAck, int ack) {
        this.id = id;
        this.packetNoAck = packetNoAck;
        this.packetAck = packetAck;
        this.ack = ack;
    }

    /** The name used in JSON and on the command line: "tinyos1" or "tinyos2". */
    public String id() {
        return id;
    }

    public int packetNoAckByte() {
        return packetNoAck;
    }

    public int packetAckByte() {
        return packetAck;
    }

    public int ackByte() {
        return ack;
    }

    /** Bytes of header between the protocol (and token) byte and the payload. */
    public int headerLength() {
        return this == TINYOS1 ? 5 : 8;
    }

    public static Dialect fromId(String id) {
        for (Dialect d : values()) {
            if (d.id.equalsIgnoreCase(id)) {
                return d;
            }
        }
        throw new IllegalArgumentException("unknown dialect '" + id + "' (expected tinyos1 or tinyos2)");
    }
}
