package org.netconsole.app.gateway;

import java.io.IOException;
import java.net.BindException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.NetworkInterface;
import java.net.SocketException;
import java.nio.ByteBuffer;
import java.nio.channels.ClosedSelectorException;
import java.nio.channels.SelectionKey;
import java.nio.channels.Selector;
import java.nio.channels.ServerSocketChannel;
import java.nio.channels.SocketChannel;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import org.netconsole.link.sf.SfHandshake;
import org.netconsole.link.sf.SfProtocolException;
import org.netconsole.link.sf.SfVersion;

/**
 * The gateway's listening ports and every handshake in progress, on one thread ("gw-accept"): a
 * selector accepts on both ports and runs each client's SerialForwarder handshake
 * ({@link SfHandshake.ServerSide}) to one deadline counted from accept, so silent or dribbling
 * clients hold no thread. Connections are counted at accept against the client limit (handshakes in
 * progress included); a connection over it is closed at once. A finished handshake hands the
 * socket, in blocking mode, to {@link Listener#onClient}.
 */
final class Handshakes implements Runnable {
    private static final int BACKLOG = 50;

    /** What the handshake thread tells the gateway; called on that thread. */
    interface Listener {
        void onClient(SfVersion version, SocketChannel channel, SfHandshake.Negotiated negotiated, String peer);

        /** A connection turned away: why (one line), and a hint naming the right port or "". */
        void onRefused(String peer, String why, SfProtocolException cause);
    }

    /** One connection in its handshake. */
    private static final class Pending {
        final SfVersion version;
        final SfHandshake.ServerSide shake;
        final long deadlineNanos;
        final String peer;
        ByteBuffer in;
        ByteBuffer out;

        Pending(SfVersion version, SfHandshake.ServerSide shake, long deadlineNanos, String peer) {
            this.version = version;
            this.shake = shake;
            this.deadlineNanos = deadlineNanos;
            this.peer = peer;
            this.in = ByteBuffer.allocate(shake.need());
        }
    }

    private final GatewayConfig config;
    private final AtomicInteger connections;
    private final Listener listener;
    private final Map<SfVersion, ServerSocketChannel> servers = new EnumMap<>(SfVersion.class);
    private final Selector selector;
    private final List<SelectionKey> done = new ArrayList<>();
    private volatile boolean closed;

    /**
     * Binds the configured ports; on failure nothing stays bound.
     *
     * @param connections clients connected or in their handshake; this class counts accepts and
     *                    failed handshakes, the gateway counts ended sessions
     */
    Handshakes(GatewayConfig config, AtomicInteger connections, Listener listener) throws IOException {
        this.config = config;
        this.connections = connections;
        this.listener = listener;
        this.selector = Selector.open();
        try {
            for (SfVersion v : SfVersion.values()) {
                int port = config.port(v);
                if (port != GatewayConfig.OFF) {
                    servers.put(v, bind(v, port));
                }
            }
        } catch (IOException e) {
            close();
            throw e;
        }
    }

    private ServerSocketChannel bind(SfVersion v, int port) throws IOException {
        ServerSocketChannel ss = ServerSocketChannel.open();
        InetAddress address = config.bind();
        String where = address.getHostAddress() + ":" + port;
        try {
            ss.bind(new InetSocketAddress(address, port), BACKLOG);
            ss.configureBlocking(false);
            ss.register(selector, SelectionKey.OP_ACCEPT, v);
            return ss;
        } catch (BindException e) {
            ss.close();
            if (!isLocal(address)) {
                throw new Gateway.BindFailure(
                        v,
                        port,
                        "cannot listen on " + where + ": " + address.getHostAddress()
                                + " is not an address of this machine (" + localAddresses() + ")");
            }
            throw new Gateway.BindFailure(
                    v,
                    port,
                    v.label() + " SerialForwarder port " + where + " is taken"
                            + " (another SerialForwarder or gateway running?)");
        } catch (IOException e) {
            ss.close();
            throw new Gateway.BindFailure(v, port, "cannot listen on " + where + ": " + e.getMessage());
        }
    }

    private static boolean isLocal(InetAddress a) {
        try {
            return a.isAnyLocalAddress() || a.isLoopbackAddress() || NetworkInterface.getByInetAddress(a) != null;
        } catch (SocketException e) {
            return true; // cannot tell: say what bind said
        }
    }

    private static String localAddresses() {
        List<String> all = new ArrayList<>();
        try {
            for (NetworkInterface ni : java.util.Collections.list(NetworkInterface.getNetworkInterfaces())) {
                for (InetAddress a : java.util.Collections.list(ni.getInetAddresses())) {
                    all.add(a.getHostAddress().replaceAll("%.*", ""));
                }
            }
        } catch (SocketException e) {
            return "its addresses could not be listed";
        }
        return "its addresses: " + String.join(", ", all) + "; 0.0.0.0 listens on all";
    }

    /** The port bound for {@code v}, or -1 when not served. */
    int port(SfVersion v) {
        ServerSocketChannel ss = servers.get(v);
        if (ss == null) {
            return -1;
        }
        try {
            return ((InetSocketAddress) ss.getLocalAddress()).getPort();
        } catch (IOException e) {
            return -1;
        }
    }

    @Override
    public void run() {
        try {
            while (!closed) {
                selector.select(this::onReady, nextTimeoutMillis());
                if (!done.isEmpty()) {
                    handOver();
                }
                expire();
            }
        } catch (IOException | ClosedSelectorException e) {
            // closed
        } finally {
            for (SelectionKey k : keysOrNone()) {
                if (k.attachment() instanceof Pending) {
                    dropQuietly(k);
                }
            }
        }
    }

