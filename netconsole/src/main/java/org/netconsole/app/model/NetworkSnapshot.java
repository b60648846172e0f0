package org.netconsole.app.model;

import java.util.List;

/** The network as of {@code nowMicros} (data time): backbone nodes by id and NavMotes heard. */
public record NetworkSnapshot(long nowMicros, List<NodeInfo> nodes, List<NavMoteInfo> navMotes) {
    public static final NetworkSnapshot EMPTY = new NetworkSnapshot(0, List.of(), List.of());

    public NetworkSnapshot {
        nodes = List.copyOf(nodes);
        navMotes = List.copyOf(navMotes);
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
