package org.netconsole.app.io;

import com.fasterxml.jackson.core.JacksonException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.netconsole.app.model.SessionSummary;

/**
 * Reads the Listener's {@code compare --json} report (docs/LISTENER.md, "--json"). NetConsole
 * cannot depend on the listener module, so this is the format as documented, read with Jackson.
 * All lineSeq values are unwrapped; ranges are inclusive.
 */
public final class CompareReportJson {
    private static final ObjectMapper JSON = new ObjectMapper();

    private CompareReportJson() {}

    /** A malformed report: the message is one line naming the file and what is wrong. */
    public static final class BadReportException extends IOException {
        BadReportException(String message) {
            super(message);
        }
    }

    /** The lines in inclusive lineSeq ranges (the Data view's {@link SessionSummary.Range}). */
    public static long total(List<SessionSummary.Range> rs) {
        return rs.stream().mapToLong(SessionSummary.Range::count).sum();
    }

    /** One input of the compare: the listener's recording or the RelayMote's. */
    public record Input(String file, String format, long packets, long used) {}

    /** A received line whose bytes differ from what the NavMote sent. */
    public record Mismatch(long lineSeq, String sent, List<String> received, List<Integer> origins, long goodCopies) {}

    /** Where the lines of a session were stored and what reached the PC from there. */
    public record NetMoteBreakdown(
            long acknowledged, long exfiltrated, long missing, List<SessionSummary.Range> missingRanges) {}

    /** One NavMote session as the two recordings show it. */
    public record Session(
            int navmote,
            int session,
            long offered,
            long downloaded,
            long received,
            long copies,
            List<SessionSummary.Range> missing,
            long missingCount,
            long missingInferred,
            List<SessionSummary.Range> missingUnattributed,
            List<Long> duplicates,
            List<Long> mismatched,
            List<Mismatch> mismatches,
            long unverifiedCount,
            List<SessionSummary.Range> unverified,
            List<SessionSummary.Range> unheard,
            List<SessionSummary.Range> notAcknowledged,
            Map<Integer, NetMoteBreakdown> byNetMote,
            boolean listenerHeard,
            boolean relayHeard) {}

    public record Totals(
            long sessions, long downloaded, long received, long missing, long duplicates, long mismatched) {}

    /** The whole report; {@code exitStatus} 0 nothing missing, 1 lines missing. */
    public record Report(Input listener, Input relay, List<Session> sessions, Totals totals, int exitStatus) {
        public boolean anyMissing() {
            return totals.missing() > 0;
        }
    }

    public static Report read(Path file) throws IOException {
        JsonNode root;
        try {
            root = JSON.readTree(Files.readAllBytes(file));
        } catch (JacksonException e) {
            throw new BadReportException(file + ": not JSON (" + e.getOriginalMessage() + ")");
        }
        try {
            return report(root);
        } catch (IllegalArgumentException e) {
            throw new BadReportException(file + ": not a listener compare report: " + e.getMessage());
        }
    }

    /** Parses a report already read as a tree; IllegalArgumentException names the bad field. */
    public static Report report(JsonNode root) {
        if (root == null || !root.isObject()) {
            throw new IllegalArgumentException("expected one JSON object");
        }
        List<Session> sessions = new ArrayList<>();
        for (JsonNode s : array(root, "sessions")) {
            sessions.add(session(s));
        }
        JsonNode t = object(root, "totals");
        Totals totals = new Totals(
                num(t, "sessions"),
                num(t, "downloaded"),
                num(t, "received"),
                num(t, "missing"),
                num(t, "duplicates"),
                num(t, "mismatched"));
        return new Report(
                input(object(root, "listener")), input(object(root, "relay")), List.copyOf(sessions), totals, (int)
                        num(root, "exitStatus"));
    }

    private static Input input(JsonNode n) {
        return new Input(text(n, "file"), text(n, "format"), num(n, "packets"), num(n, "used"));
    }

