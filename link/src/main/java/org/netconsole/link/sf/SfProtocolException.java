package org.netconsole.link.sf;

import java.io.IOException;

/** The peer broke the SerialForwarder protocol; the message is one line for the operator. */
public class SfProtocolException extends IOException {

    /** What went wrong, so callers can react (a wrong-version client is refused, not retried). */
    public enum Kind {
        /** The peer speaks the other SerialForwarder version. */
        WRONG_VERSION,
        /** The peer's bytes are not a SerialForwarder handshake at all. */
        NOT_SF,
        /** The peer closed the connection or went silent during the handshake. */
        NO_HANDSHAKE,
        /** A packet with an impossible length. */
        BAD_PACKET
    }

    private final Kind kind;
    private final SfVersion peerVersion;

    public SfProtocolException(Kind kind, String message) {
        this(kind, message, null);
    }

    public SfProtocolException(Kind kind, String message, SfVersion peerVersion) {
        super(message);
        this.kind = kind;
        this.peerVersion = peerVersion;
    }

    public Kind kind() {
        return kind;
    }

    /** For {@link Kind#WRONG_VERSION}: the version the peer spoke; else null. */
    public SfVersion peerVersion() {
        return peerVersion;
    }
}
