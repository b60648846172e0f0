package org.netconsole.app.gui;

import org.netconsole.app.model.PacketRecord;
import org.netconsole.core.msg.Message;

/**
 * Which packets the packet table shows: by type name (null = all) and by node (-1 = all; a
 * packet matches a node it speaks for, comes from or goes to). Pure, for headless tests.
 */
public record PacketFilter(String type, int node) {
    public static final PacketFilter ALL = new PacketFilter(null, -1);

    public boolean test(PacketRecord r) {
        if (type != null && !type.equals(r.typeName())) {
            return false;
        }
        if (node < 0) {
            return true;
        }
        if (r.node() == node || r.packet().dest() == node || r.packet().src() == node) {
            return true;
        }
        Message m = r.message();
        if (m instanceof Message.Exfil e) {
            return e.navmote() == node;
        }
        if (m instanceof Message.Telemetry t) {
            return t.parent() == node || t.neighbours().stream().anyMatch(n -> n.id() == node);
        }
        return false;
    }

    /** Parses "101", "0x8001" or "" (all); throws NumberFormatException with a readable message. */
    public static int parseNode(String s) {
        String t = s.trim();
        if (t.isEmpty()) {
            return -1;
        }
        int v = t.startsWith("0x") || t.startsWith("0X") ? Integer.parseInt(t.substring(2), 16) : Integer.parseInt(t);
        if (v < 0 || v > 0xFFFF) {
            throw new NumberFormatException("node " + t + " is outside 0..65535");
        }
        return v;
    }
}