    private static Session session(JsonNode s) {
        List<Mismatch> mismatches = new ArrayList<>();
        for (JsonNode m : array(s, "mismatches")) {
            List<String> received = new ArrayList<>();
            array(m, "received").forEach(r -> received.add(r.asText()));
            List<Integer> origins = new ArrayList<>();
            array(m, "origins").forEach(o -> origins.add(o.asInt()));
            mismatches.add(new Mismatch(
                    num(m, "lineSeq"),
                    text(m, "sent"),
                    List.copyOf(received),
                    List.copyOf(origins),
                    num(m, "goodCopies")));
        }
        Map<Integer, NetMoteBreakdown> by = new TreeMap<>();
        JsonNode b = object(s, "byNetMote");
        for (Iterator<Map.Entry<String, JsonNode>> it = b.fields(); it.hasNext(); ) {
            Map.Entry<String, JsonNode> e = it.next();
            int id;
            try {
                id = Integer.parseInt(e.getKey());
            } catch (NumberFormatException x) {
                throw new IllegalArgumentException("byNetMote key '" + e.getKey() + "' is not a SerialID");
            }
            JsonNode n = e.getValue();
            by.put(
                    id,
                    new NetMoteBreakdown(
                            num(n, "acknowledged"),
                            num(n, "exfiltrated"),
                            num(n, "missing"),
                            ranges(n, "missingRanges")));
        }
        return new Session(
                (int) num(s, "navmote"),
                (int) num(s, "session"),
                num(s, "offered"),
                num(s, "downloaded"),
                num(s, "received"),
                num(s, "copies"),
                ranges(s, "missing"),
                num(s, "missingCount"),
                num(s, "missingInferred"),
                ranges(s, "missingUnattributed"),
                longs(s, "duplicates"),
                longs(s, "mismatched"),
                List.copyOf(mismatches),
                num(s, "unverifiedCount"),
                ranges(s, "unverified"),
                ranges(s, "unheard"),
                ranges(s, "notAcknowledged"),
                java.util.Collections.unmodifiableMap(by),
                bool(s, "listenerHeard"),
                bool(s, "relayHeard"));
    }

    private static JsonNode field(JsonNode n, String name) {
        JsonNode v = n.get(name);
        if (v == null || v.isNull()) {
            throw new IllegalArgumentException("no '" + name + "'");
        }
        return v;
    }

    private static JsonNode object(JsonNode n, String name) {
        JsonNode v = field(n, name);
        if (!v.isObject()) {
            throw new IllegalArgumentException("'" + name + "' is not an object");
        }
        return v;
    }

    private static JsonNode array(JsonNode n, String name) {
        JsonNode v = field(n, name);
        if (!v.isArray()) {
            throw new IllegalArgumentException("'" + name + "' is not a list");
        }
        return v;
    }

    private static long num(JsonNode n, String name) {
        JsonNode v = field(n, name);
        if (!v.isIntegralNumber()) {
            throw new IllegalArgumentException("'" + name + "' is not a whole number");
        }
        return v.asLong();
    }

    private static String text(JsonNode n, String name) {
        JsonNode v = field(n, name);
        if (!v.isTextual()) {
            throw new IllegalArgumentException("'" + name + "' is not text");
        }
        return v.asText();
    }

    private static boolean bool(JsonNode n, String name) {
        JsonNode v = field(n, name);
        if (!v.isBoolean()) {
            throw new IllegalArgumentException("'" + name + "' is not true or false");
        }
        return v.asBoolean();
    }

    private static List<Long> longs(JsonNode n, String name) {
        List<Long> out = new ArrayList<>();
        for (JsonNode v : array(n, name)) {
            if (!v.isIntegralNumber()) {
                throw new IllegalArgumentException("'" + name + "' holds a value that is not a lineSeq");
            }
            out.add(v.asLong());
        }
        return List.copyOf(out);
    }

    private static List<SessionSummary.Range> ranges(JsonNode n, String name) {
        List<SessionSummary.Range> out = new ArrayList<>();
        for (JsonNode r : array(n, name)) {
            if (!r.isArray()
                    || r.size() != 2
                    || !r.get(0).isIntegralNumber()
                    || !r.get(1).isIntegralNumber()
                    || r.get(0).asLong() > r.get(1).asLong()) {
                throw new IllegalArgumentException("'" + name + "' holds " + r + ", not a [from, to] range");
            }
            out.add(new SessionSummary.Range(r.get(0).asLong(), r.get(1).asLong()));
        }
        return List.copyOf(out);
    }
}
