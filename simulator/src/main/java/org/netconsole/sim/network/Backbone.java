package org.netconsole.sim.network;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.netconsole.sim.site.Deployment;
import org.netconsole.sim.site.Vec2;

/**
 * The backbone service's minimum-hop spanning tree from every NetMote to the RelayMote (address 0):
 * breadth-first over links within the backbone range; among equal-hop parents the strongest
 * (closest) link wins, then the lower id.
 */
public final class Backbone {
    public static final int RELAY = 0x0000;

    private final Deployment deployment;
    private final Map<Integer, Integer> parent = new HashMap<>();
    private final Map<Integer, Integer> hops = new HashMap<>();
    private final Map<Integer, List<Integer>> neighbours = new HashMap<>();

    public Backbone(Deployment deployment) {
        this.deployment = deployment;
        List<Integer> all = new ArrayList<>();
        all.add(RELAY);
        all.addAll(deployment.netmotes());
        for (int a : all) {
            List<Integer> ns = new ArrayList<>();
            for (int b : all) {
                if (a != b && position(a).distance(position(b)) <= deployment.backboneRangeM()) {
                    ns.add(b);
                }
            }
            ns.sort(Comparator.comparingDouble((Integer b) -> position(a).distance(position(b)))
                    .thenComparing(b -> b));
            neighbours.put(a, ns);
        }
        hops.put(RELAY, 0);
        Deque<Integer> queue = new ArrayDeque<>();
        queue.add(RELAY);
        while (!queue.isEmpty()) {
            int a = queue.poll();
            for (int b : neighbours.get(a)) {
                if (!hops.containsKey(b)) {
                    hops.put(b, hops.get(a) + 1);
                    queue.add(b);
                }
            }
        }
        for (int n : deployment.netmotes()) {
            if (!hops.containsKey(n)) {
                continue; // not connected: it never reaches the relay
            }
            int h = hops.get(n);
            for (int b : neighbours.get(n)) { // sorted by distance, so the first match is the strongest
                if (hops.containsKey(b) && hops.get(b) == h - 1) {
                    parent.put(n, b);
                    break;
                }
            }
        }
    }

    public Vec2 position(int node) {
        return node == RELAY ? deployment.relay() : deployment.position(node);
    }

    public boolean connected(int netmote) {
        return parent.containsKey(netmote);
    }

    /** Next hop towards the relay. */
    public int parent(int netmote) {
        Integer p = parent.get(netmote);
        if (p == null) {
            throw new IllegalArgumentException("NetMote " + netmote + " is not connected to the backbone");
        }
        return p;
    }

    /** Hops from this NetMote to the relay. */
    public int hops(int netmote) {
        return hops.getOrDefault(netmote, -1);
    }

    /** Nodes (NetMotes and the relay) within backbone range, strongest first. */
    public List<Integer> neighbours(int node) {
        return neighbours.get(node);
    }

    public Deployment deployment() {
        return deployment;
    }
}
