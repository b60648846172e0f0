package org.netconsole.link.heard;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.SortedMap;
import java.util.TreeMap;
import java.util.concurrent.locks.ReentrantLock;
import java.util.function.Consumer;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.link.dump.PacketSummaries;

/**
 * The listener's view of the NavMote dump: every NAV_DUMP and NAV_DUMP_ACK it hears, per
 * (navmote, session) and per line, plus what each NetMote was last heard doing. Anything else
 * heard is counted by type. Fed with {@link #accept} on the byte source's reader thread (or the
 * caller's thread for a file); every method holds one fair lock, so the GUI may read from any thread.
 */
public final class DumpTracker implements Consumer<ReceivedPacket> {

    private static final class SessionState {
        final SeqUnwrapper unwrapper = new SeqUnwrapper();
        final LineTable lines = new LineTable();
        long transmissions;
        long lastDumpSeq = -1; // the session's latest packet heard was a NAV_DUMP of this line (-1: not one)
        long settledUpTo = -1; // a NAV_PING with nothing pending came after this line
        int linesPending = -1;
        int battery = -1;

        /** No ack heard, but the NavMote behaved as if it got one (see {@link HeardLine#settled}). */
        boolean settled(long seq) {
            return !lines.acked(seq)
                    && (seq <= settledUpTo
                            || seq == lines.maxSeq() && lines.transmissions(seq) == 1 && lastDumpSeq == seq);
        }

        HeardSession view() {
            LineTable t = lines;
            return new HeardSession() {
                @Override
                public boolean isEmpty() {
                    return t.isEmpty();
                }

                @Override
                public long lastSeq() {
                    return t.maxSeq();
                }

                @Override
                public HeardLine get(long seq) {
                    return t.present(seq) ? t.line(seq, settled(seq)) : null;
                }

                @Override
                public HeardLine before(long seq) {
                    long b = t.before(seq);
                    return b < 0 ? null : t.line(b, settled(b));
                }

                @Override
                public HeardLine after(long seq) {
                    long a = t.after(seq);
                    return a < 0 ? null : t.line(a, settled(a));
                }

                @Override
                public void forEach(java.util.function.Consumer<HeardLine> each) {
                    t.forEachSeq(q -> each.accept(t.line(q, settled(q))));
                }
            };
        }
    }

    private static final class NetMoteState {
        String activity = "";
        long micros;
        long offset;
        int rfPower = -1;
        long packets;
        long linesStored;
        int xDm = NetMoteActivity.NO_POSITION;
        int yDm = NetMoteActivity.NO_POSITION;
    }

    private final Map<SessionKey, SessionState> sessions = new TreeMap<>();
    private final Map<Integer, NetMoteState> netmotes = new TreeMap<>();
    private final Map<String, Long> packetsByType = new TreeMap<>();
    private long packets;
    private long changes;
    /**
     * Fair: the reader thread takes it for every packet, and an unfair lock let a full-speed replay keep
     * the EDT's refresh waiting for most of a second (the GUI tests' EDT watchdog saw 870 ms).
     */
    private final ReentrantLock lock = new ReentrantLock(true);

    @Override
    public void accept(ReceivedPacket p) {
        lock.lock();
        try {
            packets++;
            changes++;
            Message m = p.message();
            String type = m.typeName() != null
                    ? m.typeName()
                    : m instanceof Message.Malformed ? "malformed" : String.format("AM 0x%02X", m.am());
            packetsByType.merge(type, 1L, Long::sum);
            if (m instanceof Message.NavDump d) {
                SessionState s = session(d.navmote(), d.session());
                long seq = s.unwrapper.unwrap(d.lineSeq(), d.line().tick());
                s.lines.dump(seq, d.line().encode(), p.packet().dest());
                s.lastDumpSeq = seq;
                s.transmissions++;
                if (isNetMote(p.packet().dest())) {
                    // the NavMote chose this NetMote: it answered a ping and has room
                    netmote(p.packet().dest(), p, "receiving " + sessionLabel(d.navmote(), d.session()));
                }
            } else if (m instanceof Message.NavDumpAck a) {
                SessionState s = session(a.navmote(), a.session());
                long seq = s.unwrapper.unwrap(a.lineSeq());
                int before = s.lines.ack(seq, a.netmote());
                s.lastDumpSeq = -1;
                NetMoteState n =
                        netmote(a.netmote(), p, "stored line " + seq + " of " + sessionLabel(a.navmote(), a.session()));
                if (n != null && before == 0) {
                    n.linesStored++;
                }
            } else if (m instanceof Message.NavPing ping) {
                SessionState s = session(ping.navmote(), ping.session());
                s.linesPending = ping.linesPending();
                s.battery = ping.batteryDeciVolt();
                s.lastDumpSeq = -1;
                if (ping.linesPending() == 0 && !s.lines.isEmpty()) {
                    s.settledUpTo = s.lines.maxSeq(); // every line sent so far was acknowledged by someone
                }
            } else if (m instanceof Message.NavPingReply r) {
                netmote(r.netmote(), p, "offered room for " + r.freeLines() + " lines");
            } else if (m instanceof Message.Exfil e) {
                netmote(e.origin(), p, "exfiltrating " + sessionLabel(e.navmote(), e.session()));
            } else if (m instanceof Message.Telemetry t) {
                NetMoteState n = netmote(
                        t.node(),
                        p,
                        t.flag(Message.Telemetry.FLAG_RECEIVING_DUMP)
                                ? "telemetry: receiving dump"
                                : t.flag(Message.Telemetry.FLAG_EXFILTRATING)
                                        ? "telemetry: exfiltrating"
                                        : "telemetry");
                if (n != null) {
                    n.rfPower = t.rfPower();
                    n.xDm = t.xDm();
                    n.yDm = t.yDm();
                }
            } else if (m instanceof Message.ControlAck a) {
                String cmd = switch (a.command()) {
                    case Message.Control.RESTART -> "RESTART";
                    case Message.Control.SET_RF_POWER -> "SET_RF_POWER";
                    case Message.Control.NAV_RESET -> "NAV_RESET";
                    case Message.Control.TELEMETRY_INTERVAL -> "TELEMETRY_INTERVAL";
                    default -> String.format("command 0x%02X", a.command());
                };
                netmote(
                        a.node(),
                        p,
                        "acknowledged " + cmd
                                + (a.status() == Message.ControlAck.OK
                                        ? ""
                                        : a.status() == Message.ControlAck.UNKNOWN_COMMAND
                                                ? " (unknown command)"
                                                : a.status() == Message.ControlAck.BAD_ARGUMENT
                                                        ? " (bad argument)"
                                                        : " (status " + a.status() + ")"));
            }
        } finally {
            lock.unlock();
        }
    }

