package org.netconsole.sim.site;

import java.util.List;

/**
 * Where the NetMotes and the RelayMote stand. NetMotes are named by SerialID and sit on the
 * {@link NetMoteGrid}; the RelayMote (address 0x0000) is at {@code relay}.
 *
 * @param backboneRangeM NetMote-to-NetMote radio range used to build the backbone tree
 * @param dumpRangeM     NavMote-to-NetMote range (a waist-worn mote is shadowed by the body)
 */
public record Deployment(
        NetMoteGrid grid, List<Integer> netmotes, Vec2 relay, double backboneRangeM, double dumpRangeM) {
    public Deployment {
        netmotes = List.copyOf(netmotes);
        if (netmotes.isEmpty()) {
            throw new IllegalArgumentException("a deployment needs NetMotes");
        }
        for (int id : netmotes) {
            NetMoteGrid.serialId(NetMoteGrid.col(id), NetMoteGrid.row(id));
        }
    }

    public Vec2 position(int netmote) {
        return grid.position(netmote);
    }
}
