package org.netconsole.app.sf;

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
    private SfHandshake() {
    }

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
    public record Negotiated(SfVersion version, int subVersion, int peerPlatform) {
    }

    /** The two bytes this side opens with. */
    public static byte[] opening(SfVersion version) {
        return new byte[] {version.magic(),
                (byte) (version == SfVersion.V1 ? V1_PLATFORM_VERSION : INITIAL_VERSION)};
    }

    /** The 4-byte little-endian platform field. */
    public static byte[] platformBytes(int platform) {
        return new byte[] {(byte) platform, (byte) (platform >>> 8), (byte) (platform >>> 16), (byte) (platform >>> 24)};
    }

    /**
     * Server side of a port that serves {@code version}: writes first, then checks the client.
     *
     * @throws SfProtocolException WRONG_VERSION when the client speaks the other version, NOT_SF for
     *                             anything else, NO_HANDSHAKE when it closes or times out first
     */
    public static Negotiated serve(SfVersion version, int platform, InputStream in, OutputStream out)
            throws IOException {
        out.write(opening(version));
        out.flush();
        byte[] peer = readN(in, 2, "client");
        SfVersion spoken = SfVersion.ofMagic(peer[0]);
        if (spoken != version) {
            if (spoken != null) {
                throw new SfProtocolException(SfProtocolException.Kind.WRONG_VERSION,
                        "client speaks the " + spoken.label() + " SerialForwarder protocol on a "
                                + version.label() + " port", spoken);
            }
            throw notSf("client", peer);
        }
        return afterVersions(version, peer[1] & 0xFF, platform, in, out, "client");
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
        return afterVersions(version, peer[1] & 0xFF, platform, in, out, "server");
    }

    private static Negotiated afterVersions(SfVersion version, int peerSub, int platform, InputStream in,
                                            OutputStream out, String who) throws IOException {
        if (peerSub < INITIAL_VERSION) {
            throw new SfProtocolException(SfProtocolException.Kind.NOT_SF,
                    who + " sent " + version.label() + " SerialForwarder version byte 0x"
                            + Integer.toHexString(peerSub) + ", below the first version ' '");
        }
        int ours = version == SfVersion.V1 ? V1_PLATFORM_VERSION : INITIAL_VERSION;
        int agreed = Math.min(ours, peerSub);
        int peerPlatform = SfPlatform.UNKNOWN;
        if (version == SfVersion.V1 && agreed == V1_PLATFORM_VERSION) {
            out.write(platformBytes(platform));
            out.flush();
            byte[] p = readN(in, 4, who);
            peerPlatform = (p[0] & 0xFF) | (p[1] & 0xFF) << 8 | (p[2] & 0xFF) << 16 | (p[3] & 0xFF) << 24;
        }
        return new Negotiated(version, agreed, peerPlatform);
    }

    private static SfProtocolException notSf(String who, byte[] peer) {
        return new SfProtocolException(SfProtocolException.Kind.NOT_SF,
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
                    throw new SfProtocolException(SfProtocolException.Kind.NO_HANDSHAKE,
                            who + " closed the connection during the SerialForwarder handshake");
                }
                off += r;
            }
        } catch (SocketTimeoutException e) {
            throw new SfProtocolException(SfProtocolException.Kind.NO_HANDSHAKE,
                    who + " sent no SerialForwarder handshake in time");
        } catch (EOFException e) {
            throw new SfProtocolException(SfProtocolException.Kind.NO_HANDSHAKE,
                    who + " closed the connection during the SerialForwarder handshake");
        }
        return b;
    }
}
