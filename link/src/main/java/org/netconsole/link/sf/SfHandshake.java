package org.netconsole.link.sf;

import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.SocketTimeoutException;

/**
 * The SerialForwarder connection handshake, both versions, both sides, as TinyOS's
 * net.tinyos.packet.SFProtocol does it: each side writes its magic byte and version, reads the
 * peer's, and the lower version wins. TinyOS 1.x ('T'): with version '!' each side then writes its
 * platform id as 4 bytes little-endian and reads the peer's; with ' ' nothing follows. TinyOS 2.x
 * ('U'): the only version is ' ', nothing follows.
 *
 * <p>Every TinyOS peer (Java and C) writes its two bytes first, without waiting; a client therefore
 * learns the server's version from the first two bytes and answers in kind.
 */
public final class SfHandshake {
    private SfHandshake() {}

    /** The 1.x version with the platform exchange; what TinyOS 1.x sends and what we send. */
    public static final int V1_PLATFORM_VERSION = '!';
    /** The first version of either protocol: no connection-time data. */
    public static final int INITIAL_VERSION = ' ';

    /**
     * What the two sides agreed.
     *
     * @param version       the protocol
     * @param subVersion    the negotiated version byte (' ' or '!')
     * @param peerPlatform  the platform the peer announced (1.x '!' only), else {@link SfPlatform#UNKNOWN}
     */
    public record Negotiated(SfVersion version, int subVersion, int peerPlatform) {}

    /** The two bytes this side opens with. */
    public static byte[] opening(SfVersion version) {
        return new byte[] {version.magic(), (byte) (version == SfVersion.V1 ? V1_PLATFORM_VERSION : INITIAL_VERSION)};
    }

    /** The 4-byte little-endian platform field. */
    public static byte[] platformBytes(int platform) {
        return new byte[] {(byte) platform, (byte) (platform >>> 8), (byte) (platform >>> 16), (byte) (platform >>> 24)
        };
    }

    /**
     * Server side of a port that serves {@code version}: writes first, then checks the client.
     *
     * @throws SfProtocolException WRONG_VERSION when the client speaks the other version, NOT_SF for
     *                             anything else, NO_HANDSHAKE when it closes or times out first
     */
    public static Negotiated serve(SfVersion version, int platform, InputStream in, OutputStream out)
            throws IOException {
        ServerSide shake = new ServerSide(version, platform);
        out.write(shake.opening());
        out.flush();
        while (shake.negotiated() == null) {
            byte[] reply = shake.take(readN(in, shake.need(), "client"));
            if (reply.length > 0) {
                out.write(reply);
                out.flush();
            }
        }
        return shake.negotiated();
    }

    /**
     * The server side as a state machine, so one thread can serve many handshakes at once (a
     * client that sends nothing, or a byte now and then, holds no thread): write {@link #opening},
     * then read {@link #need} bytes and hand them to {@link #take}, writing what it returns, until
     * {@link #negotiated} is set. Not thread-safe.
     */
    public static final class ServerSide {
        private final SfVersion version;
        private final int platform;
        private boolean versionsRead;
        private Negotiated negotiated;
        private int agreed;

        public ServerSide(SfVersion version, int platform) {
            this.version = version;
            this.platform = platform;
        }

        public byte[] opening() {
            return SfHandshake.opening(version);
        }

        /** How many bytes the next {@link #take} wants; 0 when done. */
        public int need() {
            return negotiated != null ? 0 : versionsRead ? 4 : 2;
        }

        /** Takes exactly {@link #need} bytes from the client; returns what to send back (maybe nothing). */
        public byte[] take(byte[] got) throws SfProtocolException {
            if (got.length != need()) {
                throw new IllegalArgumentException("expected " + need() + " bytes, got " + got.length);
            }
            if (!versionsRead) {
                SfVersion spoken = SfVersion.ofMagic(got[0]);
                if (spoken != version) {
                    if (spoken != null) {
                        throw new SfProtocolException(
                                SfProtocolException.Kind.WRONG_VERSION,
                                "client speaks the " + spoken.label() + " SerialForwarder protocol on a "
                                        + version.label() + " port",
                                spoken);
                    }
                    throw notSf("client", got);
                }
                versionsRead = true;
                agreed = agree(version, got[1] & 0xFF, "client");
                if (version == SfVersion.V1 && agreed == V1_PLATFORM_VERSION) {
                    return platformBytes(platform);
                }
                negotiated = new Negotiated(version, agreed, SfPlatform.UNKNOWN);
                return new byte[0];
            }
            negotiated = new Negotiated(version, agreed, littleEndian(got));
            return new byte[0];
        }

        /** What was agreed, or null while the handshake goes on. */
        public Negotiated negotiated() {
            return negotiated;
        }
    }

    /**
     * Client side: reads the server's opening to learn its version, answers with ours, then does
     * the platform exchange where the version has one.
     */
    public static Negotiated connect(int platform, InputStream in, OutputStream out) throws IOException {
        byte[] peer = readN(in, 2, "server");
        SfVersion version = SfVersion.ofMagic(peer[0]);
        if (version == null) {
            throw notSf("server", peer);
        }
        out.write(opening(version));
        out.flush();
        int agreed = agree(version, peer[1] & 0xFF, "server");
        int peerPlatform = SfPlatform.UNKNOWN;
        if (version == SfVersion.V1 && agreed == V1_PLATFORM_VERSION) {
            out.write(platformBytes(platform));
            out.flush();
            peerPlatform = littleEndian(readN(in, 4, "server"));
        }
        return new Negotiated(version, agreed, peerPlatform);
    }

    // The lower version wins; below the first version is not a SerialForwarder.
    private static int agree(SfVersion version, int peerSub, String who) throws SfProtocolException {
        if (peerSub < INITIAL_VERSION) {
            throw new SfProtocolException(
                    SfProtocolException.Kind.NOT_SF,
                    who + " sent " + version.label() + " SerialForwarder version byte 0x" + Integer.toHexString(peerSub)
                            + ", below the first version ' '");
        }
        return Math.min(version == SfVersion.V1 ? V1_PLATFORM_VERSION : INITIAL_VERSION, peerSub);
    }

    private static int littleEndian(byte[] p) {
        return (p[0] & 0xFF) | (p[1] & 0xFF) << 8 | (p[2] & 0xFF) << 16 | (p[3] & 0xFF) << 24;
    }

    private static SfProtocolException notSf(String who, byte[] peer) {
        return new SfProtocolException(
                SfProtocolException.Kind.NOT_SF,
                who + " is not speaking a SerialForwarder protocol (first bytes 0x"
                        + String.format("%02X 0x%02X", peer[0] & 0xFF, peer[1] & 0xFF) + ", expected 'T' or 'U')");
    }

    private static byte[] readN(InputStream in, int n, String who) throws IOException {
        byte[] b = new byte[n];
        int off = 0;
        try {
            while (off < n) {
                int r = in.read(b, off, n - off);
                if (r < 0) {
                    throw new SfProtocolException(
                            SfProtocolException.Kind.NO_HANDSHAKE,
                            who + " closed the connection during the SerialForwarder handshake");
                }
                off += r;
            }
        } catch (SocketTimeoutException e) {
            throw new SfProtocolException(
                    SfProtocolException.Kind.NO_HANDSHAKE, who + " sent no SerialForwarder handshake in time");
        } catch (EOFException e) {
            throw new SfProtocolException(
                    SfProtocolException.Kind.NO_HANDSHAKE,
                    who + " closed the connection during the SerialForwarder handshake");
        }
        return b;
    }
}
