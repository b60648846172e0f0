package org.netconsole.maps;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.core.JacksonException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * Reads and writes the JSON sidecar of a map image ({@code <name>.map.json}). The transform is stored
 * the way a person checks it: origin pixel, metres per pixel and rotation for a similarity, the six
 * affine coefficients otherwise. See docs/MAPS.md for the format.
 */
public final class MapSidecar {

    public static final String FORMAT = "netconsole-map";
    public static final int VERSION = 1;
    public static final String SUFFIX = ".map.json";

    private static final ObjectMapper JSON = new ObjectMapper()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .setSerializationInclusion(JsonInclude.Include.NON_NULL);

    record Xy(Double x, Double y) {}

    record En(Double east, Double north) {}

    record Geo(Double latDeg, Double lonDeg, Double heightM) {}

    record Affine(Double ex, Double ey, Double e0, Double nx, Double ny, Double n0) {}

    record Transform(Xy originPixel, Double metresPerPixel, Double rotationDeg, Affine affine) {}

    record Cp(String label, Xy pixel, En local, Geo geodetic) {}

    record Lm(String label, Double east, Double north) {}

    record Json(
            String format,
            Integer version,
            String id,
            String name,
            String description,
            String image,
            Integer imageWidth,
            Integer imageHeight,
            Transform transform,
            Geo anchor,
            List<Cp> controlPoints,
            List<Lm> landmarks) {}

    private MapSidecar() {}

    public static void write(MapDefinition d, OutputStream out) throws IOException {
        PixelTransform t = d.transform();
        Transform tj;
        if (t.anisotropy() < 1e-9 && !t.isMirrored()) {
            PixelPoint o = t.originPixel();
            tj = new Transform(new Xy(o.x(), o.y()), t.metresPerPixel(), t.rotationDeg(), null);
        } else {
            tj = new Transform(null, null, null, new Affine(t.ex(), t.ey(), t.e0(), t.nx(), t.ny(), t.n0()));
        }
        List<Cp> cps = new ArrayList<>();
        for (PixelControlPoint p : d.controlPoints()) {
            cps.add(new Cp(
                    p.label(),
                    new Xy(p.pixel().x(), p.pixel().y()),
                    p.local() == null
                            ? null
                            : new En(p.local().east(), p.local().north()),
                    p.geodetic() == null ? null : geo(p.geodetic())));
        }
        Json j = new Json(
                FORMAT,
                VERSION,
                d.id(),
                d.name(),
                d.description(),
                d.imageFile(),
                d.imageWidth(),
                d.imageHeight(),
                tj,
                d.anchor() == null ? null : geo(d.anchor().anchor()),
                cps.isEmpty() ? null : cps,
                d.landmarks().isEmpty()
                        ? null
                        : d.landmarks().stream()
                                .map(l -> new Lm(
                                        l.label(),
                                        l.position().east(),
                                        l.position().north()))
                                .toList());
        JSON.writeValue(out, j);
    }

    private static Geo geo(GeodeticPoint g) {
        return new Geo(g.latDeg(), g.lonDeg(), g.heightM());
    }

    /**
     * @param where names the sidecar in error messages (a path or resource name)
     * @throws MapException when the JSON is unreadable or a required field is missing or invalid
     */
    public static MapDefinition read(InputStream in, String where) throws MapException {
        Json j;
        try {
            j = JSON.readValue(in, Json.class);
        } catch (JacksonException e) {
            String msg = e.getOriginalMessage();
            throw new MapException(
                    "map sidecar " + where + " is not valid JSON: "
                            + (msg == null
                                    ? e.getClass().getSimpleName()
                                    : msg.lines().findFirst().orElse("")),
                    e);
        } catch (IOException e) {
            throw new MapException("cannot read map sidecar " + where + ": " + e.getMessage(), e);
        }
        if (j == null) {
            throw new MapException("map sidecar " + where + " is empty");
        }
        if (!FORMAT.equals(j.format())) {
            throw new MapException("map sidecar " + where + " is not a NetConsole map (format '" + j.format() + "')");
        }
        if (j.version() == null || j.version() > VERSION) {
            throw new MapException("map sidecar " + where + " has version " + j.version()
                    + ", this NetConsole reads version " + VERSION);
        }
        try {
            PixelTransform t = transform(j.transform());
            LocalTangentPlane anchor = null;
            if (j.anchor() != null) {
                anchor = new LocalTangentPlane(geodetic(j.anchor(), "anchor"));
            }
            List<PixelControlPoint> cps = new ArrayList<>();
            if (j.controlPoints() != null) {
                for (Cp c : j.controlPoints()) {
                    PixelPoint px = new PixelPoint(
                            need(c.pixel() == null ? null : c.pixel().x(), "controlPoints.pixel.x"),
                            need(c.pixel() == null ? null : c.pixel().y(), "controlPoints.pixel.y"));
                    LocalPoint local = c.local() == null
                            ? null
                            : new LocalPoint(
                                    need(c.local().east(), "east"),
                                    need(c.local().north(), "north"));
                    GeodeticPoint g = c.geodetic() == null ? null : geodetic(c.geodetic(), "control point");
                    cps.add(new PixelControlPoint(c.label(), px, local, g));
                }
            }
            List<Landmark> lms = new ArrayList<>();
            if (j.landmarks() != null) {
                for (Lm l : j.landmarks()) {
                    lms.add(new Landmark(
                            l.label(),
                            new LocalPoint(need(l.east(), "landmarks.east"), need(l.north(), "landmarks.north"))));
                }
            }
            return new MapDefinition(
                    j.id(),
                    j.name(),
                    j.description(),
                    j.image(),
                    j.imageWidth() == null ? 0 : j.imageWidth(),
                    j.imageHeight() == null ? 0 : j.imageHeight(),
                    t,
                    anchor,
                    cps,
                    lms);
        } catch (IllegalArgumentException e) {
            throw new MapException("map sidecar " + where + ": " + e.getMessage(), e);
        }
    }

    private static PixelTransform transform(Transform t) {
        if (t == null) {
            throw new IllegalArgumentException("missing 'transform'");
        }
        if (t.affine() != null) {
            Affine a = t.affine();
            return new PixelTransform(
                    need(a.ex(), "affine.ex"),
                    need(a.ey(), "affine.ey"),
                    need(a.e0(), "affine.e0"),
                    need(a.nx(), "affine.nx"),
                    need(a.ny(), "affine.ny"),
                    need(a.n0(), "affine.n0"));
        }
        if (t.originPixel() == null) {
            throw new IllegalArgumentException(
                    "transform needs 'originPixel', 'metresPerPixel' and 'rotationDeg', or 'affine'");
        }
        return PixelTransform.similarity(
                new PixelPoint(
                        need(t.originPixel().x(), "originPixel.x"),
                        need(t.originPixel().y(), "originPixel.y")),
                need(t.metresPerPixel(), "metresPerPixel"),
                t.rotationDeg() == null ? 0 : t.rotationDeg());
    }

    private static GeodeticPoint geodetic(Geo g, String what) {
        return new GeodeticPoint(
                need(g.latDeg(), what + ".latDeg"),
                need(g.lonDeg(), what + ".lonDeg"),
                g.heightM() == null ? 0 : g.heightM());
    }

    private static double need(Double v, String field) {
        if (v == null) {
            throw new IllegalArgumentException("missing '" + field + "'");
        }
        return v;
    }
}
