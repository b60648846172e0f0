package org.netconsole.link.record;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.time.Instant;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.util.Locale;

/**
 * A hole in a recording: data that was received but could not be written (a full disk), as the
 * recorder marks it in the recording itself (docs/DUMP_FORMAT.md "Recording gaps"): one line
 * {@code {"gap":{...}}} in packets.jsonl where the packets are missing, and one line per hole in
 * the sidecar {@code capture.uart.gaps} for the raw capture.
 *
 * @param fileOffset byte offset in the recorded file where the missing data belongs (-1: not known)
 * @param fromMicros time of the first data missed (microseconds since the epoch, 0 unknown)
 * @param toMicros   time of the last data missed
 * @param bytes      bytes of the RelayMote stream received while the file could not be written
 * @param packets    packets not written (packets.jsonl; -1 for the raw capture)
 * @param error      why, as the operating system said it
 */
public record RecordingGap(long fileOffset, long fromMicros, long toMicros, long bytes, long packets, String error) {
    /** Made on first use, not with the record: decode of a capture names the sidecar and loads neither. */
    private static final class Lazy {
        static final JsonFactory JSON = new JsonFactory();
        static final DateTimeFormatter TIME =
                DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm:ss").withZone(ZoneId.systemDefault());
    }

    /** The key that makes a JSON line a gap record rather than a packet. */
    public static final String KEY = "gap";

    /** The sidecar that lists the holes of a raw capture file. */
    public static String sidecarName(String captureFile) {
        return captureFile + ".gaps";
    }

    /** One JSON line (no newline): {@code {"gap":{"file_offset":..,"from_us":..,...}}}. */
    public String toJsonLine() {
        StringWriter w = new StringWriter(160);
        try (JsonGenerator g = Lazy.JSON.createGenerator(w)) {
            g.writeStartObject();
            g.writeFieldName(KEY);
            write(g);
            g.writeEndObject();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return w.toString();
    }

    /** This gap as one JSON object (the value of a gap line's "gap" key). */
    public void write(JsonGenerator g) throws IOException {
        g.writeStartObject();
        if (fileOffset >= 0) {
            g.writeNumberField("file_offset", fileOffset);
        }
        g.writeNumberField("from_us", fromMicros);
        g.writeNumberField("to_us", toMicros);
        g.writeNumberField("bytes", bytes);
        if (packets >= 0) {
            g.writeNumberField("packets", packets);
        }
        g.writeStringField("error", error);
        g.writeEndObject();
    }

    /** The gap of a parsed {@code {"gap":{...}}} object, or null when {@code n} is not one. */
    public static RecordingGap fromJson(JsonNode n) {
        JsonNode g = n.get(KEY);
        if (g == null || !g.isObject() || n.size() != 1) {
            return null;
        }
        for (String k : new String[] {"from_us", "to_us", "bytes"}) {
            if (!g.path(k).isIntegralNumber() || !g.path(k).canConvertToLong()) {
                return null;
            }
        }
        return new RecordingGap(
                g.path("file_offset").asLong(-1),
                g.path("from_us").asLong(),
                g.path("to_us").asLong(),
                g.path("bytes").asLong(),
                g.path("packets").asLong(-1),
                g.path("error").asText(""));
    }

    /** One line for the user, e.g. "1,988 packets (61,234 bytes) missed 2026-12-13 10:42:01 - 10:43:05 (No space left on device)". */
    public String describe() {
        String what = packets >= 0
                ? String.format(Locale.ROOT, "%,d packets (%,d bytes)", packets, bytes)
                : String.format(Locale.ROOT, "%,d bytes", bytes);
        String where = fileOffset >= 0 ? String.format(Locale.ROOT, " at byte %,d", fileOffset) : "";
        String when = fromMicros > 0 ? " " + time(fromMicros) + " - " + time(toMicros) : "";
        return what + " missed" + where + when + (error.isEmpty() ? "" : " (" + error + ")");
    }

    private static String time(long micros) {
        return Lazy.TIME.format(Instant.ofEpochSecond(micros / 1_000_000, micros % 1_000_000 * 1000));
    }
}
