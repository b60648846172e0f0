package org.netconsole.app.model;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.netconsole.core.msg.Message;

/**
 * The network as TELEMETRY describes it: nodes, their parents, hops and neighbours, and the
 * NavMotes they hear. Mutable and confined to the thread that feeds the model; {@link #snapshot}
 * gives an immutable copy.
 */
final class NetworkModel {
    /**
     * A node is stale once it has been silent for this many of its own telemetry intervals: one
     * missed report is ordinary loss on a multi-hop path, three in a row mean it is gone or cut off.
     */
    static final int STALE_INTERVALS = 3;

    private static final int INTERVAL_HISTORY = 9;

    private final Map<Integer, NodeState> nodes = new TreeMap<>();
    private final Map<Integer, Long> navLastHeard = new TreeMap<>();
    /** Per NavMote, the NetMotes that listed it in their latest telemetry that did: where it was last. */
    private final Map<Integer, Map<Integer, NavMoteInfo.Sighting>> navLastSeen = new TreeMap<>();

    private static final class NodeState {
        final int id;
        Message.Telemetry telemetry;
        long lastHeard = -1;
        long lastTelemetry = -1;
        long telemetryCount;
        long packetCount;
        final long[] intervals = new long[INTERVAL_HISTORY];
        int intervalCount;

        NodeState(int id) {
            this.id = id;
        }

        long medianInterval() {
            int n = Math.min(intervalCount, INTERVAL_HISTORY);
            if (n == 0) {
                return -1;
            }
            long[] c = Arrays.copyOf(intervals, n);
            Arrays.sort(c);
            return c[n / 2];
        }
    }

    private NodeState node(int id) {
        return nodes.computeIfAbsent(id, NodeState::new);
    }

    void onTelemetry(Message.Telemetry t, long timeMicros) {
        NodeState s = node(t.node());
        if (s.lastTelemetry >= 0 && timeMicros > s.lastTelemetry) {
            s.intervals[s.intervalCount++ % INTERVAL_HISTORY] = timeMicros - s.lastTelemetry;
        }
        s.telemetry = t;
        s.lastTelemetry = timeMicros;
        s.telemetryCount++;
        heard(s, timeMicros);
        if (t.hasParent()) {
            node(t.parent()); // known to exist even before it reports itself
        }
        for (Message.Neighbour n : t.neighbours()) {
            if (n.isNavMote()) {
                navLastHeard.merge(n.id(), timeMicros, Math::max);
                navLastSeen
                        .computeIfAbsent(n.id(), k -> new TreeMap<>())
                        .put(t.node(), new NavMoteInfo.Sighting(t.node(), n.quality(), timeMicros));
            } else {
                node(n.id());
            }
        }
    }

    /** A packet that speaks for backbone node {@code id} (an EXFIL origin, an ack). */
    void onNodePacket(int id, long timeMicros) {
        if ((id & 0x8000) != 0) {
            navLastHeard.merge(id, timeMicros, Math::max);
            return;
        }
        heard(node(id), timeMicros);
    }

    /** Every packet on the UART came through the RelayMote: it is alive whenever anything arrives. */
    void onRelayForwarded(long timeMicros) {
        NodeState relay = node(0);
        relay.lastHeard = Math.max(relay.lastHeard, timeMicros);
        relay.packetCount++;
    }

    /** A NavMote named in a packet (EXFIL of its lines, a ping the RelayMote overheard). */
    void onNavMoteNamed(int id) {
        navLastHeard.putIfAbsent(id, -1L);
    }

    private static void heard(NodeState s, long timeMicros) {
        s.packetCount++;
        s.lastHeard = Math.max(s.lastHeard, timeMicros);
    }

    void clear() {
        nodes.clear();
        navLastHeard.clear();
        navLastSeen.clear();
    }

    NetworkSnapshot snapshot(long nowMicros) {
        long networkInterval = networkMedianInterval();
        List<NodeInfo> out = new ArrayList<>(nodes.size());
        for (NodeState s : nodes.values()) {
            long interval = s.medianInterval() > 0 ? s.medianInterval() : networkInterval;
            boolean stale = s.lastHeard < 0 || (interval > 0 && nowMicros - s.lastHeard > STALE_INTERVALS * interval);
            out.add(new NodeInfo(
                    s.id, s.telemetry, s.lastHeard, s.telemetryCount, s.packetCount, s.medianInterval(), stale));
        }
        List<NavMoteInfo> navs = new ArrayList<>();
        for (Map.Entry<Integer, Long> e : navLastHeard.entrySet()) {
            List<NavMoteInfo.Sighting> heardBy = new ArrayList<>();
            for (NodeInfo n : out) {
                if (n.stale() || n.telemetry() == null) {
                    continue;
                }
                for (Message.Neighbour nb : n.telemetry().neighbours()) {
                    if (nb.id() == e.getKey()) {
                        heardBy.add(new NavMoteInfo.Sighting(n.id(), nb.quality(), n.lastHeardMicros()));
                    }
                }
            }
            boolean stale = heardBy.isEmpty();
            if (stale) {
                // place it where it was last heard: the most recent sightings, by the latest reporting time
                Map<Integer, NavMoteInfo.Sighting> seen = navLastSeen.getOrDefault(e.getKey(), Map.of());
                long latest = seen.values().stream()
                        .mapToLong(NavMoteInfo.Sighting::timeMicros)
                        .max()
                        .orElse(-1);
                for (NavMoteInfo.Sighting s : seen.values()) {
                    if (latest - s.timeMicros() <= Math.max(0, networkInterval)) {
                        heardBy.add(s);
                    }
                }
            }
            navs.add(new NavMoteInfo(e.getKey(), heardBy, e.getValue(), stale));
        }
        long[] offsets = nodes.values().stream()
                .filter(s -> s.telemetry != null)
                .mapToLong(s -> s.lastTelemetry - s.telemetry.globalTimeMs() * 1000)
                .sorted()
                .toArray();
        long offset = offsets.length == 0 ? Long.MIN_VALUE : offsets[offsets.length / 2];
        return new NetworkSnapshot(nowMicros, out, navs, offset);
    }

    /** Median of the nodes' telemetry intervals: the fallback for a node heard only once. */
    private long networkMedianInterval() {
        long[] all = nodes.values().stream()
                .mapToLong(NodeState::medianInterval)
                .filter(v -> v > 0)
                .sorted()
                .toArray();
        return all.length == 0 ? -1 : all[all.length / 2];
    }
}
