package org.netconsole.maps.export;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.io.OutputStream;
import java.math.BigDecimal;
import java.math.RoundingMode;
import java.util.List;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * GeoJSON: a FeatureCollection with one Feature, a LineString of the positions (a Point when there
 * is only one). With a geodetic anchor the coordinates are RFC 7946 WGS-84 [lon, lat] with 8
 * decimals; without one they are [east, north] in local metres (mm) and the collection carries the
 * foreign member {@code "netconsole_frame": "local-metres"} so nobody mistakes them for degrees
 * (QGIS then needs the layer's CRS set to a local engineering CRS by hand). The feature's
 * properties hold per-position arrays {@code t_s}, {@code interpolated} and, when any step's magnetic field was
 * disturbed, {@code disturbed} and {@code bridged}, index-aligned with the
 * coordinates.
 */
public final class GeoJsonWriter {

    private static final JsonFactory FACTORY = new JsonFactory();

    private GeoJsonWriter() {
    }

    public static void write(ExportTrack track, OutputStream out) throws IOException {
        List<TrackPoint> pts = track.points();
        LocalTangentPlane plane = track.anchor();
        try (JsonGenerator g = FACTORY.createGenerator(out, JsonEncoding.UTF8)) {
            g.configure(JsonGenerator.Feature.AUTO_CLOSE_TARGET, false);
            g.useDefaultPrettyPrinter();
            g.writeStartObject();
            g.writeStringField("type", "FeatureCollection");
            if (plane == null) {
                g.writeStringField("netconsole_frame", "local-metres");
            }
            g.writeArrayFieldStart("features");
            if (!pts.isEmpty()) {
                g.writeStartObject();
                g.writeStringField("type", "Feature");
                g.writeObjectFieldStart("geometry");
                if (pts.size() == 1) {
                    g.writeStringField("type", "Point");
                    g.writeFieldName("coordinates");
                    position(g, plane, pts.get(0));
                } else {
                    g.writeStringField("type", "LineString");
                    g.writeArrayFieldStart("coordinates");
                    for (TrackPoint p : pts) {
                        position(g, plane, p);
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
                g.writeNumberField("distance_m", round(track.distanceM(), 3));
                g.writeArrayFieldStart("t_s");
                for (TrackPoint p : pts) {
                    g.writeNumber(round(p.timeS(), 3));
                }
                g.writeEndArray();
                g.writeArrayFieldStart("interpolated");
                for (TrackPoint p : pts) {
                    g.writeBoolean(p.interpolated());
                }
                g.writeEndArray();
                if (pts.stream().anyMatch(TrackPoint::disturbed)) { // absent: no magnetic disturbance
                    g.writeArrayFieldStart("disturbed");
                    for (TrackPoint p : pts) {
                        g.writeBoolean(p.disturbed());
                    }
                    g.writeEndArray();
                    g.writeArrayFieldStart("bridged");
                    for (TrackPoint p : pts) {
                        g.writeBoolean(p.bridged());
                    }
                    g.writeEndArray();
                }
                g.writeEndObject();
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeEndObject();
            g.writeRaw('\n');
        }
        out.flush();
    }

    private static void position(JsonGenerator g, LocalTangentPlane plane, TrackPoint p) throws IOException {
        g.writeStartArray();
        if (plane == null) {
            g.writeNumber(round(p.east(), 3));
            g.writeNumber(round(p.north(), 3));
        } else {
            GeodeticPoint geo = plane.toGeodetic(p.position());
            g.writeNumber(round(geo.lonDeg(), 8));
            g.writeNumber(round(geo.latDeg(), 8));
        }
        g.writeEndArray();
    }

    private static BigDecimal round(double v, int decimals) {
        return BigDecimal.valueOf(v).setScale(decimals, RoundingMode.HALF_EVEN).stripTrailingZeros();
    }
}
