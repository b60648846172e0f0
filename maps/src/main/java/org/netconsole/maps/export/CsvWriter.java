package org.netconsole.maps.export;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.dataformat.csv.CsvFactory;
import com.fasterxml.jackson.dataformat.csv.CsvGenerator;
import com.fasterxml.jackson.dataformat.csv.CsvSchema;
import java.io.IOException;
import java.io.OutputStream;
import java.time.Instant;
import java.time.ZoneOffset;
import java.time.format.DateTimeFormatter;
import java.util.List;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * The trajectory CSV, the one of the GUI's export and of {@code process}: one row per position, point 0 the
 * start, point i where step i ended ({@link #COLUMNS}, plus {@code lat_deg,lon_deg} when the map has a
 * geodetic anchor: QGIS "delimited text" takes them as X = lon_deg, Y = lat_deg; GpsPrune maps the columns
 * on import). Dot decimals, nothing quoted; the start's {@code heading_deg} is empty (no step). Columns:
 * docs/MAPS.md, "Trajectory files".
 */
public final class CsvWriter {
    /** The columns, in order, without the geodetic pair. */
    public static final List<String> COLUMNS = List.of("point", "t_s", "time_utc", "east_m", "north_m", "heading_deg",
            "length_m", "interpolated", "disturbed", "bridged");
    private static final CsvFactory FACTORY = new CsvFactory();
    private static final DateTimeFormatter SECOND = DateTimeFormatter.ofPattern("uuuu-MM-dd'T'HH:mm:ss")
            .withZone(ZoneOffset.UTC);

    private CsvWriter() {
    }

    public static void write(ExportTrack track, OutputStream out) throws IOException {
        LocalTangentPlane plane = track.anchor();
        CsvSchema.Builder schema = CsvSchema.builder().setUseHeader(true).setLineSeparator('\n');
        COLUMNS.forEach(schema::addColumn);
        if (plane != null) {
            schema.addColumn("lat_deg").addColumn("lon_deg");
        }
        UtcMillis utc = new UtcMillis(track.start());
        StringBuilder sb = new StringBuilder(32);
        try (CsvGenerator g = FACTORY.createGenerator(out, JsonEncoding.UTF8)) {
            g.configure(com.fasterxml.jackson.core.JsonGenerator.Feature.AUTO_CLOSE_TARGET, false);
            g.setSchema(schema.build());
            for (int i = 0; i < track.size(); i++) {
                g.writeStartArray();
                g.writeNumber(i);
                double t = track.timeS(i);
                number(g, sb, t, 3);
                g.writeString(utc.at(t));
                number(g, sb, track.east(i), 3);
                number(g, sb, track.north(i), 3);
                if (i == 0) {
                    g.writeNull();
                } else {
                    number(g, sb, track.headingDeg(i), 2);
                }
                number(g, sb, track.lengthM(i), 3);
                g.writeBoolean(track.interpolated(i));
                g.writeBoolean(track.disturbed(i));
                g.writeBoolean(track.bridged(i));
                if (plane != null) {
                    GeodeticPoint geo = plane.toGeodetic(track.east(i), track.north(i));
                    number(g, sb, geo.latDeg(), 8);
                    number(g, sb, geo.lonDeg(), 8);
                }
                g.writeEndArray();
            }
        }
        out.flush();
    }

    private static void number(CsvGenerator g, StringBuilder sb, double v, int decimals) throws IOException {
        sb.setLength(0);
        g.writeNumber(Decimals.fixed(sb, v, decimals).toString());
    }

    /** ISO 8601 UTC with milliseconds ("2026-12-13T10:42:37.500Z"); the second's text is formatted once. */
    private static final class UtcMillis {
        private final long startMs;
        private final StringBuilder sb = new StringBuilder(24);
        private long second = Long.MIN_VALUE;
        private String secondText;

        UtcMillis(Instant start) {
            this.startMs = start.toEpochMilli();
        }

        String at(double timeS) {
            long ms = startMs + Math.round(timeS * 1000);
            long s = Math.floorDiv(ms, 1000);
            if (s != second) {
                second = s;
                secondText = SECOND.format(Instant.ofEpochSecond(s));
            }
            int milli = (int) Math.floorMod(ms, 1000);
            sb.setLength(0);
            sb.append(secondText).append('.');
            if (milli < 100) {
                sb.append(milli < 10 ? "00" : "0");
            }
            return sb.append(milli).append('Z').toString();
        }
    }
}
