package org.netconsole.core.wire;

import java.io.IOException;
import java.time.Duration;
import java.util.ArrayDeque;
import java.util.Queue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;

/**
 * PC-to-mote commands as packet-with-ack frames (PROTOCOL.md section 2): one outstanding frame at a
 * time, a fresh token per packet, resent up to {@code retries} times when no ack arrives within the
 * timeout. Thread-safe: {@link #send} from any thread, {@link #onFrame} from the reader thread;
 * futures complete on the reader thread (ack) or the scheduler thread (give up).
 */
public final class AckingSender {

    /** Writes one whole frame to the link. */
    @FunctionalInterface
    public interface Transport {
        void write(byte[] frame) throws IOException;
    }

    /** How a send ended: acknowledged after {@code attempts} transmissions, or not. */
    public record Result(boolean acked, int attempts, int token, String error) {}

    public static final Duration DEFAULT_TIMEOUT = Duration.ofSeconds(1);
    public static final int DEFAULT_RETRIES = 3;

    private final Dialect dialect;
    private final Transport transport;
    private final ScheduledExecutorService scheduler;
    private final long timeoutNanos;
    private final int retries;

    private final Queue<Pending> queue = new ArrayDeque<>();
    private Pending current;
    private int nextToken;

    public AckingSender(Dialect dialect, Transport transport, ScheduledExecutorService scheduler) {
        this(dialect, transport, scheduler, DEFAULT_TIMEOUT, DEFAULT_RETRIES);
    }

    public AckingSender(
            Dialect dialect, Transport transport, ScheduledExecutorService scheduler, Duration timeout, int retries) {
        this.dialect = dialect;
        this.transport = transport;
        this.scheduler = scheduler;
        this.timeoutNanos = timeout.toNanos();
        this.retries = retries;
    }

    /** Queues {@code packet} (converted to this sender's dialect); the future tells how it ended. */
    public CompletableFuture<Result> send(Packet packet) {
        Pending p = new Pending(packet.inDialect(dialect, 0), new CompletableFuture<>());
        synchronized (this) {
            queue.add(p);
            if (current == null) {
                startNext();
            }
        }
        return p.future;
    }

    /** Feed every decoded frame here; acks for the outstanding token complete its future. */
    public void onFrame(Frame frame) {
        Pending done;
        synchronized (this) {
            if (frame.kind() != Frame.Kind.ACK || current == null || frame.token() != current.token) {
                return;
            }
            done = current;
            done.timer.cancel(false);
            current = null;
            startNext();
        }
        done.future.complete(new Result(true, done.attempts, done.token, null));
    }

    // Called with the monitor held.
    private void startNext() {
        current = queue.poll();
        if (current != null) {
            current.token = nextToken;
            nextToken = (nextToken + 1) & 0xFF;
            transmit(current);
        }
    }

    // Called with the monitor held.
    private void transmit(Pending p) {
        p.attempts++;
        try {
            transport.write(FrameEncoder.encodeWithAck(p.packet, p.token));
        } catch (IOException e) {
            finishFailed(p, "write failed: " + e.getMessage());
            return;
        }
        p.timer = scheduler.schedule(() -> onTimeout(p), timeoutNanos, TimeUnit.NANOSECONDS);
    }

    private void onTimeout(Pending p) {
        synchronized (this) {
            if (current != p) {
                return;
            }
            if (p.attempts <= retries) {
                transmit(p);
                return;
            }
            finishFailed(p, "no ack after " + p.attempts + " attempts");
        }
    }

    // Called with the monitor held; completes outside the critical path of the reader.
    private void finishFailed(Pending p, String error) {
        current = null;
        Result r = new Result(false, p.attempts, p.token, error);
        scheduler.execute(() -> p.future.complete(r));
        startNext();
    }

    private static final class Pending {
        final Packet packet;
        final CompletableFuture<Result> future;
        int token;
        int attempts;
        ScheduledFuture<?> timer;

        Pending(Packet packet, CompletableFuture<Result> future) {
            this.packet = packet;
            this.future = future;
        }
    }
}
