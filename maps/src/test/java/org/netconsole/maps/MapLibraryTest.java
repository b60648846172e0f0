package org.netconsole.maps;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.maps.geo.LocalTangentPlane;

class MapLibraryTest {

    @TempDir
    Path dir;

    private Path png(String name, int w, int h) throws Exception {
        Path p = dir.resolve(name);
        ImageIO.write(new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB), "png", p.toFile());
        return p;
    }

    @Test
    void sidecarRoundTripsSimilarityAffineAnchorAndControlPoints() throws Exception {
        MapDefinition sim = new MapDefinition(
                "yard",
                "Yard",
                "d",
                "yard.png",
                640,
                480,
                PixelTransform.similarity(new PixelPoint(320.5, 240.25), 0.05, 12.5),
                LocalTangentPlane.at(46.2, 6.1),
                List.of(
                        PixelControlPoint.metres("door", 10, 20, 1.5, 2.5),
                        PixelControlPoint.latLon("gate", 30, 40, 46.2001, 6.1002)),
                List.of(new Landmark("door B", new LocalPoint(3.25, -1.5))));
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        MapSidecar.write(sim, out);
        String json = out.toString(StandardCharsets.UTF_8);
        assertThat(json).contains("\"metresPerPixel\"").doesNotContain("\"affine\"");
        MapDefinition back = MapSidecar.read(new ByteArrayInputStream(out.toByteArray()), "test");
        assertThat(back.transform().metresPerPixel()).isCloseTo(0.05, within(1e-12));
        assertThat(back.transform().rotationDeg()).isCloseTo(12.5, within(1e-9));
        assertThat(back.transform().originPixel().x()).isCloseTo(320.5, within(1e-9));
        assertThat(back.anchor()).isEqualTo(sim.anchor());
        assertThat(back.controlPoints()).isEqualTo(sim.controlPoints());
        assertThat(back.landmarks()).isEqualTo(sim.landmarks());

        MapDefinition aff = sim.withTransform(new PixelTransform(0.051, 0.001, 3, 0.0, -0.05, 7), List.of());
        out.reset();
        MapSidecar.write(aff, out);
        assertThat(out.toString(StandardCharsets.UTF_8)).contains("\"affine\"");
        assertThat(MapSidecar.read(new ByteArrayInputStream(out.toByteArray()), "t")
                        .transform())
                .isEqualTo(aff.transform());
    }

    @Test
    void importThenLoadFromTheUserDirectory() throws Exception {
        Path img = png("plan.png", 200, 100);
        MapLibrary lib = new MapLibrary(dir.resolve("maps"));
        lib.importImage(
                img,
                "plan",
                "Ground floor",
                PixelTransform.similarity(new PixelPoint(0, 100), 0.1, 0),
                null,
                List.of());
        GeoMap m = lib.load("plan");
        assertThat(m.bundled()).isFalse();
        assertThat(m.image().getWidth()).isEqualTo(200);
        assertThat(m.definition().corners()[2]).isEqualTo(new LocalPoint(20, 0));
        assertThat(lib.list()).anyMatch(e -> e.id().equals("plan") && !e.bundled());
    }

    @Test
    void errorsNameTheFileAndTheProblem() throws Exception {
        Path maps = Files.createDirectories(dir.resolve("maps"));
        MapLibrary lib = new MapLibrary(maps);
        assertThatThrownBy(() -> lib.load("nothing"))
                .isInstanceOf(MapException.class)
                .hasMessageContaining("no map with id 'nothing'");

        Files.writeString(maps.resolve("broken.map.json"), "{\"format\": \"netconsole-map\", \"version\": 1,");
        assertThatThrownBy(() -> lib.load("broken"))
                .isInstanceOf(MapException.class)
                .hasMessageContaining("broken.map.json")
                .hasMessageContaining("not valid JSON");
        assertThat(lib.problems()).hasSize(1);

        Files.writeString(maps.resolve("other.map.json"), "{\"format\": \"geojson\"}");
        assertThatThrownBy(() -> lib.load("other")).hasMessageContaining("not a NetConsole map");

        String sidecar = "{\"format\":\"netconsole-map\",\"version\":1,\"id\":\"noimg\",\"image\":\"noimg.png\","
                + "\"imageWidth\":10,\"imageHeight\":10,\"transform\":{\"originPixel\":{\"x\":0,\"y\":0},"
                + "\"metresPerPixel\":1,\"rotationDeg\":0}}";
        Files.writeString(maps.resolve("noimg.map.json"), sidecar);
        assertThatThrownBy(() -> lib.load("noimg")).hasMessageContaining("does not exist");

        Files.writeString(maps.resolve("noimg.png"), "not a png at all");
        assertThatThrownBy(() -> lib.load("noimg")).hasMessageContaining("not a readable PNG or JPEG");

        ImageIO.write(
                new BufferedImage(12, 10, BufferedImage.TYPE_INT_RGB),
                "png",
                maps.resolve("noimg.png").toFile());
        assertThatThrownBy(() -> lib.load("noimg"))
                .hasMessageContaining("12x10 px")
                .hasMessageContaining("10x10");

        Files.writeString(
                maps.resolve("nomp.map.json"),
                sidecar.replace("\"metresPerPixel\":1,", "").replace("noimg", "nomp"));
        assertThatThrownBy(() -> lib.load("nomp")).hasMessageContaining("missing 'metresPerPixel'");

        assertThatThrownBy(() -> lib.importImage(
                        Files.writeString(dir.resolve("x.gif"), "x"),
                        "x",
                        "x",
                        PixelTransform.similarity(new PixelPoint(0, 0), 1, 0),
                        null,
                        List.of()))
                .hasMessageContaining("PNG or JPEG");
    }
}
