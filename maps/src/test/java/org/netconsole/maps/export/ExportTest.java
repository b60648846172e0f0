package org.netconsole.maps.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import javax.xml.XMLConstants;
import javax.xml.parsers.DocumentBuilderFactory;
import javax.xml.transform.stream.StreamSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;
import org.xml.sax.SAXException;

class ExportTest {

    static final LocalTangentPlane ANCHOR = LocalTangentPlane.at(47.3769, 8.5417);
    static final Instant START = Instant.parse("2026-12-13T10:42:00Z");

    /** A square walk with one interpolated point, 1.5 s per step. */
    static ExportTrack track(LocalTangentPlane anchor) {
        List<TrackPoint> pts = new ArrayList<>();
        double[][] corners = {{0, 0}, {30, 0}, {30, 30}, {0, 30}, {0, 0}};
        double t = 0;
        for (int c = 0; c < 4; c++) {
            for (int i = 0; i < 10; i++) {
                double f = i / 10.0;
                double e = corners[c][0] + f * (corners[c + 1][0] - corners[c][0]);
                double n = corners[c][1] + f * (corners[c + 1][1] - corners[c][1]);
                pts.add(new TrackPoint(t, e, n, c == 2 && i == 5));
                t += 1.5;
            }
        }
        pts.add(new TrackPoint(t, 0, 0, false));
        return new ExportTrack("Square & <test>", START, pts, anchor);
    }

