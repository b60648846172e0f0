package org.netconsole.maps.export;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.text.AsciiBytes;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * The GeoJSON's per-point arrays written as bytes past the generator (and the positions in two halves) are what
 * Jackson's generator writes value by value: {@link ByGenerator} is the writer as it was, every value through it.
 */
class GeoJsonLayoutTest {
    @Test
    void theArraysPastTheGeneratorAreItsBytes() throws Exception {
        List<ExportTrack> tracks = new ArrayList<>();
        for (LocalTangentPlane anchor : new LocalTangentPlane[] {null, ExportTest.ANCHOR}) {
            tracks.add(ExportTest.track(anchor));
            tracks.add(ExportTest.disturbedTrack(anchor));
            tracks.add(new ExportTrack("one", ExportTest.START, List.of(new TrackPoint(0, 1.5, -2.25, false)), anchor));
            tracks.add(new ExportTrack(
                    "two",
                    ExportTest.START,
                    List.of(new TrackPoint(0, 0, 0, false), new TrackPoint(0.6, -0.0004, 0.7, true, true, true)),
                    anchor));
            tracks.add(longWalk(anchor));
        }
        for (ExportTrack t : tracks) {
            byte[] reference = ByGenerator.bytes(t);
            for (int split : new int[] {Integer.MAX_VALUE, 2, 3, t.size()}) {
                ByteArrayOutputStream out = new ByteArrayOutputStream();
                GeoJsonWriter.write(t, out, split);
                assertThat(new String(out.toByteArray(), "UTF-8"))
                        .as("%s, %d points, anchor %s, split from %d", t.name(), t.size(), t.geodetic(), split)
                        .isEqualTo(new String(reference, "UTF-8"));
            }
        }
        ByteArrayOutputStream whole = new ByteArrayOutputStream();
        ExportFormat.GEOJSON.write(longWalk(null), whole); // the format's own entry: the same bytes
        assertThat(whole.toByteArray()).isEqualTo(ByGenerator.bytes(longWalk(null)));
    }

    /** 3,001 points, every 11th interpolated, every 13th disturbed, every 26th bridged; values either side of 0. */
    private static ExportTrack longWalk(LocalTangentPlane anchor) {
        List<TrackPoint> pts = new ArrayList<>();
        double t = 0;
        for (int i = 0; i < 3001; i++) {
            pts.add(new TrackPoint(
                    t, 3.25 * Math.sin(i * 0.01) - i * 0.0006, -0.7 * i, i % 11 == 0, i % 13 == 0, i % 26 == 0));
            t += 0.5 + (i % 5) * 0.0625;
        }
        return new ExportTrack("long", Instant.parse("2026-12-13T10:42:59.875Z"), pts, anchor);
    }

    /** The writer before the arrays went past the generator: every value through Jackson's pretty printer. */
    private static final class ByGenerator {
        private static final JsonFactory FACTORY = new JsonFactory();

        static byte[] bytes(ExportTrack t) throws IOException {
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            write(t, out);
            return out.toByteArray();
        }

        static void write(ExportTrack track, OutputStream out) throws IOException {
            LocalTangentPlane plane = track.anchor();
            int n = track.size();
            NumberText sb = new NumberText();
            try (JsonGenerator g = FACTORY.createGenerator(out, JsonEncoding.UTF8)) {
                g.configure(JsonGenerator.Feature.AUTO_CLOSE_TARGET, false);
                g.useDefaultPrettyPrinter();
                g.writeStartObject();
                g.writeStringField("type", "FeatureCollection");
                if (plane == null) {
                    g.writeStringField("netconsole_frame", "local-metres");
                }
                g.writeArrayFieldStart("features");
                g.writeStartObject();
                g.writeStringField("type", "Feature");
                g.writeObjectFieldStart("geometry");
                if (n == 1) {
                    g.writeStringField("type", "Point");
                    g.writeFieldName("coordinates");
                    position(g, sb, plane, track, 0);
                } else {
                    g.writeStringField("type", "LineString");
                    g.writeArrayFieldStart("coordinates");
                    for (int i = 0; i < n; i++) {
                        position(g, sb, plane, track, i);
                    }
                    g.writeEndArray();
                }
                g.writeEndObject();
                g.writeObjectFieldStart("properties");
                g.writeStringField("name", track.name());
                g.writeStringField("start_time", GpxWriter.time(track.start()));
                g.writeStringField("frame", plane == null ? "local-metres" : "wgs84");
                if (plane != null) {
                    g.writeNumberField("anchor_lat", plane.anchor().latDeg());
                    g.writeNumberField("anchor_lon", plane.anchor().lonDeg());
                }
                g.writeFieldName("distance_m");
                number(g, sb, track.distanceM(), 3);
                g.writeArrayFieldStart("t_s");
                for (int i = 0; i < n; i++) {
                    number(g, sb, track.timeS(i), 3);
                }
                g.writeEndArray();
                g.writeArrayFieldStart("interpolated");
                for (int i = 0; i < n; i++) {
                    g.writeBoolean(track.interpolated(i));
                }
                g.writeEndArray();
                if (track.anyDisturbed()) { // absent: no magnetic disturbance (350,000 booleans less a day)
                    g.writeArrayFieldStart("disturbed");
                    for (int i = 0; i < n; i++) {
                        g.writeBoolean(track.disturbed(i));
                    }
                    g.writeEndArray();
                    g.writeArrayFieldStart("bridged");
                    for (int i = 0; i < n; i++) {
                        g.writeBoolean(track.bridged(i));
                    }
                    g.writeEndArray();
                }
                g.writeEndObject();
                g.writeEndObject();
                g.writeEndArray();
                g.writeEndObject();
                g.writeRaw('\n');
            }
            out.flush();
        }

        private static void position(JsonGenerator g, NumberText sb, LocalTangentPlane plane, ExportTrack track, int i)
                throws IOException {
            g.writeStartArray();
            if (plane == null) {
                number(g, sb, track.east(i), 3);
                number(g, sb, track.north(i), 3);
            } else {
                GeodeticPoint geo = plane.toGeodetic(track.east(i), track.north(i));
                number(g, sb, geo.lonDeg(), 8);
                number(g, sb, geo.latDeg(), 8);
            }
            g.writeEndArray();
        }

        private static void number(JsonGenerator g, NumberText text, double v, int decimals) throws IOException {
            text.write(g, v, decimals);
        }

        /** One number's text at a time, handed over as characters, not a String: a day's walk writes a million. */
        private static final class NumberText {
            private final AsciiBytes sb = new AsciiBytes(24);
            private char[] chars = new char[24];

            void write(JsonGenerator g, double v, int decimals) throws IOException {
                sb.reset();
                Decimals.fixed(sb, v, decimals);
                int n = sb.size();
                if (n > chars.length) {
                    chars = new char[n];
                }
                sb.getChars(0, chars);
                g.writeNumber(chars, 0, n);
            }
        }
    }
}
