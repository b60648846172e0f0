package org.netconsole.sim.network;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.Rng;

/**
 * Exfil and telemetry over the backbone to the RelayMote. Every link is a FIFO that forwards one
 * packet per line time (the paper observed about 400 lines per minute per link on MICA2 motes);
 * a NetMote streams its EEPROM in write order, but only once its dump has stopped (the coordinator
 * keeps Dump and Exfil mutually exclusive), so EXFIL arrives ordered per NetMote and interleaved
 * between NetMotes. Each hop may lose or duplicate a packet. TELEMETRY from every NetMote shares
 * the links.
 */
public final class ExfilSimulator {
    /** 400 lines per minute per link. */
    public static final double LINK_SERVICE_S = 60.0 / 400;
    /** Quiet time after the last dump packet before the NetMote starts (or resumes) exfil. */
    public static final double DUMP_QUIET_S = 3.0;
    /** Telemetry period of every NetMote (PROTOCOL.md CONTROL TELEMETRY_INTERVAL, default). */
    public static final double TELEMETRY_INTERVAL_S = 30.0;
    /** Telemetry runs this long before the session starts and after the last line arrives. */
    public static final double TELEMETRY_MARGIN_S = 60.0;
    /** CC1000 PA_POW 0x0F = 0 dBm. */
    public static final int RF_POWER = 0x0F;

    private ExfilSimulator() {}

    private record Item(double t, long order, int node, Message message, int lineIndex, boolean own) {}

    /**
     * @param navmote         the NavMote id, reported as a neighbour by NetMotes that heard it
     * @param globalAtZeroMs  the network clock at session time 0
     */
    public static List<RelayArrival> run(
            Map<Integer, List<StoredLine>> stores,
            DumpResult dump,
            Backbone backbone,
            int navmote,
            int session,
            long globalAtZeroMs,
            LossProfile profile,
            Rng rng) {
        PriorityQueue<Item> pq =
                new PriorityQueue<>(Comparator.comparingDouble(Item::t).thenComparingLong(Item::order));
        long[] order = {0};
        Map<Integer, List<double[]>> busy = new HashMap<>();
        for (int n : backbone.deployment().netmotes()) {
            busy.put(n, busyIntervals(dump.dumpTimes().get(n)));
        }
        int inFlight = 0;
        Map<Integer, Double> lastOwnDeparture = new HashMap<>();
        // A NetMote reads its EEPROM line by line as it sends, so its own next line joins the uplink
        // only when the previous one has gone: forwarded lines get their turn in between.
        Map<Integer, ArrayDeque<Item>> own = new HashMap<>();
        for (Map.Entry<Integer, List<StoredLine>> e : stores.entrySet()) {
            int n = e.getKey();
            if (!backbone.connected(n)) {
                continue;
            }
            ArrayDeque<Item> q = new ArrayDeque<>();
            for (StoredLine s : e.getValue()) {
                double avail = quietAfter(busy.get(n), s.storedT());
                Message m = new Message.Exfil(n, navmote, session, 0, s.index() & 0xFFFF, Line.decode(s.bytes()));
                q.add(new Item(avail, order[0]++, n, m, s.index(), true));
                inFlight++;
            }
            own.put(n, q);
            if (!q.isEmpty()) {
                pq.add(q.poll());
            }
        }
        // Telemetry generation events: message == null means "make a TELEMETRY now".
        Map<Integer, Integer> seq = new HashMap<>();
        // The clock synchronisation service keeps NetMote clocks within a few milliseconds.
        Map<Integer, Long> clockError = new HashMap<>();
        double firstT = -TELEMETRY_MARGIN_S;
        for (int n : backbone.deployment().netmotes()) {
            if (backbone.connected(n)) {
                pq.add(new Item(firstT + rng.uniform(0, TELEMETRY_INTERVAL_S), order[0]++, n, null, -1, true));
                seq.put(n, rng.nextInt(0, 1000));
                clockError.put(n, (long) rng.nextInt(-5, 6));
            }
        }
        Map<Integer, Double> linkFree = new HashMap<>();
        List<RelayArrival> out = new ArrayList<>();
        double lastLineT = 0;
        while (!pq.isEmpty()) {
            Item it = pq.poll();
            int n = it.node();
            Message m = it.message();
            if (m == null) {
                if (inFlight == 0 && it.t() > lastLineT + TELEMETRY_MARGIN_S) {
                    continue; // this NetMote's telemetry stops once everything is out
                }
                int s = seq.merge(n, 1, Integer::sum) & 0xFFFF;
                boolean eepromFull = stores.getOrDefault(n, List.of()).size() >= DumpSimulator.EEPROM_LINES;
                m = telemetry(
                        n,
                        s,
                        it.t(),
                        backbone,
                        dump,
                        navmote,
                        globalAtZeroMs + clockError.get(n),
                        lastOwnDeparture.getOrDefault(n, Double.NEGATIVE_INFINITY) > it.t(),
                        eepromFull);
                pq.add(new Item(it.t() + TELEMETRY_INTERVAL_S, order[0]++, n, null, -1, true));
            }
            double start = Math.max(it.t(), linkFree.getOrDefault(n, Double.NEGATIVE_INFINITY));
            start = quietAfter(busy.get(n), start);
            double dep = start + LINK_SERVICE_S * rng.uniform(0.8, 1.2);
            linkFree.put(n, dep);
            if (it.own() && it.lineIndex() >= 0) {
                lastOwnDeparture.put(n, dep);
                Item nextOwn = own.get(n).poll();
                if (nextOwn != null) {
                    pq.add(new Item(
                            Math.max(dep, nextOwn.t()),
                            nextOwn.order(),
                            n,
                            nextOwn.message(),
                            nextOwn.lineIndex(),
                            true));
                }
            }
            if (m instanceof Message.Exfil x) {
                m = new Message.Exfil(x.origin(), x.navmote(), x.session(), x.hops() + 1, x.lineSeq(), x.line());
            }
            boolean isLine = it.lineIndex() >= 0;
            if (rng.chance(profile.exfilLossPerHop())) {
                if (isLine) {
                    inFlight--;
                }
                continue;
            }
            int copies = rng.chance(profile.exfilDupPerHop()) ? 2 : 1;
            int parent = backbone.parent(n);
            if (isLine) {
                inFlight += copies - 1;
            }
            for (int c = 0; c < copies; c++) {
                double arrive = dep + 0.005 + c * LINK_SERVICE_S;
                if (parent == Backbone.RELAY) {
                    out.add(new RelayArrival(arrive, n, m, it.lineIndex()));
                    if (isLine) {
                        inFlight--;
                        lastLineT = Math.max(lastLineT, arrive);
                    }
                } else {
                    pq.add(new Item(arrive, order[0]++, parent, m, it.lineIndex(), false));
                }
            }
        }
        out.sort(Comparator.comparingDouble(RelayArrival::t));
        return out;
    }

