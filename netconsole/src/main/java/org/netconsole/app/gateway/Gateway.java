package org.netconsole.app.gateway;

import java.io.EOFException;
import java.io.IOException;
import java.nio.channels.SocketChannel;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.AckingSender;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.FrameListener;
import org.netconsole.core.wire.Packet;
import org.netconsole.core.wire.RawFrame;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfHandshake;
import org.netconsole.link.sf.SfPackets;
import org.netconsole.link.sf.SfProtocolException;
import org.netconsole.link.sf.SfVersion;

/**
 * One serial link served to many SerialForwarder clients, TinyOS 1.x and 2.x at once, like
 * TinyOS's own SerialForwarder (which serves one version).
 *
 * <p><b>Data flow.</b> The serial bytes come in through {@link #onBytes} (this is a
 * {@link ByteSink}), are decoded once, and every good-CRC packet frame goes to each client: to
 * clients of its own dialect byte for byte, as a SerialForwarder forwards it (a TOS_Msg longer than
 * 29 bytes, a 2.x dispatch other than AM, a header that does not fit included); to clients of the
 * other dialect in that dialect's form (1.x packets get src 0x0000, the RelayMote, in 2.x), or,
 * where it has none, not at all, counted as untranslatable and shown in the status line. Offering
 * to a client's bounded queue never blocks: a slow or dead client loses packets (counted per
 * client, logged) and cannot stall the serial reader or the other clients.
 *
 * <p><b>Link-level acks.</b> A mote's packet-with-ack frame is answered with its ack, as TinyOS's
 * Packetizer does under a SerialForwarder, read-only or not (the mote would resend otherwise);
 * that needs the serial transport. Without one (null) nothing is written to the port.
 *
 * <p><b>Writes.</b> With {@code allowWrite}, packets from clients go to the serial port as
 * packet-with-ack frames in the configured dialect through {@link AckingSender} (1 s timeout, 3
 * retries, PROTOCOL.md section 2); without it they are thrown away unread.
 *
 * <p><b>Clients that push.</b> Connections are counted at accept, the handshakes run on one
 * thread to one deadline ({@link Handshakes}), refusals of each kind are logged at most once per
 * {@link #REFUSAL_LOG_SECONDS} s, every client may send {@link ClientSession#BURST} packets at once
 * and {@link ClientSession#RATE} a second (beyond that it is dropped), and any error in a session
 * closes it.
 *
 * <p><b>Use.</b> The CLI owns a source and starts it with this gateway as (part of) its sink. The
 * GUI's "share this connection" toggle does the same on its running source: construct with the
 * source's {@code write} as transport, {@link #start()}, add the gateway to the source's
 * {@code FanOutSink}; to stop sharing remove it and {@link #close()}. The serial link may drop and
 * come back (RECONNECTING/CONNECTED through {@link #onStatus}): clients stay connected meanwhile.
 *
 * <p><b>Threads.</b> {@link #onBytes}/{@link #onStatus}: the source's reader thread. One thread
 * for accepts and handshakes, two threads per client, one timer thread. The log consumer is called
 * from any of them and must be thread-safe. {@link #status()} from any thread.
 */
public final class Gateway implements ByteSink, AutoCloseable {
    /** Serial packets to send pending at once per gateway; beyond this client writes are refused. */
    private static final int MAX_PENDING_WRITES = 64;
    // How often the timer logs a client's new drops, at most.
    static final long DROP_REPORT_NANOS = TimeUnit.SECONDS.toNanos(10);
    /** Refused connections are logged at most once in this many seconds (the rest are counted). */
    static final int REFUSAL_LOG_SECONDS = 10;

    private final GatewayConfig config;
    private final AckingSender.Transport serial;
    private final Consumer<String> log;
    private final FrameDecoder decoder = new FrameDecoder(new Listener());
    private final List<ClientSession> sessions = new CopyOnWriteArrayList<>();
    private final List<Thread> threads = new CopyOnWriteArrayList<>();
    // Clients connected or in their handshake: counted at accept against the limit.
    private final AtomicInteger connections = new AtomicInteger();
    private final RateLimitedLog refusals;
    private Handshakes handshakes;
    private final ScheduledExecutorService timer;
    private final AckingSender sender;
    private final AtomicLong nextId = new AtomicLong(1);
    private final AtomicInteger pendingWrites = new AtomicInteger();

