package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;
import java.time.format.DateTimeFormatter;
import java.time.temporal.ChronoUnit;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * GPX 1.1: one {@code trk} with one {@code trkseg}, a {@code trkpt} per position with its UTC
 * time (millisecond precision, as GpsPrune and QGIS read it). Gap-compensated positions carry
 * {@code <type>interpolated</type>}; they stay in the segment because the walk did not stop there. Steps
 * whose magnetic field was disturbed carry {@code <type>disturbed</type>}, or {@code <type>bridged</type>}
 * when their heading was bridged.
 */
public final class GpxWriter {

    static final String NS = "http://www.topografix.com/GPX/1/1";
    static final String XSI = "http://www.w3.org/2001/XMLSchema-instance";

    private GpxWriter() {}

    public static void write(ExportTrack track, OutputStream out) throws IOException {
        LocalTangentPlane plane = track.requireAnchor("GPX");
        java.util.List<TrackPoint> pts = track.points();
        Xml.write(out, "GPX", w -> {
            w.setDefaultNamespace(NS);
            w.writeStartElement(NS, "gpx");
            w.writeDefaultNamespace(NS);
            w.writeNamespace("xsi", XSI);
            w.writeAttribute("version", "1.1");
            w.writeAttribute("creator", "NetConsole");
            w.writeAttribute(XSI, "schemaLocation", NS + " http://www.topografix.com/GPX/1/1/gpx.xsd");

            double minLat = 90, maxLat = -90, minLon = 180, maxLon = -180;
            GeodeticPoint[] geo = new GeodeticPoint[pts.size()];
            for (int i = 0; i < geo.length; i++) {
                geo[i] = plane.toGeodetic(pts.get(i).position());
                minLat = Math.min(minLat, geo[i].latDeg());
                maxLat = Math.max(maxLat, geo[i].latDeg());
                minLon = Math.min(minLon, geo[i].lonDeg());
                maxLon = Math.max(maxLon, geo[i].lonDeg());
            }
            w.writeStartElement(NS, "metadata");
            Xml.text(w, "name", track.name());
            Xml.text(w, "desc", "Pedestrian dead reckoning reconstructed by NetConsole");
            Xml.text(w, "time", time(track.start()));
            if (geo.length > 0) {
                w.writeEmptyElement(NS, "bounds");
                w.writeAttribute("minlat", Xml.deg(minLat));
                w.writeAttribute("minlon", Xml.deg(minLon));
                w.writeAttribute("maxlat", Xml.deg(maxLat));
                w.writeAttribute("maxlon", Xml.deg(maxLon));
            }
            w.writeEndElement();

            w.writeStartElement(NS, "trk");
            Xml.text(w, "name", track.name());
            Xml.text(w, "src", "NetConsole dead reckoning");
            Xml.text(w, "type", "walking");
            w.writeStartElement(NS, "trkseg");
            for (int i = 0; i < geo.length; i++) {
                TrackPoint p = pts.get(i);
                w.writeStartElement(NS, "trkpt");
                w.writeAttribute("lat", Xml.deg(geo[i].latDeg()));
                w.writeAttribute("lon", Xml.deg(geo[i].lonDeg()));
                Xml.text(w, "time", time(track.timeOf(p)));
                if (p.interpolated()) {
                    Xml.text(w, "type", "interpolated");
                } else if (p.bridged()) {
                    Xml.text(w, "type", "bridged");
                } else if (p.disturbed()) {
                    Xml.text(w, "type", "disturbed");
                }
                w.writeEndElement();
            }
            w.writeEndElement();
            w.writeEndElement();
            w.writeEndElement();
        });
    }

    static String time(java.time.Instant t) {
        return DateTimeFormatter.ISO_INSTANT.format(t.truncatedTo(ChronoUnit.MILLIS));
    }
}
