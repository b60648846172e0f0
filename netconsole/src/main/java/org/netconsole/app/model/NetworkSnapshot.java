package org.netconsole.app.model;

import java.util.List;

/**
 * The network as of {@code nowMicros} (data time): backbone nodes by id and NavMotes heard.
 *
 * @param globalOffsetMicros data time minus the network's global time (TELEMETRY globalTimeMs), the median
 *                           over the nodes' latest telemetry; {@link Long#MIN_VALUE} before any telemetry.
 *                           Turns a session header's sessionStartGlobalMs into a wall-clock time.
 */
public record NetworkSnapshot(
        long nowMicros, List<NodeInfo> nodes, List<NavMoteInfo> navMotes, long globalOffsetMicros) {
    public static final NetworkSnapshot EMPTY = new NetworkSnapshot(0, List.of(), List.of(), Long.MIN_VALUE);

    public NetworkSnapshot {
        nodes = List.copyOf(nodes);
        navMotes = List.copyOf(navMotes);
    }

    public boolean hasGlobalOffset() {
        return globalOffsetMicros != Long.MIN_VALUE;
    }

    public NodeInfo node(int id) {
        for (NodeInfo n : nodes) {
            if (n.id() == id) {
                return n;
            }
        }
        return null;
    }
}
