package org.netconsole.link.heard;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.StringWriter;
import java.util.Map;
import java.util.TreeMap;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.dump.PacketSummaries;

/** Per-session dump statistics as text (for people) or one JSON object (for tools). */
public final class StatsFormat {
    private StatsFormat() {}

    public static String text(DumpTracker t) {
        StringBuilder b = new StringBuilder();
        b.append(Plural.of(t.packets(), "packet")).append(" heard:");
        new TreeMap<>(t.packetsByType())
                .forEach((k, v) -> b.append(' ').append(k).append(' ').append(v));
        b.append(System.lineSeparator());
        for (SessionStats s : t.sessionStats()) {
            b.append(String.format(
                    "NavMote %s session %d: offered %s (%d NAV_DUMP, %d retransmitted),"
                            + " acknowledged %d, not acknowledged %d, lineSeq %d..%d%s%n",
                    PacketSummaries.id(s.key().navmote()),
                    s.key().session(),
                    Plural.of(s.offered(), "line"),
                    s.transmissions(),
                    s.retransmitted(),
                    s.acknowledged(),
                    s.unacknowledged(),
                    s.firstSeq(),
                    s.lastSeq(),
                    s.linesPending() >= 0
                            ? ", " + Plural.of(s.linesPending(), "line") + " pending at its last ping"
                            : ""));
            if (!s.ackedByNetMote().isEmpty()) {
                b.append("  acknowledged by");
                new TreeMap<>(s.ackedByNetMote())
                        .forEach((n, c) -> b.append(String.format(" NetMote %d: %s;", n, Plural.of(c, "line"))));
                b.setLength(b.length() - 1);
                b.append(System.lineSeparator());
            }
        }
        return b.toString();
    }

    /** One CSV row per line heard, per session, in lineSeq order: who was sent it and who acknowledged it. */
    public static void linesCsv(DumpTracker t, java.io.PrintWriter out) {
        out.println("navmote,session,lineSeq,tick,kind,transmissions,sentTo,ackedBy");
        t.sessions().forEach((key, lines) -> {
            lines.forEach(l -> {
                out.printf(
                        "%s,%d,%d,%s,%s,%d,%s,%s%n",
                        PacketSummaries.id(key.navmote()),
                        key.session(),
                        l.seq(),
                        l.tick() < 0 ? "" : Integer.toString(l.tick()),
                        l.bytes() == null ? "" : String.valueOf((char) l.bytes()[0]),
                        l.transmissions(),
                        join(l.destinations()),
                        join(l.ackedBy().keySet()));
            });
        });
        out.flush();
    }

    private static String join(java.util.Collection<Integer> ids) {
        return ids.stream().map(PacketSummaries::id).collect(java.util.stream.Collectors.joining(";"));
    }

    public static String json(DumpTracker t) {
        return json(t, java.util.List.of());
    }

    /** With the holes the recorder marked in the input ({@code recordingGaps}, only when there are some). */
    public static String json(DumpTracker t, java.util.List<org.netconsole.link.record.RecordingGap> gaps) {
        StringWriter w = new StringWriter();
        try (JsonGenerator g = new JsonFactory().createGenerator(w)) {
            g.writeStartObject();
            g.writeNumberField("packets", t.packets());
            g.writeObjectFieldStart("packetsByType");
            for (Map.Entry<String, Long> e : new TreeMap<>(t.packetsByType()).entrySet()) {
                g.writeNumberField(e.getKey(), e.getValue());
            }
            g.writeEndObject();
            g.writeArrayFieldStart("sessions");
            for (SessionStats s : t.sessionStats()) {
                g.writeStartObject();
                g.writeNumberField("navmote", s.key().navmote());
                g.writeNumberField("session", s.key().session());
                g.writeNumberField("offered", s.offered());
                g.writeNumberField("transmissions", s.transmissions());
                g.writeNumberField("retransmitted", s.retransmitted());
                g.writeNumberField("acknowledged", s.acknowledged());
                g.writeNumberField("unacknowledged", s.unacknowledged());
                g.writeNumberField("firstSeq", s.firstSeq());
                g.writeNumberField("lastSeq", s.lastSeq());
                g.writeNumberField("linesPending", s.linesPending());
                g.writeObjectFieldStart("ackedByNetMote");
                for (Map.Entry<Integer, Long> e : new TreeMap<>(s.ackedByNetMote()).entrySet()) {
                    g.writeNumberField(Integer.toString(e.getKey()), e.getValue());
                }
                g.writeEndObject();
                g.writeEndObject();
            }
            g.writeEndArray();
            if (!gaps.isEmpty()) {
                g.writeArrayFieldStart("recordingGaps");
                for (org.netconsole.link.record.RecordingGap gap : gaps) {
                    gap.write(g);
                }
                g.writeEndArray();
            }
            g.writeEndObject();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        return w.toString();
    }
}