    private List<SelectionKey> keysOrNone() {
        try {
            return new ArrayList<>(selector.keys());
        } catch (ClosedSelectorException e) {
            return List.of();
        }
    }

    private long nextTimeoutMillis() {
        long next = Long.MAX_VALUE;
        for (SelectionKey k : selector.keys()) {
            if (k.attachment() instanceof Pending p) {
                next = Math.min(next, p.deadlineNanos);
            }
        }
        if (next == Long.MAX_VALUE) {
            return 0; // no deadline: wait for the next connection
        }
        return Math.max(1, (next - System.nanoTime()) / 1_000_000 + 1);
    }

    private void onReady(SelectionKey k) {
        if (!k.isValid()) {
            return;
        }
        if (k.attachment() instanceof SfVersion v) {
            accept((ServerSocketChannel) k.channel(), v);
            return;
        }
        Pending p = (Pending) k.attachment();
        SocketChannel ch = (SocketChannel) k.channel();
        try {
            if (k.isWritable() && p.out != null) {
                ch.write(p.out);
            }
            if (k.isReadable()) {
                int n = ch.read(p.in);
                if (n < 0) {
                    throw new SfProtocolException(
                            SfProtocolException.Kind.NO_HANDSHAKE,
                            "client closed the connection during the SerialForwarder handshake");
                }
                if (!p.in.hasRemaining()) {
                    byte[] reply = p.shake.take(p.in.array());
                    if (reply.length > 0) {
                        p.out = ByteBuffer.wrap(reply);
                        ch.write(p.out);
                    }
                    p.in = ByteBuffer.allocate(Math.max(1, p.shake.need()));
                }
            }
            if (p.out != null && !p.out.hasRemaining()) {
                p.out = null;
            }
            if (p.shake.negotiated() != null && p.out == null) {
                k.cancel();
                done.add(k);
                return;
            }
            k.interestOps(SelectionKey.OP_READ | (p.out != null ? SelectionKey.OP_WRITE : 0));
        } catch (SfProtocolException e) {
            refuse(k, p.peer, e.getMessage(), e);
        } catch (IOException | RuntimeException e) {
            refuse(k, p.peer, e.getMessage() == null ? e.toString() : e.getMessage(), null);
        }
    }

    // Finished handshakes: their keys are cancelled; the next selection deregisters them, and only
    // then may the channel go back to blocking mode for the session's threads.
    private void handOver() throws IOException {
        selector.selectNow(k -> {}); // other keys' readiness is reported again next time
        for (SelectionKey k : done) {
            Pending p = (Pending) k.attachment();
            SocketChannel ch = (SocketChannel) k.channel();
            try {
                ch.configureBlocking(true);
            } catch (IOException | RuntimeException e) {
                closeQuietly(ch);
                connections.decrementAndGet();
                listener.onRefused(p.peer, e.getMessage() == null ? e.toString() : e.getMessage(), null);
                continue;
            }
            listener.onClient(p.version, ch, p.shake.negotiated(), p.peer);
        }
        done.clear();
    }

    private void accept(ServerSocketChannel ss, SfVersion v) {
        SocketChannel ch;
        try {
            ch = ss.accept();
        } catch (IOException e) {
            return; // the peer gave up already
        }
        if (ch == null) {
            return;
        }
        String peer = peerOf(ch);
        if (connections.incrementAndGet() > config.maxClients()) {
            connections.decrementAndGet();
            closeQuietly(ch);
            listener.onRefused(peer, "already " + config.maxClients() + " clients", null);
            return;
        }
        try {
            ch.configureBlocking(false);
            ch.socket().setTcpNoDelay(true);
            SfHandshake.ServerSide shake = new SfHandshake.ServerSide(v, config.platform());
            Pending p = new Pending(
                    v, shake, System.nanoTime() + config.handshakeTimeout().toNanos(), peer);
            p.out = ByteBuffer.wrap(shake.opening());
            ch.write(p.out);
            if (!p.out.hasRemaining()) {
                p.out = null;
            }
            ch.register(selector, SelectionKey.OP_READ | (p.out != null ? SelectionKey.OP_WRITE : 0), p);
        } catch (IOException | RuntimeException e) {
            connections.decrementAndGet();
            closeQuietly(ch);
            listener.onRefused(peer, e.getMessage() == null ? e.toString() : e.getMessage(), null);
        }
    }

    private void expire() {
        long now = System.nanoTime();
        for (SelectionKey k : new ArrayList<>(selector.keys())) {
            if (k.attachment() instanceof Pending p && now - p.deadlineNanos >= 0) {
                refuse(
                        k,
                        p.peer,
                        "sent no SerialForwarder handshake in time ("
                                + config.handshakeTimeout().toMillis() / 1000.0 + " s)",
                        null);
            }
        }
    }

    private void refuse(SelectionKey k, String peer, String why, SfProtocolException cause) {
        dropQuietly(k);
        listener.onRefused(peer, why, cause);
    }

    private void dropQuietly(SelectionKey k) {
        k.cancel();
        closeQuietly(k.channel());
        connections.decrementAndGet();
    }

    private static String peerOf(SocketChannel ch) {
        try {
            InetSocketAddress a = (InetSocketAddress) ch.getRemoteAddress();
            return a.getAddress().getHostAddress() + ":" + a.getPort();
        } catch (IOException e) {
            return "?";
        }
    }

    /** Stops accepting and drops every handshake in progress; the thread ends. */
    void close() {
        closed = true;
        for (ServerSocketChannel ss : servers.values()) {
            closeQuietly(ss);
        }
        selector.wakeup();
    }

    /** After the thread ended: releases the selector. */
    void release() {
        closeQuietly(selector);
    }

    private static void closeQuietly(java.io.Closeable c) {
        try {
            c.close();
        } catch (IOException ignored) {
            // already broken
        }
    }
}
