package org.netconsole.app.gui;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.app.model.NavMoteInfo;
import org.netconsole.app.model.NodeInfo;
import org.netconsole.app.session.Format;
import org.netconsole.core.msg.Message;
import org.netconsole.link.dump.PacketSummaries;

/** The Network view's details pane: what is known of the node selected, as text. */
final class NodeDetails {
    private NodeDetails() {}

    /** The details pane's text for a NetMote or the RelayMote, {@code now} the capture's time. */
    static String node(NodeInfo n, long now) {
        StringBuilder b = new StringBuilder();
        b.append(n.isRelay() ? "RelayMote " : "NetMote ").append(n.id()).append('\n');
        b.append(String.format("grid cell  col %d, row %d%n", n.gridCol(), n.gridRow()));
        b.append("state      ").append(n.stale() ? "stale (silent)" : "ok").append('\n');
        b.append("last heard ").append(Format.ago(n.lastHeardMicros(), now)).append('\n');
        b.append("interval   ")
                .append(n.intervalMicros() > 0 ? Format.duration(n.intervalMicros() / 1e6) : "--")
                .append('\n');
        b.append("telemetry  ").append(n.telemetryCount()).append(" packets\n");
        b.append("all        ").append(n.packetCount()).append(" packets\n");
        Message.Telemetry t = n.telemetry();
        if (t != null) {
            b.append("parent     ")
                    .append(t.hasParent() ? PacketSummaries.id(t.parent()) : "none")
                    .append('\n');
            b.append("hops       ").append(t.hops()).append('\n');
            b.append(String.format("RF power   0x%02X (PA_POW)%n", t.rfPower()));
            b.append(String.format("position   %.1f m E, %.1f m N%n", t.xDm() / 10.0, t.yDm() / 10.0));
            b.append("flags      ").append(flags(t)).append('\n');
            b.append("neighbours\n");
            for (Message.Neighbour nb : t.neighbours()) {
                b.append(String.format("  %-7s q %3d/255%n", PacketSummaries.id(nb.id()), nb.quality()));
            }
        } else {
            b.append("no telemetry yet (known as a parent or neighbour)\n");
        }
        return b.toString();
    }

    /** The details pane's text for the NavMote: which NetMotes hear it. */
    static String navMote(NavMoteInfo nav) {
        StringBuilder b = new StringBuilder("NavMote ")
                .append(PacketSummaries.id(nav.id()))
                .append('\n');
        b.append(nav.stale() ? "not heard by any NetMote now; last heard by\n" : "heard by\n");
        for (NavMoteInfo.Sighting s : nav.heardBy()) {
            b.append(String.format("  %-5d q %3d/255%n", s.netmote(), s.quality()));
        }
        return b.toString();
    }

    /** A telemetry packet's flags in words, "-" for none. */
    static String flags(Message.Telemetry t) {
        List<String> f = new ArrayList<>();
        if (t.flag(Message.Telemetry.FLAG_RECEIVING_DUMP)) {
            f.add("receiving dump");
        }
        if (t.flag(Message.Telemetry.FLAG_EXFILTRATING)) {
            f.add("exfiltrating");
        }
        if (t.flag(Message.Telemetry.FLAG_EEPROM_FULL)) {
            f.add("EEPROM full");
        }
        if (t.flag(Message.Telemetry.FLAG_LOW_BATTERY)) {
            f.add("low battery");
        }
        return f.isEmpty() ? "-" : String.join(", ", f);
    }
}
