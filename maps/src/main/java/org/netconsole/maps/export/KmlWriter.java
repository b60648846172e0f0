package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;
import java.util.List;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * KML 2.2 (OGC): a Document with a line style, the path as a clamped-to-ground LineString with the
 * walk's TimeSpan, and Start/End placemarks with TimeStamps. Plain KML only (no gx: extensions), so
 * Google Earth, QGIS (GDAL's KML driver) and GpsPrune all read it. Coordinates are lon,lat,alt.
 */
public final class KmlWriter {

    static final String NS = "http://www.opengis.net/kml/2.2";

    private KmlWriter() {}

    public static void write(ExportTrack track, OutputStream out) throws IOException {
        LocalTangentPlane plane = track.requireAnchor("KML");
        List<TrackPoint> pts = track.points();
        Xml.write(out, "KML", w -> {
            w.setDefaultNamespace(NS);
            w.writeStartElement(NS, "kml");
            w.writeDefaultNamespace(NS);
            w.writeStartElement(NS, "Document");
            Xml.text(w, "name", track.name());
            Xml.text(
                    w,
                    "description",
                    String.format(
                            java.util.Locale.ROOT,
                            "Pedestrian dead reckoning reconstructed by NetConsole: %d positions, %.1f m",
                            pts.size(),
                            track.distanceM()));
            w.writeStartElement(NS, "Style");
            w.writeAttribute("id", "trajectory");
            w.writeStartElement(NS, "LineStyle");
            Xml.text(w, "color", "ff0055ff"); // aabbggrr: opaque orange-red, readable on imagery
            Xml.text(w, "width", "3");
            w.writeEndElement();
            w.writeEndElement();

            if (pts.size() >= 2) {
                w.writeStartElement(NS, "Placemark");
                Xml.text(w, "name", track.name());
                w.writeStartElement(NS, "TimeSpan");
                Xml.text(w, "begin", GpxWriter.time(track.timeOf(pts.get(0))));
                Xml.text(w, "end", GpxWriter.time(track.timeOf(pts.get(pts.size() - 1))));
                w.writeEndElement();
                Xml.text(w, "styleUrl", "#trajectory");
                w.writeStartElement(NS, "LineString");
                Xml.text(w, "tessellate", "1");
                Xml.text(w, "altitudeMode", "clampToGround");
                StringBuilder sb = new StringBuilder("\n");
                for (TrackPoint p : pts) {
                    GeodeticPoint g = plane.toGeodetic(p.position());
                    sb.append(Xml.deg(g.lonDeg()))
                            .append(',')
                            .append(Xml.deg(g.latDeg()))
                            .append(",0\n");
                }
                Xml.text(w, "coordinates", sb.toString());
                w.writeEndElement();
                w.writeEndElement();
            }
            if (!pts.isEmpty()) {
                point(w, plane, track, pts.get(0), "Start");
                if (pts.size() >= 2) {
                    point(w, plane, track, pts.get(pts.size() - 1), "End");
                }
            }
            w.writeEndElement();
            w.writeEndElement();
        });
    }

    private static void point(XMLStreamWriter w, LocalTangentPlane plane, ExportTrack track, TrackPoint p, String name)
            throws XMLStreamException {
        GeodeticPoint g = plane.toGeodetic(p.position());
        w.writeStartElement(NS, "Placemark");
        Xml.text(w, "name", name);
        w.writeStartElement(NS, "TimeStamp");
        Xml.text(w, "when", GpxWriter.time(track.timeOf(p)));
        w.writeEndElement();
        w.writeStartElement(NS, "Point");
        Xml.text(w, "coordinates", Xml.deg(g.lonDeg()) + "," + Xml.deg(g.latDeg()) + ",0");
        w.writeEndElement();
        w.writeEndElement();
    }
}
