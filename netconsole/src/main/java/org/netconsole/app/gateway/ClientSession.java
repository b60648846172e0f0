package org.netconsole.app.gateway;

import java.io.IOException;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.netconsole.link.sf.SfConnection;
import org.netconsole.link.sf.SfVersion;

/**
 * One connected SerialForwarder client: a bounded queue of packets for it, filled by the serial
 * reader with {@link #offer} (never blocks), drained by this session's writer thread
 * ("gw-client-N tx"); its reader thread ("gw-client-N rx") hands the client's packets to the
 * gateway. The queue takes memory as it fills, not at connect (a client's queue may be large).
 */
final class ClientSession {
    // Packets written before one flush: one TCP segment for a burst, without holding packets back.
    private static final int BATCH = 64;
    /**
     * Packets a client may send: a burst of this many, then {@link #RATE} a second on average. TinyOS
     * tools send a command now and then; more than this is a client gone wrong or an attack.
     */
    static final double BURST = 1000;

    static final double RATE = 100;

    final long id;
    final SfConnection conn;
    final long sinceMicros;
    final AtomicLong sent = new AtomicLong();
    final AtomicLong dropped = new AtomicLong();
    final AtomicLong received = new AtomicLong();
    final AtomicBoolean warnedReadOnly = new AtomicBoolean();
    final AtomicBoolean warnedBadPacket = new AtomicBoolean();
    private final LinkedBlockingQueue<byte[]> queue;
    private final AtomicBoolean closed = new AtomicBoolean();
    private volatile long lastWriteNanos = System.nanoTime();
    // Touched by the gateway's timer thread only; the first drop is reported at once.
    long reportedDrops;
    long reportNanos = System.nanoTime() - Gateway.DROP_REPORT_NANOS;
    // Touched by the session's reader thread only.
    private double tokens = BURST;
    private long tokensNanos = System.nanoTime();

    ClientSession(long id, SfConnection conn, int capacity, long sinceMicros) {
        this.id = id;
        this.conn = conn;
        this.queue = new LinkedBlockingQueue<>(capacity);
        this.sinceMicros = sinceMicros;
    }

    SfVersion version() {
        return conn.version();
    }

    /** From the serial reader: queue the packet or count it as dropped. */
    void offer(byte[] sf) {
        if (!queue.offer(sf)) {
            dropped.incrementAndGet();
        }
    }

    /** From the reader thread: whether the client may send {@code packets} more now (token bucket). */
    boolean allow(int packets) {
        long now = System.nanoTime();
        tokens = Math.min(BURST, tokens + (now - tokensNanos) * RATE / 1e9);
        tokensNanos = now;
        tokens -= packets;
        return tokens >= 0;
    }

    int queued() {
        return queue.size();
    }

    boolean isFull() {
        return queue.remainingCapacity() == 0;
    }

    long nanosSinceLastWrite() {
        return System.nanoTime() - lastWriteNanos;
    }

    boolean isClosed() {
        return closed.get();
    }

    /** Marks the session closed and closes its socket; true for the caller that closed it. */
    boolean close() {
        if (!closed.compareAndSet(false, true)) {
            return false;
        }
        conn.close();
        return true;
    }

    /** Writer thread body: returns when the session closes or the socket fails. */
    void drain() throws IOException {
        while (!closed.get()) {
            byte[] p;
            try {
                p = queue.poll(200, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                return;
            }
            if (p == null) {
                lastWriteNanos = System.nanoTime(); // idle is not stalled
                continue;
            }
            int n = 0;
            do {
                conn.writePacket(p, false);
                n++;
            } while (n < BATCH && (p = queue.poll()) != null);
            conn.flush();
            sent.addAndGet(n);
            lastWriteNanos = System.nanoTime();
        }
    }

    GatewayStatus.Client snapshot() {
        return new GatewayStatus.Client(
                id, conn.peer(), version(), sinceMicros, sent.get(), dropped.get(), queue.size(), received.get());
    }
}
