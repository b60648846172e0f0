package org.netconsole.listener.control;

import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.wire.AckingSender;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.Packet;

/**
 * Sends CONTROL commands and collects their CONTROL_ACKs (PROTOCOL.md section 4). Each CONTROL goes
 * out as a packet-with-ack frame through {@link AckingSender} (the base station's link ack, retried
 * per PROTOCOL.md section 2); then the target's CONTROL_ACK is awaited for {@code ackWait}, and the
 * CONTROL is sent again with the same seq (so a mote can tell a repeat) up to {@code resends} times.
 * A broadcast is sent once and collects every CONTROL_ACK that arrives within {@code ackWait}.
 *
 * <p>Threads: {@link #send} from any thread; feed {@link #onFrame} and {@link #onPacket} from the
 * reader thread; futures complete on the reader thread or the scheduler's.
 */
public final class ControlClient {
    /** CONTROL_ACKs cross the backbone; a few hops at tens of ms each fit well within this. */
    public static final Duration DEFAULT_ACK_WAIT = Duration.ofSeconds(2);

    public static final int DEFAULT_RESENDS = 2;
    public static final int GROUP = 0x7D;

    private final AckingSender link;
    private final ScheduledExecutorService scheduler;
    private final Dialect dialect;
    private final Duration ackWait;
    private final int resends;
    private final Map<Integer, Pending> pending = new HashMap<>();
    private int nextSeq;

    private final class Pending {
        final ControlRequest request;
        final int seq;
        final CompletableFuture<ControlOutcome> future = new CompletableFuture<>();
        final List<Message.ControlAck> acks = new ArrayList<>();
        int sends;
        int attempts;
        boolean linkAcked;
        ScheduledFuture<?> timer;

        Pending(ControlRequest request, int seq) {
            this.request = request;
            this.seq = seq;
        }
    }

    public ControlClient(
            AckingSender.Transport transport,
            Dialect dialect,
            ScheduledExecutorService scheduler,
            Duration ackWait,
            int resends,
            int firstSeq) {
        this(new AckingSender(dialect, transport, scheduler), dialect, scheduler, ackWait, resends, firstSeq);
    }

    ControlClient(
            AckingSender link,
            Dialect dialect,
            ScheduledExecutorService scheduler,
            Duration ackWait,
            int resends,
            int firstSeq) {
        this.link = link;
        this.dialect = dialect;
        this.scheduler = scheduler;
        this.ackWait = ackWait;
        this.resends = resends;
        this.nextSeq = firstSeq & 0xFFFF;
    }

    /**
     * A first CONTROL seq that differs between runs (seconds of the wall clock), so a CONTROL_ACK
     * still in flight from an earlier run is not taken for an answer to this one.
     */
    public static int seqFromClock() {
        return (int) ((System.currentTimeMillis() / 1000) & 0xFFFF);
    }

    public CompletableFuture<ControlOutcome> send(ControlRequest r) {
        Pending p;
        synchronized (this) {
            p = new Pending(r, nextSeq);
            nextSeq = (nextSeq + 1) & 0xFFFF;
            pending.put(p.seq, p);
        }
        transmit(p);
        return p.future;
    }

    private void transmit(Pending p) {
        Message.Control c = p.request.toMessage(p.seq);
        Packet packet = dialect == Dialect.TINYOS1
                ? Packet.tinyos1(c.am(), p.request.target(), GROUP, c.encodePayload())
                : Packet.tinyos2(c.am(), p.request.target(), 0x0000, GROUP, c.encodePayload());
        synchronized (this) {
            p.sends++;
        }
        link.send(packet).whenComplete((res, ex) -> onLinkResult(p, res, ex));
    }

    private void onLinkResult(Pending p, AckingSender.Result res, Throwable ex) {
        synchronized (this) {
            if (p.future.isDone()) {
                return;
            }
            if (res != null) {
                p.attempts += res.attempts();
            }
            if (ex != null || res == null || !res.acked()) {
                String why = ex != null ? ex.getMessage() : res == null ? "no result" : res.error();
                if (!p.linkAcked && p.acks.isEmpty()) {
                    finish(p, "the base station did not acknowledge the CONTROL frame (" + why + ")");
                    return;
                }
            } else {
                p.linkAcked = true;
            }
            p.timer = scheduler.schedule(() -> onAckWaitOver(p), ackWait.toNanos(), TimeUnit.NANOSECONDS);
        }
    }

    private void onAckWaitOver(Pending p) {
        boolean again;
        synchronized (this) {
            if (p.future.isDone()) {
                return;
            }
            if (p.request.isBroadcast()) {
                finish(p, p.acks.isEmpty() ? "no CONTROL_ACK within " + millis(ackWait) : null);
                return;
            }
            again = p.sends <= resends;
            if (!again) {
                finish(
                        p,
                        "no CONTROL_ACK from " + org.netconsole.link.dump.PacketSummaries.id(p.request.target())
                                + " after " + p.sends + " sends, " + millis(ackWait) + " each");
                return;
            }
        }
        transmit(p);
    }

    private static String millis(Duration d) {
        return d.toMillis() % 1000 == 0 ? d.toSeconds() + " s" : d.toMillis() + " ms";
    }

    // Called with the monitor held.
    private void finish(Pending p, String error) {
        pending.remove(p.seq);
        if (p.timer != null) {
            p.timer.cancel(false);
        }
        ControlOutcome o = new ControlOutcome(p.request, p.seq, p.linkAcked, p.attempts, p.acks, error);
        scheduler.execute(() -> p.future.complete(o));
    }

    /** Every frame decoded from the link: acks of our packet-with-ack frames go to the sender. */
    public void onFrame(Frame f) {
        link.onFrame(f);
    }

    /** Every packet decoded from the link: CONTROL_ACKs for a pending seq are collected. */
    public void onPacket(ReceivedPacket rp) {
        if (!(rp.message() instanceof Message.ControlAck a)) {
            return;
        }
        synchronized (this) {
            Pending p = pending.get(a.seq());
            if (p == null || a.command() != p.request.command()) {
                return;
            }
            if (!p.request.isBroadcast() && a.node() != p.request.target()) {
                return;
            }
            p.acks.add(a);
            if (!p.request.isBroadcast()) {
                finish(p, a.status() == Message.ControlAck.OK ? null : ControlOutcome.status(a.status()));
            }
        }
    }

    /** Commands still waiting for an answer. */
    public synchronized int pendingCount() {
        return pending.size();
    }
}
