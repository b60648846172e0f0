package org.netconsole.maps.draw;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.MapDefinition;
import org.netconsole.maps.MapLibrary;
import org.netconsole.maps.MapSidecar;
import org.netconsole.maps.PixelTransform;
import org.netconsole.maps.matching.WalkableMask;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.Scenarios;
import org.netconsole.sim.site.Vec2;

/**
 * With {@code -Dnetconsole.maps.regenerate=true}: draws the bundled maps into
 * src/main/resources. Always: checks that the committed maps are what the generator draws from the
 * simulator's current geometry, and that the simulated walks run where the maps say one can walk.
 */
class BundledMapsTest {

    static final Path OUT = Path.of("src/main/resources/org/netconsole/maps/bundled");

    @Test
    void committedMapsMatchTheSimulatorGeometry() throws Exception {
        List<BundledMaps.Generated> gen = BundledMaps.all();
        if (Boolean.getBoolean("netconsole.maps.regenerate")) {
            Files.createDirectories(OUT);
            List<String> ids = new ArrayList<>();
            for (BundledMaps.Generated g : gen) {
                MapDefinition d = g.definition();
                ImageIO.write(g.image(), "png", OUT.resolve(d.imageFile()).toFile());
                try (OutputStream o = Files.newOutputStream(OUT.resolve(d.id() + MapSidecar.SUFFIX))) {
                    MapSidecar.write(d, o);
                }
                ids.add(d.id());
            }
            Files.writeString(
                    OUT.resolve("index.txt"),
                    "# bundled maps, drawn by BundledMapsTest (docs/MAPS.md)\n" + String.join("\n", ids) + "\n");
        }
        MapLibrary lib = new MapLibrary(null);
        assertThat(MapLibrary.bundledIds()).containsExactly("stadium", "building", "test-area");
        for (BundledMaps.Generated g : gen) {
            GeoMap m = lib.load(g.definition().id());
            MapDefinition want = g.definition(), got = m.definition();
            assertThat(got.name()).isEqualTo(want.name());
            assertThat(got.imageWidth()).isEqualTo(want.imageWidth());
            assertThat(got.imageHeight()).isEqualTo(want.imageHeight());
            assertClose(got.transform(), want.transform());
            assertThat(got.landmarks()).hasSameSizeAs(want.landmarks());
            for (int i = 0; i < want.landmarks().size(); i++) {
                assertThat(got.landmarks().get(i).label())
                        .isEqualTo(want.landmarks().get(i).label());
                assertThat(got.landmarks()
                                .get(i)
                                .position()
                                .distanceTo(want.landmarks().get(i).position()))
                        .isLessThan(1e-9);
            }
        }
    }

    private static void assertClose(PixelTransform a, PixelTransform b) {
        double[] x = {a.ex(), a.ey(), a.e0(), a.nx(), a.ny(), a.n0()};
        double[] y = {b.ex(), b.ey(), b.e0(), b.nx(), b.ny(), b.n0()};
        for (int i = 0; i < x.length; i++) {
            assertThat(x[i]).isCloseTo(y[i], within(1e-9));
        }
    }

    /** Samples a scenario's path every 10 cm, skipping the calibration circle. */
    static List<LocalPoint> walkedPath(ScenarioSpec spec) {
        Scenarios.Layout layout = Scenarios.layout(spec);
        var path = layout.plan().path();
        List<LocalPoint> out = new ArrayList<>();
        for (double s = layout.calibrationLengthM(); s <= path.length(); s += 0.1) {
            Vec2 v = path.pointAt(s);
            out.add(new LocalPoint(v.east(), v.north()));
        }
        return out;
    }

    @Test
    void theBuildingWalkNeverCrossesAWallOfTheBuildingMap() throws Exception {
        GeoMap m = new MapLibrary(null).load("building");
        WalkableMask mask = WalkableMask.fromImage(m.image(), m.transform());
        List<LocalPoint> walk = walkedPath(ScenarioSpec.building());
        for (int i = 1; i < walk.size(); i++) {
            LocalPoint a = walk.get(i - 1), b = walk.get(i);
            assertThat(mask.clear(a.east(), a.north(), b.east(), b.north()))
                    .as("walk at %s", b)
                    .isTrue();
        }
        // and the plan does have walls where the walk turns: the corridor is closed to the south
        assertThat(mask.clear(10, 19.5, 10, 16)).isFalse();
        assertThat(mask.wallShare()).isBetween(0.005, 0.2);
    }

    @Test
    void theTrackWalkRunsOnLaneOneOfTheStadiumMap() throws Exception {
        GeoMap m = new MapLibrary(null).load("stadium");
        for (LocalPoint p : walkedPath(ScenarioSpec.track(1))) {
            var px = m.transform().toPixel(p);
            int rgb = m.image().getRGB((int) px.x(), (int) px.y()) & 0xffffff;
            // on the track surface or on the measuring line painted over it: red or blue dominates, never grass
            int r = rgb >> 16, g = (rgb >> 8) & 0xff, bl = rgb & 0xff;
            assertThat(r > g + 30 || bl > g + 20).as("pixel %06x at %s", rgb, p).isTrue();
        }
    }

    @Test
    void theStraightWalkRunsOnTheTestAreaWalkway() throws Exception {
        GeoMap m = new MapLibrary(null).load("test-area");
        for (LocalPoint p : walkedPath(ScenarioSpec.straight(75))) {
            var px = m.transform().toPixel(p);
            int rgb = m.image().getRGB((int) px.x(), (int) px.y()) & 0xffffff;
            int r = rgb >> 16, g = (rgb >> 8) & 0xff, b = rgb & 0xff;
            assertThat(g > r + 15 && g > b + 15)
                    .as("lawn: pixel %06x at %s", rgb, p)
                    .isFalse();
        }
    }
}
