package org.netconsole.maps.export;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.OutputStream;
import org.netconsole.core.text.AsciiBytes;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * GeoJSON, the one writer of the GUI's export and of {@code process}: a FeatureCollection with one Feature,
 * a LineString of the positions (a Point when there is only the start). With a geodetic anchor the
 * coordinates are RFC 7946 WGS-84 [lon, lat] with 8 decimals; without one they are [east, north] in local
 * metres (mm) and the collection carries the foreign member {@code "netconsole_frame": "local-metres"} so
 * nobody mistakes them for degrees (QGIS then needs the layer's CRS set to a local engineering CRS by hand).
 * The feature's properties hold per-position arrays {@code t_s}, {@code interpolated} and, when any step's
 * magnetic field was disturbed, {@code disturbed} and {@code bridged}, index-aligned with the coordinates
 * (position 0 is the start). Layout: docs/MAPS.md, "Trajectory files".
 */
public final class GeoJsonWriter {

    private static final JsonFactory FACTORY = new JsonFactory();

    private GeoJsonWriter() {}

    public static void write(ExportTrack track, OutputStream out) throws IOException {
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
