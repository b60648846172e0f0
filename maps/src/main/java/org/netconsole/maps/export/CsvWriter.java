package org.netconsole.maps.export;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * CSV, one row per position: {@code point,t_s,time_utc,east_m,north_m,interpolated,disturbed,bridged}, plus
 * {@code lat_deg,lon_deg} when the map has a geodetic anchor (QGIS "delimited text" picks these up
 * as X = lon_deg, Y = lat_deg; GpsPrune maps the columns on import). Dot decimals, no quoting needed.
 */
public final class CsvWriter {

    private CsvWriter() {
    }

    public static void write(ExportTrack track, OutputStream out) throws IOException {
        LocalTangentPlane plane = track.anchor();
        BufferedWriter w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8));
        w.write("point,t_s,time_utc,east_m,north_m,interpolated,disturbed,bridged");
        w.write(plane == null ? "\n" : ",lat_deg,lon_deg\n");
        List<TrackPoint> pts = track.points();
        for (int i = 0; i < pts.size(); i++) {
            TrackPoint p = pts.get(i);
            StringBuilder sb = new StringBuilder();
            sb.append(i).append(',').append(Xml.num(p.timeS(), 3)).append(',')
                    .append(GpxWriter.time(track.timeOf(p))).append(',')
                    .append(Xml.num(p.east(), 3)).append(',').append(Xml.num(p.north(), 3)).append(',')
                    .append(p.interpolated()).append(',').append(p.disturbed()).append(',').append(p.bridged());
            if (plane != null) {
                GeodeticPoint g = plane.toGeodetic(p.position());
                sb.append(',').append(Xml.deg(g.latDeg())).append(',').append(Xml.deg(g.lonDeg()));
            }
            w.write(sb.append('\n').toString());
        }
        w.flush();
    }
}
