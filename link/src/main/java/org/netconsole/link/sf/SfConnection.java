package org.netconsole.link.sf;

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
    private byte[] scratch; // discard()'s, not to be mixed with readPacket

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
            // One deadline for the whole handshake: a peer sending a byte now and then does not stretch it.
            Deadline deadline = new Deadline(socket, System.nanoTime() + timeout.toNanos());
            InputStream in = new BufferedInputStream(deadline);
            OutputStream out = new BufferedOutputStream(socket.getOutputStream());
            SfHandshake.Negotiated n = shake.run(in, out);
            deadline.clear();
            socket.setSoTimeout(0);
            return new SfConnection(socket, in, out, n);
        } catch (IOException | RuntimeException e) {
            socket.close();
            throw e;
        }
    }

    /**
     * A connection whose handshake was done elsewhere (the gateway's handshake thread), on a
     * socket that has nothing of the peer's unread beyond it.
     */
    public static SfConnection established(Socket socket, SfHandshake.Negotiated negotiated) throws IOException {
        try {
            socket.setTcpNoDelay(true);
            socket.setKeepAlive(true);
            socket.setSoTimeout(0);
            return new SfConnection(
                    socket,
                    new BufferedInputStream(socket.getInputStream()),
                    new BufferedOutputStream(socket.getOutputStream()),
                    negotiated);
        } catch (IOException | RuntimeException e) {
            socket.close();
            throw e;
        }
    }

    /** The socket's input with a deadline: each read may wait only for what is left of it. */
    private static final class Deadline extends java.io.FilterInputStream {
        private final Socket socket;
        private long deadlineNanos;
        private boolean active = true;

        Deadline(Socket socket, long deadlineNanos) throws IOException {
            super(socket.getInputStream());
            this.socket = socket;
            this.deadlineNanos = deadlineNanos;
        }

        void clear() {
            active = false;
        }

        private void arm() throws IOException {
            if (!active) {
                return;
            }
            long left = (deadlineNanos - System.nanoTime()) / 1_000_000;
            if (left <= 0) {
                throw new SocketTimeoutException("handshake deadline passed");
            }
            socket.setSoTimeout((int) Math.min(Integer.MAX_VALUE, left));
        }

        @Override
        public int read() throws IOException {
            arm();
            return super.read();
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            arm();
            return super.read(b, off, len);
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
                    throw new SfProtocolException(
                            SfProtocolException.Kind.BAD_PACKET,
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

    /**
     * Reads what has arrived (one read, blocking until something does) and throws it away, packet
     * by packet without keeping any: for a peer whose packets are not wanted. Returns how many
     * packets it completed (a partial one is finished by a later call).
     *
     * @throws java.io.EOFException when the peer closed the connection
     */
    public int discard() throws IOException {
        if (scratch == null) {
            scratch = new byte[8192];
        }
        int n = in.read(scratch, 0, scratch.length);
        if (n < 0) {
            throw new java.io.EOFException("connection closed by the peer");
        }
        int done = 0;
        for (int i = 0; i < n; ) {
            if (want < 0) {
                want = scratch[i++] & 0xFF;
                have = 0;
            }
            int take = Math.min(want - have, n - i);
            have += take;
            i += take;
            if (have == want) {
                want = -1;
                done++;
            }
        }
        return done;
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