    private final AtomicLong forwardedGone = new AtomicLong();
    private final AtomicLong droppedGone = new AtomicLong();
    private final AtomicLong untranslatable = new AtomicLong();
    private final AtomicLong rawIn = new AtomicLong();
    private final AtomicLong acksSent = new AtomicLong();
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
     * @param serial writes to the serial port (client packets with allowWrite, link-level acks); null
     *               for a gateway that writes nothing to the port
     * @param log    one line per event (client came or went, drops, write failures, serial status)
     */
    public Gateway(GatewayConfig config, AckingSender.Transport serial, Consumer<String> log) {
        if (config.allowWrite() && serial == null) {
            throw new IllegalArgumentException("a gateway that allows writes needs a serial transport");
        }
        this.config = config;
        this.serial = serial;
        this.log = log;
        this.refusals = new RateLimitedLog(log, REFUSAL_LOG_SECONDS, TimeUnit.SECONDS);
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
            handshakes = new Handshakes(config, connections, new Handshakes.Listener() {
                @Override
                public void onClient(SfVersion v, SocketChannel ch, SfHandshake.Negotiated n, String peer) {
                    admit(v, ch, n, peer);
                }

                @Override
                public void onRefused(String peer, String why, SfProtocolException cause) {
                    String kind = cause != null
                            ? cause.kind().name()
                            : why.startsWith("already") ? "full" : why.contains("in time") ? "late" : "other";
                    refusals.accept(kind, "client " + peer + " refused: " + why + hint(cause));
                    refused.incrementAndGet(); // after the log line, so whoever sees the count sees why
                }
            });
        } catch (IOException e) {
            timer.shutdownNow();
            throw e;
        }
        spawn("gw-accept", handshakes::run);
        timer.scheduleWithFixedDelay(this::tick, 1, 1, TimeUnit.SECONDS);
    }

    /** The port actually bound for {@code v} (useful with port 0), or -1 when not served. */
    public int port(SfVersion v) {
        Handshakes h = handshakes;
        return h == null ? -1 : h.port(v);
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
        return new GatewayStatus(
                serialStatus,
                counters,
                counters.packets() + rawIn.get(),
                fwd,
                drop,
                untranslatable.get(),
                acksSent.get(),
                fromClients.get(),
                writesRefused.get(),
                writesAcked.get(),
                writesFailed.get(),
                refused.get(),
                clients);
    }

    @Override
    public void close() {
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
        }
        if (handshakes != null) {
            handshakes.close();
        }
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
        if (handshakes != null) {
            handshakes.release();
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
                    linkAck(f.dialect(), f.token());
                    forward(f.packet(), null);
                }
                case PACKET -> forward(f.packet(), null);
            }
        }

        @Override
        public void onRawFrame(RawFrame f) {
            if (!f.isPacketFrame()) {
                return; // acks and unknown protocol bytes are the link's, not the clients'
            }
            rawIn.incrementAndGet();
            if (f.wantsAck()) {
                linkAck(f.dialect(), f.token());
            }
            forward(null, f);
        }
    }

    // The mote asked for a link ack: TinyOS's Packetizer gives it under a SerialForwarder, writes or not.
    private void linkAck(org.netconsole.core.wire.Dialect dialect, int token) {
        if (serial != null) {
            byte[] ack = FrameEncoder.encodeAck(dialect, token);
            timer.execute(() -> writeQuietly(ack));
            acksSent.incrementAndGet();
        }
    }

    /** A packet ({@code p}) or a raw packet frame ({@code raw}) to every client, once per version. */
    private void forward(Packet p, RawFrame raw) {
        byte[] v1 = null;
        byte[] v2 = null;
        boolean v1Done = false;
        boolean v2Done = false;
        for (ClientSession s : sessions) {
            byte[] b;
            if (s.version() == SfVersion.V1) {
                if (!v1Done) {
                    v1 = translate(p, raw, SfVersion.V1);
                    v1Done = true;
                }
                b = v1;
            } else {
                if (!v2Done) {
                    v2 = translate(p, raw, SfVersion.V2);
                    v2Done = true;
                }
                b = v2;
            }
            if (b != null) {
                s.offer(b);
            }
        }
    }

    private byte[] translate(Packet p, RawFrame raw, SfVersion v) {
        byte[] b = p != null ? SfPackets.forVersion(p, v) : SfPackets.forVersion(raw, v);
        if (b == null) {
            untranslatable.incrementAndGet();
        }
        return b;
    }

    private void writeQuietly(byte[] frame) {
        try {
            serial.write(frame);
        } catch (IOException e) {
            log.accept("serial: could not send a link ack: " + e.getMessage());
        }
    }

    // ---- client side ----

    // Handshake thread: a client finished its handshake. Any failure here closes it.
    private void admit(SfVersion v, SocketChannel ch, SfHandshake.Negotiated n, String peer) {
        ClientSession s = null;
        try {
            SfConnection conn = SfConnection.established(ch.socket(), n);
            if (closed) {
                conn.close();
                connections.decrementAndGet();
                return;
            }
            s = new ClientSession(nextId.getAndIncrement(), conn, config.queuePackets(), nowMicros());
            sessions.add(s);
            if (closed) { // close() may have run between the check and the add
                end(s, "gateway stopped");
                return;
            }
            ClientSession session = s;
            log.accept("client #" + s.id + " " + peer + " connected (" + v.label() + describeHandshake(conn) + ")");
            spawn("gw-client-" + s.id + " tx", () -> {
                try {
                    session.drain();
                } catch (IOException e) {
                    end(session, "write failed: " + e.getMessage());
                } catch (RuntimeException | Error e) {
                    end(session, "internal error: " + e);
                }
            });
            spawn("gw-client-" + s.id + " rx", () -> serve(session));
        } catch (IOException | RuntimeException | Error e) {
            if (s != null) {
                end(s, "internal error: " + e);
            } else {
                closeQuietly(ch);
                connections.decrementAndGet();
                refusals.accept("other", "client " + peer + " refused: " + e);
                refused.incrementAndGet();
            }
        }
    }

    // A client's reader thread: its packets, until it leaves or misbehaves.
    private void serve(ClientSession s) {
        try {
            while (!s.isClosed()) {
                if (!config.allowWrite()) {
                    // Read-only: nothing a client sends is wanted; count it, keep nothing.
                    int n = s.conn.discard();
                    if (n > 0) {
                        refusedReadOnly(s, n);
                    }
                    if (!s.allow(n)) {
                        end(s, abusive());
                    }
                    continue;
                }
                byte[] packet = s.conn.readPacket();
                if (packet != null) {
                    if (!s.allow(1)) {
                        end(s, abusive());
                        break;
                    }
                    fromClient(s, packet);
                }
            }
        } catch (EOFException e) {
            end(s, "disconnected");
        } catch (IOException e) {
            end(s, s.isClosed() ? "closed" : e.getMessage());
        } catch (RuntimeException | Error e) {
            end(s, "internal error: " + e);
        }
    }

    private static String abusive() {
        return String.format(
                java.util.Locale.ROOT,
                "sent more than %.0f packets at once or %.0f a second;" + " disconnected",
                ClientSession.BURST,
                ClientSession.RATE);
    }

    private void refusedReadOnly(ClientSession s, int n) {
        s.received.addAndGet(n);
        fromClients.addAndGet(n);
        writesRefused.addAndGet(n);
        if (s.warnedReadOnly.compareAndSet(false, true)) {
            log.accept("client #" + s.id + " sent a packet; the gateway is read-only, so it is dropped"
                    + " (start the gateway with --allow-write to pass client packets to the motes)");
        }
    }

    private String hint(SfProtocolException e) {
        if (e == null || e.kind() != SfProtocolException.Kind.WRONG_VERSION) {
            return "";
        }
        SfVersion other = e.peerVersion();
        int otherPort = port(other);
        return otherPort > 0 ? "; connect it to port " + otherPort : "; this gateway does not serve " + other.label();
    }

    private static String describeHandshake(SfConnection conn) {
        var n = conn.negotiated();
        if (n.version() != SfVersion.V1) {
            return "";
        }
        if (n.subVersion() != org.netconsole.link.sf.SfHandshake.V1_PLATFORM_VERSION) {
            return ", version ' ', no platform exchange";
        }
        String p = org.netconsole.link.sf.SfPlatform.name(n.peerPlatform());
        return ", client platform " + p;
    }

    private void fromClient(ClientSession s, byte[] sf) {
        s.received.incrementAndGet();
        fromClients.incrementAndGet();
        Packet p;
        try {
            p = SfPackets.parse(s.version(), sf);
        } catch (IllegalArgumentException e) {
            writesRefused.incrementAndGet();
            if (s.warnedBadPacket.compareAndSet(false, true)) {
                log.accept("client #" + s.id + " sent a packet that is not a "
                        + s.version().label() + " AM packet (" + e.getMessage() + "); dropped");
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
            log.accept("client #" + s.id + ": packet cannot be sent as "
                    + config.writeDialect().id() + ": " + e.getMessage());
        }
    }

    private void end(ClientSession s, String why) {
        if (!s.close()) {
            return;
        }
        sessions.remove(s);
        connections.decrementAndGet();
        forwardedGone.addAndGet(s.sent.get());
        droppedGone.addAndGet(s.dropped.get());
        double secs = (nowMicros() - s.sinceMicros) / 1e6;
        log.accept("client #" + s.id + " " + s.conn.peer() + " left (" + why + ") after "
                + String.format("%.1f", secs) + " s: " + s.sent.get() + " packets sent, " + s.dropped.get()
                + " dropped, " + s.received.get() + " received");
    }

    // Timer thread: drop reports and stalled clients.
    private void tick() {
        refusals.flush();
        long now = System.nanoTime();
        for (ClientSession s : sessions) {
            long d = s.dropped.get();
            if (d > s.reportedDrops && now - s.reportNanos >= DROP_REPORT_NANOS) {
                log.accept("client #" + s.id + " is not keeping up: " + (d - s.reportedDrops) + " packets dropped (" + d
                        + " in all, queue of " + config.queuePackets() + ")");
                s.reportedDrops = d;
                s.reportNanos = now;
            }
            if (s.isFull() && s.nanosSinceLastWrite() > config.stallTimeout().toNanos()) {
                end(
                        s,
                        String.format(
                                java.util.Locale.ROOT,
                                "not reading for %.1f s",
                                config.stallTimeout().toMillis() / 1000.0));
            }
        }
    }

    private void spawn(String name, Runnable body) {
        Thread t = new Thread(
                () -> {
                    try {
                        body.run();
                    } finally {
                        threads.remove(Thread.currentThread());
                    }
                },
                name);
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
