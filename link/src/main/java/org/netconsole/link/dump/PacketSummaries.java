package org.netconsole.link.dump;

import java.util.stream.Collectors;
import org.netconsole.core.msg.Field;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.LineLayout;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageType;

/**
 * One-line human summaries of messages for the packet table; ids in the paper's terms, scaled
 * values (volts, metres, hertz) by the scales and units of the layouts ({@link MessageType}).
 */
public final class PacketSummaries {
    private static final Field BATTERY = MessageType.NAV_PING.fields().get(3);

    private PacketSummaries() {}

    public static String summary(Message m) {
        if (m instanceof Message.NavPing p) {
            return String.format(
                    "NavMote %s session %d, %d lines pending, battery %.1f %s",
                    id(p.navmote()),
                    p.session(),
                    p.linesPending(),
                    BATTERY.physical(p.batteryDeciVolt()),
                    BATTERY.unit());
        } else if (m instanceof Message.NavPingReply r) {
            return String.format(
                    "NetMote %s has room for %d lines, link quality %d/255",
                    id(r.netmote()), r.freeLines(), r.linkQuality());
        } else if (m instanceof Message.NavDump d) {
            return String.format(
                    "NavMote %s session %d line %d: %s", id(d.navmote()), d.session(), d.lineSeq(), line(d.line()));
        } else if (m instanceof Message.NavDumpAck a) {
            return String.format(
                    "NetMote %s stored NavMote %s session %d line %d",
                    id(a.netmote()), id(a.navmote()), a.session(), a.lineSeq());
        } else if (m instanceof Message.Exfil e) {
            return String.format(
                    "NavMote %s session %d line %d from %s (%d hop%s): %s",
                    id(e.navmote()),
                    e.session(),
                    e.lineSeq(),
                    id(e.origin()),
                    e.hops(),
                    e.hops() == 1 ? "" : "s",
                    line(e.line()));
        } else if (m instanceof Message.Telemetry t) {
            return String.format(
                    "node %s parent %s, %d hop%s, RF 0x%02X, %s%s%s",
                    id(t.node()),
                    t.hasParent() ? id(t.parent()) : "none",
                    t.hops(),
                    t.hops() == 1 ? "" : "s",
                    t.rfPower(),
                    position(MessageType.TELEMETRY, 6, t.xDm(), t.yDm()),
                    flags(t),
                    t.neighbours().isEmpty()
                            ? ""
                            : ", hears "
                                    + t.neighbours().stream()
                                            .map(n -> id(n.id()) + " q" + n.quality())
                                            .collect(Collectors.joining(" ")));
        } else if (m instanceof Message.Control c) {
            return String.format(
                    "to %s: command 0x%02X arg 0x%02X seq %d %s",
                    id(c.target()), c.command(), c.arg(), c.seq(), position(MessageType.CONTROL, 4, c.xDm(), c.yDm()));
        } else if (m instanceof Message.ControlAck a) {
            String st = a.status() == 0
                    ? "ok"
                    : a.status() == 1 ? "unknown command" : a.status() == 2 ? "bad argument" : "status " + a.status();
            return String.format("node %s acks seq %d command 0x%02X: %s", id(a.node()), a.seq(), a.command(), st);
        } else if (m instanceof Message.Malformed x) {
            return "malformed: " + x.reason();
        }
        return m.encodePayload().length + " bytes";
    }

    /** Fields {@code i} and {@code i + 1} of {@code t}, east and north, in their unit: "(12.5 m, -3.0 m)". */
    private static String position(MessageType t, int i, int x, int y) {
        Field e = t.fields().get(i);
        Field n = t.fields().get(i + 1);
        return String.format("(%.1f %s, %.1f %s)", e.physical(x), e.unit(), n.physical(y), n.unit());
    }

    /** Node ids as the field team says them: NetMotes in decimal (SerialID), NavMotes in hex. */
    public static String id(int id) {
        if (id == 0xFFFF) {
            return "broadcast";
        }
        return (id & 0x8000) != 0 ? String.format("0x%04X", id) : Integer.toString(id);
    }

    private static String flags(Message.Telemetry t) {
        StringBuilder b = new StringBuilder();
        if (t.flag(Message.Telemetry.FLAG_RECEIVING_DUMP)) {
            b.append(", receiving dump");
        }
        if (t.flag(Message.Telemetry.FLAG_EXFILTRATING)) {
            b.append(", exfiltrating");
        }
        if (t.flag(Message.Telemetry.FLAG_EEPROM_FULL)) {
            b.append(", EEPROM full");
        }
        if (t.flag(Message.Telemetry.FLAG_LOW_BATTERY)) {
            b.append(", low battery");
        }
        return b.toString();
    }

    static String line(Line l) {
        if (l instanceof Line.Header h) {
            LineLayout hl = LineLayout.HEADER;
            return String.format(
                    "header, %.2f %s, start (%.1f %s, %.1f %s)",
                    hl.fields().get(1).physical(h.rateCentiHz()),
                    hl.fields().get(1).unit(),
                    hl.fields().get(2).physical(h.startXDm()),
                    hl.fields().get(2).unit(),
                    hl.fields().get(3).physical(h.startYDm()),
                    hl.fields().get(3).unit());
        } else if (l instanceof Line.Sample s) {
            return String.format("%c tick %d az %d mg", s.kind(), s.tick(), s.az());
        }
        Line.Event e = (Line.Event) l;
        String what = e.code() == Line.Event.CALIBRATION_START
                ? "calibration start"
                : e.code() == Line.Event.CALIBRATION_END ? "calibration end" : "operator mark";
        return "event " + what + " tick " + e.tick();
    }
}