    static byte[] write(ExportFormat f, ExportTrack t) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        f.write(t, out);
        return out.toByteArray();
    }

    static Schema gpxSchema() throws SAXException {
        SchemaFactory sf = SchemaFactory.newInstance(XMLConstants.W3C_XML_SCHEMA_NS_URI);
        return sf.newSchema(ExportTest.class.getResource("/gpx-1.1.xsd"));
    }

    @Test
    void gpxValidatesAgainstTheGpx11Schema() throws Exception {
        byte[] gpx = write(ExportFormat.GPX, track(ANCHOR));
        gpxSchema().newValidator().validate(new StreamSource(new ByteArrayInputStream(gpx)));

        Document d = parse(gpx);
        NodeList pts = d.getElementsByTagNameNS(GpxWriter.NS, "trkpt");
        assertThat(pts.getLength()).isEqualTo(41);
        Element first = (Element) pts.item(0);
        assertThat(Double.parseDouble(first.getAttribute("lat"))).isCloseTo(47.3769, within(1e-8));
        assertThat(Double.parseDouble(first.getAttribute("lon"))).isCloseTo(8.5417, within(1e-8));
        assertThat(first.getElementsByTagNameNS(GpxWriter.NS, "time").item(0).getTextContent())
                .isEqualTo("2026-12-13T10:42:00Z");
        Element second = (Element) pts.item(1);
        assertThat(second.getElementsByTagNameNS(GpxWriter.NS, "time").item(0).getTextContent())
                .isEqualTo("2026-12-13T10:42:01.500Z");
        assertThat(d.getElementsByTagNameNS(GpxWriter.NS, "type").getLength()).isEqualTo(2); // trk + 1 point
        assertThat(d.getElementsByTagNameNS(GpxWriter.NS, "name").item(0).getTextContent())
                .isEqualTo("Square & <test>");
    }

    @Test
    void theSchemaRejectsAMisorderedTrackPoint() throws Exception {
        // proves the validation above can fail: type must come after time
        String bad = "<gpx xmlns='http://www.topografix.com/GPX/1/1' version='1.1' creator='x'><trk><trkseg>"
                + "<trkpt lat='1' lon='2'><type>a</type><time>2026-12-13T10:42:00Z</time></trkpt></trkseg></trk></gpx>";
        assertThatThrownBy(() -> gpxSchema().newValidator().validate(new StreamSource(new StringReader(bad))))
                .isInstanceOf(SAXException.class);
        String lon180 =
                "<gpx xmlns='http://www.topografix.com/GPX/1/1' version='1.1' creator='x'><wpt lat='1' lon='180'/></gpx>";
        assertThatThrownBy(() -> gpxSchema().newValidator().validate(new StreamSource(new StringReader(lon180))))
                .isInstanceOf(SAXException.class);
    }

    @Test
    void gpxAtTheAntimeridianStaysValid() throws Exception {
        LocalTangentPlane dateLine = LocalTangentPlane.at(-16.5, 179.9999);
        byte[] gpx = write(ExportFormat.GPX, track(dateLine));
        gpxSchema().newValidator().validate(new StreamSource(new ByteArrayInputStream(gpx)));
    }

    @Test
    void geoJsonIsRfc7946LonLatLineString() throws Exception {
        JsonNode root = new ObjectMapper().readTree(write(ExportFormat.GEOJSON, track(ANCHOR)));
        assertThat(root.get("type").asText()).isEqualTo("FeatureCollection");
        assertThat(root.has("crs")).isFalse(); // RFC 7946 removed crs
        JsonNode f = root.get("features").get(0);
        assertThat(f.get("type").asText()).isEqualTo("Feature");
        JsonNode geom = f.get("geometry");
        assertThat(geom.get("type").asText()).isEqualTo("LineString");
        JsonNode coords = geom.get("coordinates");
        assertThat(coords.size()).isEqualTo(41);
        // point 10 is 30 m east of the anchor: longitude (index 0) grows, latitude (index 1) stays
        GeodeticPoint expect = ANCHOR.toGeodetic(30, 0);
        assertThat(coords.get(10).get(0).asDouble()).isCloseTo(expect.lonDeg(), within(1e-8));
        assertThat(coords.get(10).get(1).asDouble()).isCloseTo(expect.latDeg(), within(1e-8));
        assertThat(coords.get(10).get(0).asDouble()).isGreaterThan(8.5417);
        assertThat(coords.get(0).size()).isEqualTo(2);
        JsonNode props = f.get("properties");
        assertThat(props.get("t_s").size()).isEqualTo(41);
        assertThat(props.get("interpolated").get(25).asBoolean()).isTrue();
        assertThat(props.get("distance_m").asDouble()).isCloseTo(120, within(1e-6));
    }

    @Test
    void geoJsonWithoutAnchorIsInLocalMetresAndSaysSo() throws Exception {
        JsonNode root = new ObjectMapper().readTree(write(ExportFormat.GEOJSON, track(null)));
        assertThat(root.get("netconsole_frame").asText()).isEqualTo("local-metres");
        JsonNode coords = root.get("features").get(0).get("geometry").get("coordinates");
        assertThat(coords.get(10).get(0).asDouble()).isEqualTo(30.0);
        assertThat(coords.get(20).get(1).asDouble()).isEqualTo(30.0);
    }

    @Test
    void kmlIsWellFormedKml22WithLonLatCoordinates() throws Exception {
        Document d = parse(write(ExportFormat.KML, track(ANCHOR)));
        assertThat(d.getDocumentElement().getNamespaceURI()).isEqualTo("http://www.opengis.net/kml/2.2");
        assertThat(d.getDocumentElement().getLocalName()).isEqualTo("kml");
        NodeList lines = d.getElementsByTagNameNS(KmlWriter.NS, "LineString");
        assertThat(lines.getLength()).isEqualTo(1);
        String coords = ((Element) lines.item(0))
                .getElementsByTagNameNS(KmlWriter.NS, "coordinates")
                .item(0)
                .getTextContent()
                .strip();
        String[] tuples = coords.split("\\s+");
        assertThat(tuples).hasSize(41);
        String[] first = tuples[0].split(",");
        assertThat(Double.parseDouble(first[0])).isCloseTo(8.5417, within(1e-8));
        assertThat(Double.parseDouble(first[1])).isCloseTo(47.3769, within(1e-8));
        assertThat(d.getElementsByTagNameNS(KmlWriter.NS, "Placemark").getLength())
                .isEqualTo(3);
        assertThat(d.getElementsByTagNameNS(KmlWriter.NS, "begin").item(0).getTextContent())
                .isEqualTo("2026-12-13T10:42:00Z");
    }

    @Test
    void csvHasOneRowPerPointAndLatLonWhenAnchored() throws Exception {
        String[] rows = new String(write(ExportFormat.CSV, track(ANCHOR)), StandardCharsets.UTF_8).split("\n");
        assertThat(rows[0])
                .isEqualTo("point,t_s,time_utc,east_m,north_m,heading_deg,length_m,interpolated,disturbed,"
                        + "bridged,lat_deg,lon_deg");
        assertThat(rows).hasSize(42);
        // the start: no step, so no heading and no length; every time with its milliseconds
        assertThat(rows[1])
                .startsWith("0,0.000,2026-12-13T10:42:00.000Z,0.000,0.000,,0.000,false,false,false,47.37690000,");
        // point 25 is step 25, 3 m west of point 24
        assertThat(rows[26]).startsWith("25,37.500,2026-12-13T10:42:37.500Z,15.000,30.000,270.00,3.000,true,");
        String[] local = new String(write(ExportFormat.CSV, track(null)), StandardCharsets.UTF_8).split("\n");
        assertThat(local[0]).isEqualTo(String.join(",", CsvWriter.COLUMNS));
    }

    @Test
    void csvTimesCrossSecondsMinutesAndDaysAsIso8601() throws Exception {
        // a day's walk: steps across second, minute, hour and day (and a leap day) boundaries, long rows among them
        Instant start = Instant.parse("2028-02-28T23:58:58.250Z");
        List<TrackPoint> pts = new ArrayList<>();
        double t = 0;
        for (int i = 0; i < 3000; i++) {
            pts.add(new TrackPoint(t, 1e5 + i, -1e5 - i, i % 7 == 0));
            t += i % 100 == 0 ? 3599.999 : 0.7005;
        }
        ExportTrack track = new ExportTrack("day", start, pts, ANCHOR);
        String[] rows = new String(write(ExportFormat.CSV, track), StandardCharsets.UTF_8).split("\n");
        assertThat(rows).hasSize(pts.size() + 1);
        for (int i = 0; i < pts.size(); i++) {
            Instant at = start.plusMillis(Math.round(track.timeS(i) * 1000));
            String iso = java.time.format.DateTimeFormatter.ofPattern("uuuu-MM-dd'T'HH:mm:ss.SSS'Z'")
                    .withZone(java.time.ZoneOffset.UTC)
                    .format(at);
            assertThat(rows[i + 1].split(",")[2]).as("point %d", i).isEqualTo(iso);
        }
        assertThat(rows[pts.size()]).contains(",2028-03-0"); // past the leap day
    }

    @Test
    void aCsvSplitInHalvesIsTheWholeOneByteForByte() throws Exception {
        // a long walk (the split's halves meet mid-minute, mid-block), with and without the geodetic pair
        Instant start = Instant.parse("2026-12-13T10:42:59.875Z");
        List<TrackPoint> pts = new ArrayList<>();
        double t = 0;
        for (int i = 0; i < 3001; i++) {
            pts.add(new TrackPoint(
                    t, 3.25 * Math.sin(i * 0.01) + i * 0.6, -0.7 * i, i % 11 == 0, i % 13 == 0, i % 26 == 0));
            t += 0.5 + (i % 5) * 0.0625;
        }
        for (LocalTangentPlane anchor : new LocalTangentPlane[] {null, ANCHOR}) {
            ExportTrack track = new ExportTrack("long", start, pts, anchor);
            ByteArrayOutputStream whole = new ByteArrayOutputStream();
            CsvWriter.write(track, whole, Integer.MAX_VALUE);
            ByteArrayOutputStream split = new ByteArrayOutputStream();
            CsvWriter.write(track, split, 2);
            assertThat(split.toByteArray()).isEqualTo(whole.toByteArray());
            assertThat(new String(whole.toByteArray(), StandardCharsets.UTF_8).split("\n"))
                    .hasSize(3002);
        }
    }

    /** The same square with steps 11-13 magnetically disturbed, 12 and 13 of them bridged. */
    static ExportTrack disturbedTrack(LocalTangentPlane anchor) {
        List<TrackPoint> pts = new ArrayList<>(track(anchor).points());
        for (int i = 11; i <= 13; i++) {
            TrackPoint p = pts.get(i);
            pts.set(i, new TrackPoint(p.timeS(), p.east(), p.north(), false, true, i >= 12));
        }
        return new ExportTrack("disturbed", START, pts, anchor);
    }

    @Test
    void disturbedAndBridgedStepsAreMarkedInEveryPerPointFormat() throws Exception {
        String[] rows = new String(write(ExportFormat.CSV, disturbedTrack(null)), StandardCharsets.UTF_8).split("\n");
        assertThat(rows[11]).endsWith(",false,false,false"); // point 10
        assertThat(rows[12]).endsWith(",false,true,false");
        assertThat(rows[13]).endsWith(",false,true,true");
        JsonNode props = new ObjectMapper()
                .readTree(write(ExportFormat.GEOJSON, disturbedTrack(null)))
                .at("/features/0/properties");
        assertThat(props.get("disturbed").get(11).asBoolean()).isTrue();
        assertThat(props.get("disturbed").get(10).asBoolean()).isFalse();
        assertThat(props.get("bridged").get(12).asBoolean()).isTrue();
        assertThat(props.get("bridged").get(11).asBoolean()).isFalse();
        assertThat(props.get("bridged")).hasSize(props.get("t_s").size());
        // a walk with no disturbed step has neither array (absent: none)
        JsonNode clean = new ObjectMapper()
                .readTree(write(ExportFormat.GEOJSON, track(null)))
                .at("/features/0/properties");
        assertThat(clean.has("disturbed")).isFalse();
        assertThat(clean.has("bridged")).isFalse();
        byte[] gpx = write(ExportFormat.GPX, disturbedTrack(ANCHOR));
        gpxSchema().newValidator().validate(new StreamSource(new ByteArrayInputStream(gpx)));
        NodeList types = parse(gpx).getElementsByTagNameNS(GpxWriter.NS, "type");
        List<String> values = new ArrayList<>();
        for (int i = 0; i < types.getLength(); i++) {
            values.add(types.item(i).getTextContent());
        }
        assertThat(values).containsExactly("walking", "disturbed", "bridged", "bridged", "interpolated");
    }

    @Test
    void latLonFormatsNeedAnAnchor() {
        assertThatThrownBy(() -> write(ExportFormat.GPX, track(null)))
                .isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("geodetic anchor");
        assertThatThrownBy(() -> write(ExportFormat.KML, track(null))).hasMessageContaining("KML");
    }

    @Test
    void formatFromFileName() {
        assertThat(ExportFormat.fromFileName("walk.GPX")).contains(ExportFormat.GPX);
        assertThat(ExportFormat.fromFileName("walk.json")).contains(ExportFormat.GEOJSON);
        assertThat(ExportFormat.fromFileName("walk.txt")).isEmpty();
    }

    private static Document parse(byte[] xml) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        return f.newDocumentBuilder().parse(new ByteArrayInputStream(xml));
    }
}
