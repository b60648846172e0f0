package org.netconsole.app.gateway;

import org.netconsole.app.sf.SfConnection;
import org.netconsole.app.sf.SfPackets;
import org.netconsole.app.sf.SfProtocolException;
import org.netconsole.app.sf.SfVersion;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.AckingSender;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.FrameListener;
import org.netconsole.core.wire.Packet;

import java.io.EOFException;
import java.io.IOException;
import java.net.BindException;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.time.Instant;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;

/**
 * One serial link served to many SerialForwarder clients, TinyOS 1.x and 2.x at once, like
 * TinyOS's own SerialForwarder (which serves one version).
 *
 * <p><b>Data flow.</b> The serial bytes come in through {@link #onBytes} (this is a
 * {@link ByteSink}), are decoded once, and every packet is translated to each version a client
 * speaks (1.x packets get src 0x0000, the RelayMote, in 2.x; a 2.x packet with more than 29 payload
 * bytes has no 1.x form and is counted as untranslatable) and offered to each client's bounded
 * queue. Offering never blocks: a slow or dead client loses packets (counted per client, logged)
 * and cannot stall the serial reader or the other clients.
 *
 * <p><b>Writes.</b> With {@code allowWrite}, packets from clients go to the serial port as
 * packet-with-ack frames in the configured dialect through {@link AckingSender} (1 s timeout, 3
 * retries, PROTOCOL.md section 2); without it they are counted and dropped, and the gateway never
 * writes a byte to the port.
 *
 * <p><b>Use.</b> The CLI owns a source and starts it with this gateway as (part of) its sink. The
 * GUI's "share this connection" toggle does the same on its running source: construct with the
 * source's {@code write} as transport, {@link #start()}, add the gateway to the source's
 * {@code FanOutSink}; to stop sharing remove it and {@link #close()}. The serial link may drop and
 * come back (RECONNECTING/CONNECTED through {@link #onStatus}): clients stay connected meanwhile.
 *
 * <p><b>Threads.</b> {@link #onBytes}/{@link #onStatus}: the source's reader thread. One accept
 * thread per port, two threads per client, one timer thread. The log consumer is called from any
 * of them and must be thread-safe. {@link #status()} from any thread.
 */
public final class Gateway implements ByteSink, AutoCloseable {
    /** Serial packets to send pending at once per gateway; beyond this client writes are refused. */
    private static final int MAX_PENDING_WRITES = 64;
    // How often the timer logs a client's new drops, at most.
    static final long DROP_REPORT_NANOS = TimeUnit.SECONDS.toNanos(10);

    private final GatewayConfig config;
    private final AckingSender.Transport serial;
    private final Consumer<String> log;
    private final FrameDecoder decoder = new FrameDecoder(new Listener());
    private final List<ClientSession> sessions = new CopyOnWriteArrayList<>();
    private final Map<SfVersion, ServerSocket> servers = new EnumMap<>(SfVersion.class);
    private final List<Thread> threads = new CopyOnWriteArrayList<>();
    private final ScheduledExecutorService timer;
    private final AckingSender sender;
    private final AtomicLong nextId = new AtomicLong(1);
    private final AtomicInteger pendingWrites = new AtomicInteger();

    private final AtomicLong forwardedGone = new AtomicLong();
    private final AtomicLong droppedGone = new AtomicLong();
    private final AtomicLong untranslatable = new AtomicLong();
    private final AtomicLong fromClients = new AtomicLong();
    private final AtomicLong writesRefused = new AtomicLong();
    private final AtomicLong writesAcked = new AtomicLong();
    private final AtomicLong writesFailed = new AtomicLong();
    private final AtomicLong refused = new AtomicLong();
    private volatile SourceStatus serialStatus;
    private volatile DecoderCounters counters = DecoderCounters.ZERO;
    private volatile boolean started;
    private volatile boolean closed;

