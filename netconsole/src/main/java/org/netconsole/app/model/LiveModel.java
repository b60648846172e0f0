package org.netconsole.app.model;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.CopyOnWriteArrayList;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus;

/**
 * The headless live model: bytes -> {@link PacketDecoder} -> packets -> network model, packet log
 * and per-session line collection. Fed on the byte source's thread through {@link ByteSink};
 * read through {@link #snapshot()}, which any thread may call (the state is guarded by this object's lock).
 */
public final class LiveModel implements ByteSink {
    /** Rates (bytes/s, packets/s) are averaged over this much data time: long enough to smooth a telemetry burst. */
    public static final long RATE_WINDOW_MICROS = 5_000_000;

    /** Receives each decoded packet; called on the thread that feeds the model, with the model's lock held. */
    public interface PacketListener {
        void onPacket(PacketRecord record);
    }

    private final NetworkModel network = new NetworkModel();
    private final Map<SessionKey, SessionCollector> sessions = new TreeMap<>();
    private final AppendOnlyLog<PacketRecord> log = new AppendOnlyLog<>();
    private final List<PacketListener> packetListeners = new CopyOnWriteArrayList<>();
    private final ArrayDeque<long[]> rateWindow = new ArrayDeque<>(); // {timeMicros, bytes, packets}
    private PacketDecoder decoder;
    private DialectChoice dialect = DialectChoice.AUTO;
    private long foreignDialect;
    private long nowMicros;
    private long generation;
    private long epoch;
    private long changes;
    private long publishedChanges = -1;
    private SourceStatus status;
    private int pendingPackets;
    private long clockChangeMicros;

    public LiveModel() {
        decoder = new PacketDecoder(this::onPacket);
    }

    public void addPacketListener(PacketListener l) {
        packetListeners.add(l);
    }

    public void removePacketListener(PacketListener l) {
        packetListeners.remove(l);
    }

    public void clearPacketListeners() {
        packetListeners.clear();
    }

    public synchronized void setDialect(DialectChoice d) {
        dialect = d;
        changes++;
    }

    /** Forgets everything (a replay seeking backwards, a new source). */
    public synchronized void reset() {
        decoder = new PacketDecoder(this::onPacket);
        network.clear();
        sessions.clear();
        log.clear();
        rateWindow.clear();
        foreignDialect = 0;
        nowMicros = 0;
        generation = 0;
        epoch++;
        changes++;
        publishedChanges = -1;
    }

    /** Called on the source's reader thread. */
    @Override
    public synchronized void onBytes(byte[] data, int off, int len, long timeMicros) {
        advance(timeMicros);
        pendingPackets = 0;
        decoder.onBytes(data, off, len, timeMicros);
        rateWindow.addLast(new long[] {timeMicros, len, pendingPackets});
        changes++;
    }

    /** Called on the source's reader thread. */
    @Override
    public synchronized void onStatus(SourceStatus s) {
        status = s;
        advance(s.timeMicros());
        if (s.state() != SourceStatus.State.CONNECTED && s.state() != SourceStatus.State.CONNECTING) {
            // nothing flows once a replay ended or a link is down: the rates say 0, not the last second's
            rateWindow.clear();
        }
        changes++;
    }

    /**
     * Moves the model's clock forward without data, so silent nodes grey out on a live link.
     * Live sources call it with the wall clock; replays do not, their clock is the data's.
     */
    public synchronized void advanceClock(long timeMicros) {
        if (timeMicros > nowMicros) {
            advance(timeMicros);
            // staleness is judged in telemetry intervals (seconds): a repaint a second is plenty
            if (timeMicros - clockChangeMicros >= 1_000_000) {
                clockChangeMicros = timeMicros;
                changes++;
            }
        }
    }

    private void advance(long timeMicros) {
        nowMicros = Math.max(nowMicros, timeMicros);
    }

    /** Whether anything changed since the last published snapshot. */
    public synchronized boolean dirty() {
        return changes != publishedChanges;
    }

    /** An immutable snapshot of the whole model. */
    public synchronized ModelSnapshot snapshot() {
        publishedChanges = changes;
        generation++;
        NetworkSnapshot net = network.snapshot(nowMicros);
        boolean exfiltrating = net.nodes().stream()
                .anyMatch(n ->
                        !n.stale() && n.telemetry() != null && n.telemetry().flag(Message.Telemetry.FLAG_EXFILTRATING));
        List<SessionSummary> ss = new ArrayList<>(sessions.size());
        for (SessionCollector c : sessions.values()) {
            // "running" needs the flag and this session's lines still coming within the rate window
            boolean running = exfiltrating && nowMicros - c.lastMicros() <= RATE_WINDOW_MICROS;
            ss.add(c.summary(running));
        }
        while (!rateWindow.isEmpty() && rateWindow.peekFirst()[0] < nowMicros - RATE_WINDOW_MICROS) {
            rateWindow.pollFirst();
        }
        long bytes = 0;
        long packets = 0;
        for (long[] r : rateWindow) {
            bytes += r[1];
            packets += r[2];
        }
        double seconds = RATE_WINDOW_MICROS / 1e6;
        return new ModelSnapshot(
                generation,
                epoch,
                nowMicros,
                decoder.frameCounters(),
                foreignDialect,
                net,
                log.view(),
                ss,
                status,
                bytes / seconds,
                packets / seconds);
    }

    /** The lines held for a session, in lineSeq order (for reconstruction off the EDT). */
    public synchronized List<Line> lines(SessionKey key) {
        SessionCollector c = sessions.get(key);
        return c == null ? List.of() : c.lines();
    }

    /** Called inside {@link #onBytes}, on the source's thread, with the lock held. */
    private void onPacket(ReceivedPacket rp) {
        if (!dialect.accepts(rp.packet().dialect())) {
            foreignDialect++;
            return;
        }
        network.onRelayForwarded(rp.timeMicros());
        int node = apply(rp.message(), rp.timeMicros());
        PacketRecord r = new PacketRecord(log.size(), rp, node);
        log.add(r);
        pendingPackets++;
        for (PacketListener l : packetListeners) {
            l.onPacket(r);
        }
    }

    /** Updates the network and sessions; returns the node the packet speaks for, or -1. */
    private int apply(Message m, long t) {
        if (m instanceof Message.Telemetry tm) {
            network.onTelemetry(tm, t);
            return tm.node();
        } else if (m instanceof Message.Exfil e) {
            network.onNodePacket(e.origin(), t);
            network.onNavMoteNamed(e.navmote());
            sessions.computeIfAbsent(new SessionKey(e.navmote(), e.session()), SessionCollector::new)
                    .add(e.lineSeq(), e.line(), t);
            return e.origin();
        } else if (m instanceof Message.NavDump d) {
            // a dump overheard by the RelayMote carries lines too
            network.onNodePacket(d.navmote(), t);
            sessions.computeIfAbsent(new SessionKey(d.navmote(), d.session()), SessionCollector::new)
                    .add(d.lineSeq(), d.line(), t);
            return d.navmote();
        } else if (m instanceof Message.NavPing p) {
            network.onNodePacket(p.navmote(), t);
            return p.navmote();
        } else if (m instanceof Message.NavPingReply r) {
            network.onNodePacket(r.netmote(), t);
            return r.netmote();
        } else if (m instanceof Message.NavDumpAck a) {
            network.onNodePacket(a.netmote(), t);
            return a.netmote();
        } else if (m instanceof Message.ControlAck a) {
            network.onNodePacket(a.node(), t);
            return a.node();
        }
        return -1;
    }
}