    private static Message.Telemetry telemetry(
            int n,
            int seq,
            double t,
            Backbone backbone,
            DumpResult dump,
            int navmote,
            long globalAtZeroMs,
            boolean exfiltrating,
            boolean eepromFull) {
        int flags = eepromFull ? Message.Telemetry.FLAG_EEPROM_FULL : 0;
        double from = t - TELEMETRY_INTERVAL_S;
        boolean dumping = dump.dumpTimes().get(n).stream().anyMatch(x -> x > from && x <= t);
        if (dumping) {
            flags |= Message.Telemetry.FLAG_RECEIVING_DUMP;
        }
        if (exfiltrating) {
            flags |= Message.Telemetry.FLAG_EXFILTRATING;
        }
        List<Message.Neighbour> ns = new ArrayList<>();
        double navQ = 0;
        for (double[] h : dump.heard().get(n)) {
            if (h[0] > from && h[0] <= t) {
                navQ = Math.max(navQ, h[1]);
            }
        }
        if (navQ > 0) {
            ns.add(new Message.Neighbour(navmote, Radio.qualityByte(navQ)));
        }
        int parent = backbone.parent(n);
        double range = backbone.deployment().backboneRangeM();
        ns.add(new Message.Neighbour(
                parent,
                Radio.qualityByte(Radio.quality(backbone.position(n).distance(backbone.position(parent)), range))));
        for (int b : backbone.neighbours(n)) {
            if (ns.size() >= Message.Telemetry.MAX_NEIGHBOURS) {
                break;
            }
            if (b != parent) {
                ns.add(new Message.Neighbour(
                        b,
                        Radio.qualityByte(Radio.quality(backbone.position(n).distance(backbone.position(b)), range))));
            }
        }
        var pos = backbone.position(n);
        long global = Math.max(0, globalAtZeroMs + Math.round(t * 1000)) & 0xFFFFFFFFL;
        return new Message.Telemetry(
                n,
                parent,
                backbone.hops(n),
                RF_POWER,
                seq,
                global,
                (int) Math.round(pos.east() * 10),
                (int) Math.round(pos.north() * 10),
                flags,
                ns);
    }

    /** Merges dump receptions into busy intervals [first, last + quiet]. */
    private static List<double[]> busyIntervals(List<Double> times) {
        List<double[]> out = new ArrayList<>();
        for (double t : times) {
            if (!out.isEmpty() && t <= out.get(out.size() - 1)[1]) {
                out.get(out.size() - 1)[1] = t + DUMP_QUIET_S;
            } else {
                out.add(new double[] {t, t + DUMP_QUIET_S});
            }
        }
        return out;
    }

    /** The first time at or after t outside the busy intervals. */
    private static double quietAfter(List<double[]> busy, double t) {
        for (double[] b : busy) {
            if (t >= b[0] && t < b[1]) {
                return b[1];
            }
        }
        return t;
    }
}