    /**
     * @param serial writes to the serial port; may be null for a gateway that is read-only anyway
     * @param log    one line per event (client came or went, drops, write failures, serial status)
     */
    public Gateway(GatewayConfig config, AckingSender.Transport serial, Consumer<String> log) {
        if (config.allowWrite() && serial == null) {
            throw new IllegalArgumentException("a gateway that allows writes needs a serial transport");
        }
        this.config = config;
        this.serial = serial;
        this.log = log;
        this.timer = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "gw-timer");
            t.setDaemon(true);
            return t;
        });
        this.sender = config.allowWrite() ? new AckingSender(config.writeDialect(), serial, timer) : null;
    }

    /** A port could not be bound; the message says which and why. */
    public static final class BindFailure extends IOException {
        private final SfVersion version;
        private final int port;

        BindFailure(SfVersion version, int port, String message) {
            super(message);
            this.version = version;
            this.port = port;
        }

        public SfVersion version() {
            return version;
        }

        public int port() {
            return port;
        }
    }

    /** Binds the configured ports and starts accepting; on failure nothing stays bound. */
    public synchronized void start() throws IOException {
        if (started) {
            throw new IllegalStateException("gateway already started");
        }
        started = true;
        try {
            for (SfVersion v : SfVersion.values()) {
                int port = config.port(v);
                if (port == GatewayConfig.OFF) {
                    continue;
                }
                ServerSocket ss = new ServerSocket();
                try {
                    ss.bind(new InetSocketAddress(config.bind(), port), 50);
                } catch (BindException e) {
                    ss.close();
                    throw new BindFailure(v, port, v.label() + " SerialForwarder port "
                            + config.bind().getHostAddress() + ":" + port + " is taken"
                            + " (another SerialForwarder or gateway running?)");
                } catch (IOException e) {
                    ss.close();
                    throw new BindFailure(v, port, "cannot listen on " + config.bind().getHostAddress() + ":" + port
                            + ": " + e.getMessage());
                }
                servers.put(v, ss);
            }
        } catch (IOException e) {
            servers.values().forEach(Gateway::closeQuietly);
            servers.clear();
            timer.shutdownNow();
            throw e;
        }
        servers.forEach((v, ss) -> spawn("gw-accept " + v.name().toLowerCase(), () -> acceptLoop(v, ss)));
        timer.scheduleWithFixedDelay(this::tick, 1, 1, TimeUnit.SECONDS);
    }

    /** The port actually bound for {@code v} (useful with port 0), or -1 when not served. */
    public int port(SfVersion v) {
        ServerSocket ss = servers.get(v);
        return ss == null ? -1 : ss.getLocalPort();
    }

    public GatewayConfig config() {
        return config;
    }

    @Override
    public void onBytes(byte[] data, int off, int len, long timeMicros) {
        decoder.feed(data, off, len, timeMicros);
        counters = decoder.counters();
    }

    @Override
    public void onStatus(SourceStatus status) {
        serialStatus = status;
        log.accept("serial: " + status.message());
    }

    public GatewayStatus status() {
        long fwd = forwardedGone.get();
        long drop = droppedGone.get();
        List<GatewayStatus.Client> clients = new ArrayList<>();
        for (ClientSession s : sessions) {
            GatewayStatus.Client c = s.snapshot();
            clients.add(c);
            fwd += c.sent();
            drop += c.dropped();
        }
        return new GatewayStatus(serialStatus, counters, fwd, drop, untranslatable.get(), fromClients.get(),
                writesRefused.get(), writesAcked.get(), writesFailed.get(), refused.get(), clients);
    }

    @Override
    public void close() {
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
        }
        servers.values().forEach(Gateway::closeQuietly);
        for (ClientSession s : sessions) {
            end(s, "gateway stopped");
        }
        timer.shutdownNow();
        for (Thread t : threads) {
            t.interrupt();
        }
        for (Thread t : threads) {
            try {
                t.join(1000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                break;
            }
        }
    }

    // ---- serial side (reader thread) ----

    private final class Listener implements FrameListener {
        @Override
        public void onFrame(Frame f) {
            switch (f.kind()) {
                case ACK -> {
                    if (sender != null) {
                        sender.onFrame(f);
                    }
                }
                case PACKET_ACK -> {
                    if (config.allowWrite()) {
                        // The mote asked for a link ack, as TinyOS's Packetizer gives it.
                        byte[] ack = FrameEncoder.encodeAck(f.dialect(), f.token());
                        timer.execute(() -> writeQuietly(ack));
                    }
                    forward(f.packet());
                }
                case PACKET -> forward(f.packet());
            }
        }
    }

    private void forward(Packet p) {
        byte[] v1 = null;
        byte[] v2 = null;
        boolean v1Done = false;
        boolean v2Done = false;
        for (ClientSession s : sessions) {
            byte[] b;
            if (s.version() == SfVersion.V1) {
                if (!v1Done) {
                    v1 = translate(p, SfVersion.V1);
                    v1Done = true;
                }
                b = v1;
            } else {
                if (!v2Done) {
                    v2 = translate(p, SfVersion.V2);
                    v2Done = true;
                }
                b = v2;
            }
            if (b != null) {
                s.offer(b);
            }
        }
    }

    private byte[] translate(Packet p, SfVersion v) {
        try {
            return SfPackets.toSf(p.inDialect(v.dialect(), 0));
        } catch (IllegalArgumentException e) {
            untranslatable.incrementAndGet();
            return null;
        }
    }

    private void writeQuietly(byte[] frame) {
        try {
            serial.write(frame);
        } catch (IOException e) {
            log.accept("serial: could not send a link ack: " + e.getMessage());
        }
    }

    // ---- client side ----

    private void acceptLoop(SfVersion v, ServerSocket ss) {
        while (!closed) {
            Socket s;
            try {
                s = ss.accept();
            } catch (IOException e) {
                if (!closed) {
                    log.accept(v.label() + " port " + ss.getLocalPort() + ": accept failed: " + e.getMessage());
                }
                return;
            }
            String peer = s.getInetAddress().getHostAddress() + ":" + s.getPort();
            if (sessions.size() >= config.maxClients()) {
                log.accept("client " + peer + " refused: already " + config.maxClients() + " clients");
                refused.incrementAndGet(); // after the log line, so whoever sees the count sees why
                closeQuietly(s);
                continue;
            }
            spawn("gw-handshake " + peer, () -> serve(v, s, peer));
        }
    }

    private void serve(SfVersion v, Socket socket, String peer) {
        SfConnection conn;
        try {
            conn = SfConnection.accept(socket, v, config.platform(), config.handshakeTimeout());
        } catch (SfProtocolException e) {
            log.accept("client " + peer + " refused: " + e.getMessage() + hint(v, e));
            refused.incrementAndGet(); // after the log line, so whoever sees the count sees why
            return;
        } catch (IOException e) {
            log.accept("client " + peer + " refused: " + e.getMessage());
            refused.incrementAndGet(); // after the log line, so whoever sees the count sees why
            return;
        }
        if (closed) {
            conn.close();
            return;
        }
        long id = nextId.getAndIncrement();
        ClientSession s = new ClientSession(id, conn, config.queuePackets(), nowMicros());
        sessions.add(s);
        if (closed) { // close() may have run between the check and the add
            end(s, "gateway stopped");
            return;
        }
        log.accept("client #" + id + " " + peer + " connected (" + v.label() + describeHandshake(conn) + ")");
        Thread.currentThread().setName("gw-client-" + id + " rx");
        spawn("gw-client-" + id + " tx", () -> {
            try {
                s.drain();
            } catch (IOException e) {
                end(s, "write failed: " + e.getMessage());
            }
        });
        try {
            while (!s.isClosed()) {
                byte[] packet = conn.readPacket();
                if (packet != null) {
                    fromClient(s, packet);
                }
            }
        } catch (EOFException e) {
            end(s, "disconnected");
        } catch (IOException e) {
            end(s, s.isClosed() ? "closed" : e.getMessage());
        }
    }

    private String hint(SfVersion port, SfProtocolException e) {
        if (e.kind() != SfProtocolException.Kind.WRONG_VERSION) {
            return "";
        }
        SfVersion other = e.peerVersion();
        int otherPort = port(other);
        return otherPort > 0 ? "; connect it to port " + otherPort
                : "; this gateway does not serve " + other.label();
    }

    private static String describeHandshake(SfConnection conn) {
        var n = conn.negotiated();
        if (n.version() != SfVersion.V1) {
            return "";
        }
        if (n.subVersion() != org.netconsole.app.sf.SfHandshake.V1_PLATFORM_VERSION) {
            return ", version ' ', no platform exchange";
        }
        String p = org.netconsole.app.sf.SfPlatform.name(n.peerPlatform());
        return ", client platform " + p;
    }

    private void fromClient(ClientSession s, byte[] sf) {
        s.received.incrementAndGet();
        fromClients.incrementAndGet();
        if (!config.allowWrite()) {
            writesRefused.incrementAndGet();
            if (s.warnedReadOnly.compareAndSet(false, true)) {
                log.accept("client #" + s.id + " sent a packet; the gateway is read-only, so it is dropped"
                        + " (start the gateway with --allow-write to pass client packets to the motes)");
            }
            return;
        }
        Packet p;
        try {
            p = SfPackets.parse(s.version(), sf);
        } catch (IllegalArgumentException e) {
            writesRefused.incrementAndGet();
            if (s.warnedBadPacket.compareAndSet(false, true)) {
                log.accept("client #" + s.id + " sent a packet that is not a " + s.version().label()
                        + " AM packet (" + e.getMessage() + "); dropped");
            }
            return;
        }
        if (pendingWrites.incrementAndGet() > MAX_PENDING_WRITES) {
            pendingWrites.decrementAndGet();
            writesRefused.incrementAndGet();
            log.accept("client #" + s.id + ": " + MAX_PENDING_WRITES + " writes already waiting for the serial port;"
                    + " packet dropped");
            return;
        }
        try {
            sender.send(p).whenComplete((r, ex) -> {
                pendingWrites.decrementAndGet();
                if (r != null && r.acked()) {
                    writesAcked.incrementAndGet();
                } else {
                    writesFailed.incrementAndGet();
                    log.accept("client #" + s.id + ": packet AM 0x" + Integer.toHexString(p.am()) + " to 0x"
                            + Integer.toHexString(p.dest()) + " not delivered: "
                            + (r != null ? r.error() : ex.getMessage()));
                }
            });
        } catch (IllegalArgumentException e) {
            pendingWrites.decrementAndGet();
            writesFailed.incrementAndGet();
            log.accept("client #" + s.id + ": packet cannot be sent as " + config.writeDialect().id()
                    + ": " + e.getMessage());
        }
    }

    private void end(ClientSession s, String why) {
        if (!s.close()) {
            return;
        }
        sessions.remove(s);
        forwardedGone.addAndGet(s.sent.get());
        droppedGone.addAndGet(s.dropped.get());
        double secs = (nowMicros() - s.sinceMicros) / 1e6;
        log.accept("client #" + s.id + " " + s.conn.peer() + " left (" + why + ") after "
                + String.format("%.1f", secs) + " s: " + s.sent.get() + " packets sent, " + s.dropped.get()
                + " dropped, " + s.received.get() + " received");
    }

    // Timer thread: drop reports and stalled clients.
    private void tick() {
        long now = System.nanoTime();
        for (ClientSession s : sessions) {
            long d = s.dropped.get();
            if (d > s.reportedDrops && now - s.reportNanos >= DROP_REPORT_NANOS) {
                log.accept("client #" + s.id + " is not keeping up: " + (d - s.reportedDrops)
                        + " packets dropped (" + d + " in all, queue of " + config.queuePackets() + ")");
                s.reportedDrops = d;
                s.reportNanos = now;
            }
            if (s.isFull() && s.nanosSinceLastWrite() > config.stallTimeout().toNanos()) {
                end(s, String.format(java.util.Locale.ROOT, "not reading for %.1f s", config.stallTimeout().toMillis() / 1000.0));
            }
        }
    }

    private void spawn(String name, Runnable body) {
        Thread t = new Thread(() -> {
            try {
                body.run();
            } finally {
                threads.remove(Thread.currentThread());
            }
        }, name);
        t.setDaemon(true);
        threads.add(t);
        t.start();
    }

    private static long nowMicros() {
        Instant t = Instant.now();
        return t.getEpochSecond() * 1_000_000L + t.getNano() / 1_000;
    }

    private static void closeQuietly(AutoCloseable c) {
        try {
            c.close();
        } catch (Exception ignored) {
            // already broken
        }
    }
}
