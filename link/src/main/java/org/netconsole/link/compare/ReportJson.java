package org.netconsole.link.compare;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.StringWriter;
import java.io.Writer;
import java.util.List;
import java.util.Map;
import org.netconsole.core.reassembly.SeqRange;

/** The compare report as one JSON object (`compare --json`); the schema is in docs/LISTENER.md. */
public final class ReportJson {
    private static final JsonFactory JSON = new JsonFactory();

    private ReportJson() {}

    public static String toJson(CompareReport r) {
        StringWriter w = new StringWriter();
        try {
            write(r, w);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e); // a StringWriter does not fail
        }
        return w.toString();
    }

    public static void write(CompareReport r, Writer out) throws IOException {
        try (JsonGenerator g = JSON.createGenerator(out)) {
            g.writeStartObject();
            input(g, "listener", r.listenerInput());
            input(g, "relay", r.relayInput());
            g.writeArrayFieldStart("sessions");
            long downloaded = 0;
            long received = 0;
            long dups = 0;
            long mism = 0;
            for (SessionComparison s : r.sessions()) {
                session(g, s);
                downloaded += s.downloaded();
                received += s.received();
                dups += s.duplicates().size();
                mism += s.mismatched().size();
            }
            g.writeEndArray();
            g.writeObjectFieldStart("totals");
            g.writeNumberField("sessions", r.sessions().size());
            g.writeNumberField("downloaded", downloaded);
            g.writeNumberField("received", received);
            g.writeNumberField("missing", r.totalMissing());
            g.writeNumberField("duplicates", dups);
            g.writeNumberField("mismatched", mism);
            g.writeEndObject();
            g.writeNumberField("exitStatus", r.anyMissing() ? 1 : 0);
            g.writeEndObject();
        }
    }

    private static void input(JsonGenerator g, String name, CompareReport.InputSummary in) throws IOException {
        g.writeObjectFieldStart(name);
        g.writeStringField("file", in.name());
        g.writeStringField("format", in.format());
        g.writeNumberField("packets", in.packets());
        g.writeNumberField("used", in.used());
        if (in.rejectedLines() > 0) {
            g.writeNumberField("rejectedLines", in.rejectedLines());
        }
        if (!in.gaps().isEmpty()) {
            g.writeArrayFieldStart("recordingGaps");
            for (org.netconsole.link.record.RecordingGap gap : in.gaps()) {
                gap.write(g);
            }
            g.writeEndArray();
        }
        g.writeEndObject();
    }

    private static void session(JsonGenerator g, SessionComparison s) throws IOException {
        g.writeStartObject();
        g.writeNumberField("navmote", s.key().navmote());
        g.writeNumberField("session", s.key().session());
        g.writeNumberField("offered", s.offered());
        g.writeNumberField("downloaded", s.downloaded());
        g.writeNumberField("received", s.received());
        g.writeNumberField("copies", s.copies());
        ranges(g, "missing", s.missing());
        g.writeNumberField("missingCount", s.missingCount());
        g.writeNumberField("missingInferred", s.missingInferred());
        ranges(g, "missingUnattributed", s.missingUnattributed());
        longs(g, "duplicates", s.duplicates());
        g.writeObjectFieldStart("duplicateCopies");
        for (Map.Entry<Long, Integer> e : s.duplicateCopies().entrySet()) {
            g.writeNumberField(Long.toString(e.getKey()), e.getValue());
        }
        g.writeEndObject();
        longs(g, "mismatched", s.mismatched());
        g.writeArrayFieldStart("mismatches");
        for (SessionComparison.Mismatch m : s.mismatches()) {
            g.writeStartObject();
            g.writeNumberField("lineSeq", m.seq());
            g.writeStringField("sent", m.sent());
            g.writeArrayFieldStart("received");
            for (String h : m.received()) {
                g.writeString(h);
            }
            g.writeEndArray();
            g.writeArrayFieldStart("origins");
            for (int o : m.origins()) {
                g.writeNumber(o);
            }
            g.writeEndArray();
            g.writeNumberField("goodCopies", m.goodCopies());
            g.writeEndObject();
        }
        g.writeEndArray();
        g.writeNumberField("unverifiedCount", s.unverifiedCount());
        ranges(g, "unverified", s.unverified());
        ranges(g, "unheard", s.unheard());
        ranges(g, "notAcknowledged", s.notAcknowledged());
        g.writeObjectFieldStart("byNetMote");
        for (Map.Entry<Integer, SessionComparison.NetMoteBreakdown> e :
                s.byNetMote().entrySet()) {
            SessionComparison.NetMoteBreakdown b = e.getValue();
            g.writeObjectFieldStart(Integer.toString(e.getKey()));
            g.writeNumberField("acknowledged", b.acknowledged());
            g.writeNumberField("exfiltrated", b.exfiltrated());
            g.writeNumberField("missing", b.missing());
            ranges(g, "missingRanges", b.missingRanges());
            g.writeEndObject();
        }
        g.writeEndObject();
        g.writeBooleanField("listenerHeard", s.listenerHeard());
        g.writeBooleanField("relayHeard", s.relayHeard());
        g.writeEndObject();
    }

    private static void ranges(JsonGenerator g, String name, List<SeqRange> rs) throws IOException {
        g.writeArrayFieldStart(name);
        for (SeqRange r : rs) {
            g.writeStartArray();
            g.writeNumber(r.first());
            g.writeNumber(r.last());
            g.writeEndArray();
        }
        g.writeEndArray();
    }

    private static void longs(JsonGenerator g, String name, List<Long> vs) throws IOException {
        g.writeArrayFieldStart(name);
        for (long v : vs) {
            g.writeNumber(v);
        }
        g.writeEndArray();
    }
}