    /** The controls tell us when a SET_RF_POWER was acknowledged, so the map shows the new power at once. */
    public void noteRfPower(int node, int paPow) {
        lock.lock();
        try {
            NetMoteState n = netmotes.computeIfAbsent(node, k -> new NetMoteState());
            n.rfPower = paPow;
            changes++;
        } finally {
            lock.unlock();
        }
    }

    private static boolean isNetMote(int id) {
        return id >= 1 && id <= 9999;
    }

    private static String sessionLabel(int navmote, int session) {
        return PacketSummaries.id(navmote) + "/" + session;
    }

    private SessionState session(int navmote, int session) {
        return sessions.computeIfAbsent(new SessionKey(navmote, session), k -> new SessionState());
    }

    private NetMoteState netmote(int id, ReceivedPacket p, String activity) {
        if (!isNetMote(id)) {
            return null;
        }
        NetMoteState n = netmotes.computeIfAbsent(id, k -> new NetMoteState());
        n.activity = activity;
        n.micros = p.timeMicros();
        n.offset = p.offset();
        n.packets++;
        return n;
    }

    /** Increments with every change; lets a view skip work when nothing moved. */
    public long changes() {
        lock.lock();
        try {
            return changes;
        } finally {
            lock.unlock();
        }
    }

    public long packets() {
        lock.lock();
        try {
            return packets;
        } finally {
            lock.unlock();
        }
    }

    public Map<String, Long> packetsByType() {
        lock.lock();
        try {
            return Map.copyOf(packetsByType);
        } finally {
            lock.unlock();
        }
    }

    public List<SessionStats> sessionStats() {
        lock.lock();
        try {
            List<SessionStats> out = new ArrayList<>();
            for (Map.Entry<SessionKey, SessionState> e : sessions.entrySet()) {
                SessionState s = e.getValue();
                LineTable t = s.lines;
                long offered = 0;
                long retrans = 0;
                long acked = 0;
                long unacked = 0;
                Map<Integer, Long> byNetMote = new HashMap<>();
                long[] c = new long[4]; // offered, retransmitted, acknowledged, unacknowledged
                t.forEachSeq(q -> {
                    int tx = t.transmissions(q);
                    boolean ack = t.acked(q);
                    if (tx > 0) {
                        c[0]++;
                        c[1] += tx > 1 ? 1 : 0;
                        c[3] += ack ? 0 : 1;
                    }
                    if (ack) {
                        c[2]++;
                        for (Integer n : t.ackers(q)) {
                            byNetMote.merge(n, 1L, Long::sum);
                        }
                    }
                });
                offered = c[0];
                retrans = c[1];
                acked = c[2];
                unacked = c[3];
                out.add(new SessionStats(
                        e.getKey(),
                        offered,
                        s.transmissions,
                        retrans,
                        acked,
                        unacked,
                        byNetMote,
                        t.minSeq(),
                        t.maxSeq(),
                        s.linesPending,
                        s.battery));
            }
            return out;
        } finally {
            lock.unlock();
        }
    }

    /** Every line heard, per session, in lineSeq order: a copy, for a view of a live recording. */
    public Map<SessionKey, SortedMap<Long, HeardLine>> lines() {
        lock.lock();
        try {
            Map<SessionKey, SortedMap<Long, HeardLine>> out = new TreeMap<>();
            for (Map.Entry<SessionKey, SessionState> e : sessions.entrySet()) {
                TreeMap<Long, HeardLine> m = new TreeMap<>();
                e.getValue().view().forEach(l -> m.put(l.seq(), l));
                out.put(e.getKey(), Collections.unmodifiableSortedMap(m));
            }
            return out;
        } finally {
            lock.unlock();
        }
    }

    /**
     * Every session heard, as views that make each {@link HeardLine} when asked: memory in proportion
     * to the lines heard, not to a copy of them. For a finished recording (the compare, the CLI), not
     * while packets still arrive.
     */
    public Map<SessionKey, HeardSession> sessions() {
        lock.lock();
        try {
            Map<SessionKey, HeardSession> out = new TreeMap<>();
            sessions.forEach((k, s) -> out.put(k, s.view()));
            return out;
        } finally {
            lock.unlock();
        }
    }

    public List<NetMoteActivity> netmotes() {
        lock.lock();
        try {
            List<NetMoteActivity> out = new ArrayList<>();
            netmotes.forEach((id, n) -> out.add(new NetMoteActivity(
                    id, n.activity, n.micros, n.offset, n.rfPower, n.packets, n.linesStored, n.xDm, n.yDm)));
            return out;
        } finally {
            lock.unlock();
        }
    }
}
