package org.netconsole.link.dump;

import java.util.stream.Collectors;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;

/** One-line human summaries of messages for the packet table; ids in the paper's terms. */
public final class PacketSummaries {
    private PacketSummaries() {
    }

    public static String summary(Message m) {
        if (m instanceof Message.NavPing p) {
            return String.format("NavMote %s session %d, %d lines pending, battery %.1f V",
                    id(p.navmote()), p.session(), p.linesPending(), p.batteryDeciVolt() / 10.0);
        } else if (m instanceof Message.NavPingReply r) {
            return String.format("NetMote %s has room for %d lines, link quality %d/255",
                    id(r.netmote()), r.freeLines(), r.linkQuality());
        } else if (m instanceof Message.NavDump d) {
            return String.format("NavMote %s session %d line %d: %s", id(d.navmote()),
                    d.session(), d.lineSeq(), line(d.line()));
        } else if (m instanceof Message.NavDumpAck a) {
            return String.format("NetMote %s stored NavMote %s session %d line %d",
                    id(a.netmote()), id(a.navmote()), a.session(), a.lineSeq());
        } else if (m instanceof Message.Exfil e) {
            return String.format("NavMote %s session %d line %d from %s (%d hop%s): %s",
                    id(e.navmote()), e.session(), e.lineSeq(), id(e.origin()), e.hops(), e.hops() == 1 ? "" : "s",
                    line(e.line()));
        } else if (m instanceof Message.Telemetry t) {
            return String.format("node %s parent %s, %d hop%s, RF 0x%02X, (%.1f m, %.1f m)%s%s",
                    id(t.node()), t.hasParent() ? id(t.parent()) : "none", t.hops(), t.hops() == 1 ? "" : "s", t.rfPower(), t.xDm() / 10.0,
                    t.yDm() / 10.0, flags(t), t.neighbours().isEmpty() ? "" : ", hears " + t.neighbours().stream()
                            .map(n -> id(n.id()) + " q" + n.quality()).collect(Collectors.joining(" ")));
        } else if (m instanceof Message.Control c) {
            return String.format("to %s: command 0x%02X arg 0x%02X seq %d (%.1f m, %.1f m)",
                    id(c.target()), c.command(), c.arg(), c.seq(), c.xDm() / 10.0, c.yDm() / 10.0);
        } else if (m instanceof Message.ControlAck a) {
            String st = a.status() == 0 ? "ok" : a.status() == 1 ? "unknown command"
                    : a.status() == 2 ? "bad argument" : "status " + a.status();
            return String.format("node %s acks seq %d command 0x%02X: %s", id(a.node()), a.seq(), a.command(), st);
        } else if (m instanceof Message.Malformed x) {
            return "malformed: " + x.reason();
        }
        return m.encodePayload().length + " bytes";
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
            return String.format("header, %.2f Hz, start (%.1f m, %.1f m)", h.sampleRateHz(),
                    h.startXDm() / 10.0, h.startYDm() / 10.0);
        } else if (l instanceof Line.Sample s) {
            return String.format("%c tick %d az %d mg", s.kind(), s.tick(), s.az());
        }
        Line.Event e = (Line.Event) l;
        String what = e.code() == Line.Event.CALIBRATION_START ? "calibration start"
                : e.code() == Line.Event.CALIBRATION_END ? "calibration end" : "operator mark";
        return "event " + what + " tick " + e.tick();
    }
}
