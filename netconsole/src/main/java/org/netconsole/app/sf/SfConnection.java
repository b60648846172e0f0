package org.netconsole.app.sf;

import java.io.BufferedInputStream;
import java.io.BufferedOutputStream;
import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.time.Duration;
import java.util.Arrays;

/**
 * One SerialForwarder TCP connection after its handshake: packets are one length byte (1..255)
 * followed by that many bytes, nothing else (no framing, no CRC). One thread may read while
 * another writes; writes are serialised here.
 */
public final class SfConnection implements Closeable {
    /** Largest packet the one-byte length allows. */
    public static final int MAX_PACKET = 255;

    private final Socket socket;
    private final InputStream in;
    private final OutputStream out;
    private final SfHandshake.Negotiated negotiated;

    // Partial packet kept across read timeouts.
    private final byte[] pending = new byte[MAX_PACKET];
    private int want = -1;
    private int have;

    private SfConnection(Socket socket, InputStream in, OutputStream out, SfHandshake.Negotiated negotiated) {
        this.socket = socket;
        this.in = in;
        this.out = out;
        this.negotiated = negotiated;
    }

    /** Server side on an accepted socket; the socket is closed when the handshake fails. */
    public static SfConnection accept(Socket socket, SfVersion version, int platform, Duration timeout)
            throws IOException {
        return open(socket, timeout, (in, out) -> SfHandshake.serve(version, platform, in, out));
    }

    /** Client side on a connected socket; the version comes from the server's opening bytes. */
    public static SfConnection connect(Socket socket, int platform, Duration timeout) throws IOException {
        return open(socket, timeout, (in, out) -> SfHandshake.connect(platform, in, out));
    }

    private interface Shake {
        SfHandshake.Negotiated run(InputStream in, OutputStream out) throws IOException;
    }

    private static SfConnection open(Socket socket, Duration timeout, Shake shake) throws IOException {
        try {
            socket.setTcpNoDelay(true);
            socket.setKeepAlive(true);
            socket.setSoTimeout((int) Math.max(1, timeout.toMillis()));
            InputStream in = new BufferedInputStream(socket.getInputStream());
            OutputStream out = new BufferedOutputStream(socket.getOutputStream());
            SfHandshake.Negotiated n = shake.run(in, out);
            socket.setSoTimeout(0);
            return new SfConnection(socket, in, out, n);
        } catch (IOException | RuntimeException e) {
            socket.close();
            throw e;
        }
    }

    public SfHandshake.Negotiated negotiated() {
        return negotiated;
    }

    public SfVersion version() {
        return negotiated.version();
    }

    public Socket socket() {
        return socket;
    }

    /** Sets how long {@link #readPacket} may block before returning null; 0 = forever. */
    public void setReadTimeout(Duration timeout) throws IOException {
        socket.setSoTimeout((int) timeout.toMillis());
    }

    /**
     * The next packet, or null when the read timeout expired first (a partial packet is kept and
     * completed by the next call). A 1.x zero-length packet comes back empty (TinyOS 1.x accepts
     * it); TinyOS 2.x forbids it.
     *
     * @throws java.io.EOFException when the peer closed the connection
     */
    public byte[] readPacket() throws IOException {
        try {
            if (want < 0) {
                int b = in.read();
                if (b < 0) {
                    throw new java.io.EOFException("connection closed by the peer");
                }
                if (b == 0 && negotiated.version() == SfVersion.V2) {
                    throw new SfProtocolException(SfProtocolException.Kind.BAD_PACKET,
                            "peer sent a 0-byte packet, which the TinyOS 2.x SerialForwarder protocol forbids");
                }
                want = b;
                have = 0;
            }
            while (have < want) {
                int n = in.read(pending, have, want - have);
                if (n < 0) {
                    throw new java.io.EOFException("connection closed by the peer in the middle of a packet");
                }
                have += n;
            }
            byte[] p = Arrays.copyOf(pending, want);
            want = -1;
            return p;
        } catch (SocketTimeoutException e) {
            return null;
        }
    }

    /** Writes one packet; {@code flush} false lets a writer batch packets into one TCP segment. */
    public void writePacket(byte[] packet, boolean flush) throws IOException {
        if (packet.length == 0 || packet.length > MAX_PACKET) {
            throw new IOException("SerialForwarder packets are 1.." + MAX_PACKET + " bytes, not " + packet.length);
        }
        synchronized (out) {
            out.write(packet.length);
            out.write(packet);
            if (flush) {
                out.flush();
            }
        }
    }

    public void flush() throws IOException {
        synchronized (out) {
            out.flush();
        }
    }

    /** "127.0.0.1:40312", for messages. */
    public String peer() {
        return socket.getInetAddress().getHostAddress() + ":" + socket.getPort();
    }

    @Override
    public void close() {
        try {
            socket.close();
        } catch (IOException ignored) {
            // closing a socket that is already broken
        }
    }
}
