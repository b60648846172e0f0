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
        write(track, out, SecondHalf.SPLIT_ROWS);
    }

    /** {@link #write(ExportTrack, OutputStream)}, the positions split in halves from {@code splitRows} on (tests: any). */
    static void write(ExportTrack track, OutputStream out, int splitRows) throws IOException {
        LocalTangentPlane plane = track.anchor();
        int n = track.size();
        try (JsonGenerator g = FACTORY.createGenerator(out, JsonEncoding.UTF8)) {
            g.configure(JsonGenerator.Feature.AUTO_CLOSE_TARGET, false);
            g.configure(JsonGenerator.Feature.FLUSH_PASSED_TO_STREAM, false); // values() hands it over, nothing more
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
                AsciiBytes point = new AsciiBytes(64);
                Column.POSITION.append(point, track, 0);
                g.writeRawValue(point.toString()); // a value of its own: the generator's layout around it
            } else {
                g.writeStringField("type", "LineString");
                g.writeArrayFieldStart("coordinates");
                values(g, out, track, Column.POSITION, splitRows);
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
            g.writeNumber(
                    Decimals.fixed(new AsciiBytes(24), track.distanceM(), 3).toString());
            g.writeArrayFieldStart("t_s");
            values(g, out, track, Column.TIME, splitRows);
            g.writeEndArray();
            g.writeArrayFieldStart("interpolated");
            values(g, out, track, Column.INTERPOLATED, splitRows);
            g.writeEndArray();
            if (track.anyDisturbed()) { // absent: no magnetic disturbance (350,000 booleans less a day)
                g.writeArrayFieldStart("disturbed");
                values(g, out, track, Column.DISTURBED, splitRows);
                g.writeEndArray();
                g.writeArrayFieldStart("bridged");
                values(g, out, track, Column.BRIDGED, splitRows);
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

    /**
     * The values of an open array, one per point, in the default pretty printer's inline layout ({@code [ a, b ]}:
     * the space before the first value, ", " between them; the generator, which counted none, closes it with " ]"),
     * written as ASCII bytes past the generator: its per-value calls took most of a day's GeoJSON time. The
     * positions' second half on a thread of its own from {@code splitRows} points.
     */
    private static void values(JsonGenerator g, OutputStream out, ExportTrack track, Column c, int splitRows)
            throws IOException {
        g.flush(); // what the generator holds goes first
        int n = track.size();
        SecondHalf.Rows rows = new SecondHalf.Rows() {
            @Override
            public void write(int from, int to, OutputStream o) throws IOException {
                AsciiBytes b = new AsciiBytes(FLUSH_BYTES + 256);
                for (int i = from; i < to; i++) {
                    if (b.size() >= FLUSH_BYTES) {
                        b.writeTo(o);
                    }
                    // one call a value: compiled after a few hundred values, not interpreted until an OSR compile
                    c.append(b.append(i == 0 ? FIRST : NEXT), track, i);
                }
                b.writeTo(o);
            }
        };
        if (c == Column.POSITION && SecondHalf.splits(n, splitRows)) {
            int half = n / 2;
            SecondHalf second = SecondHalf.start("geojson-rows", rows, half, n);
            rows.write(0, half, out); // on a failure the other thread ends on its own: its values are dropped
            second.writeTo(out);
        } else {
            rows.write(0, n, out);
        }
    }

    private static final int FLUSH_BYTES = 1 << 16;
    private static final byte[] FIRST = AsciiBytes.ascii(" ");
    private static final byte[] NEXT = AsciiBytes.ascii(", ");

    /** The per-point arrays, each value's text as the generator writes it. */
    private enum Column {
        /** [east, north] in metres (mm), or [lon, lat] in degrees (8 decimals) with an anchor. */
        POSITION {
            @Override
            void append(AsciiBytes b, ExportTrack track, int i) {
                LocalTangentPlane plane = track.anchor();
                b.append(OPEN);
                if (plane == null) {
                    Decimals.fixed(b, track.east(i), 3).append(NEXT);
                    Decimals.fixed(b, track.north(i), 3);
                } else {
                    GeodeticPoint geo = plane.toGeodetic(track.east(i), track.north(i));
                    Decimals.fixed(b, geo.lonDeg(), 8).append(NEXT);
                    Decimals.fixed(b, geo.latDeg(), 8);
                }
                b.append(CLOSE);
            }
        },
        TIME {
            @Override
            void append(AsciiBytes b, ExportTrack track, int i) {
                Decimals.fixed(b, track.timeS(i), 3);
            }
        },
        INTERPOLATED {
            @Override
            void append(AsciiBytes b, ExportTrack track, int i) {
                b.append(track.interpolated(i));
            }
        },
        DISTURBED {
            @Override
            void append(AsciiBytes b, ExportTrack track, int i) {
                b.append(track.disturbed(i));
            }
        },
        BRIDGED {
            @Override
            void append(AsciiBytes b, ExportTrack track, int i) {
                b.append(track.bridged(i));
            }
        };

        private static final byte[] OPEN = AsciiBytes.ascii("[ ");
        private static final byte[] CLOSE = AsciiBytes.ascii(" ]");

        abstract void append(AsciiBytes b, ExportTrack track, int i);
    }
}
