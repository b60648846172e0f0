package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.output.TruthJson;

class SimulateCommandTest {

    @Test
    void writesTheThreeFilesDeterministically(@TempDir Path dir) throws Exception {
        Path a = dir.resolve("a");
        Path b = dir.resolve("b");
        assertThat(Main.run(
                        "simulate",
                        "straight",
                        "--seed",
                        "5",
                        "--out",
                        a.toString(),
                        "--length",
                        "30",
                        "--loss-profile",
                        "harsh",
                        "--dialect",
                        "tinyos2"))
                .isZero();
        assertThat(Main.run(
                        "simulate",
                        "straight",
                        "--seed",
                        "5",
                        "--out",
                        b.toString(),
                        "--length",
                        "30",
                        "--loss-profile",
                        "harsh",
                        "--dialect",
                        "tinyos2"))
                .isZero();
        for (String f : new String[] {"capture.uart", "listener.uart", "truth.json"}) {
            assertThat(Files.size(a.resolve(f))).as(f).isPositive();
            assertThat(Files.readAllBytes(a.resolve(f))).as(f).isEqualTo(Files.readAllBytes(b.resolve(f)));
        }
        GroundTruth t = TruthJson.read(a.resolve("truth.json"));
        assertThat(t.scenario()).isEqualTo("straight");
        assertThat(t.profile()).isEqualTo("harsh");
        assertThat(t.dialect()).isEqualTo("tinyos2");
        assertThat(t.walkDistanceM()).isCloseTo(30, org.assertj.core.data.Offset.offset(1e-3));
    }

    @Test
    void optionsReachTheSpec(@TempDir Path dir) throws Exception {
        assertThat(Main.run(
                        "simulate",
                        "track",
                        "--seed",
                        "1",
                        "--out",
                        dir.toString(),
                        "--laps",
                        "1",
                        "--k",
                        "0.52",
                        "--loss-profile",
                        "clean",
                        "--subject",
                        "A",
                        "--no-calibration-walk"))
                .isZero();
        GroundTruth t = TruthJson.read(dir.resolve("truth.json"));
        assertThat(t.subject().k()).isEqualTo(0.52);
        assertThat(t.subject().name()).isEqualTo("A");
        assertThat(t.calibration().present()).isFalse();
        assertThat(t.totalDistanceM()).isCloseTo(400, org.assertj.core.data.Offset.offset(0.05));
        assertThat(t.summary().linesMissing()).isZero();
    }

    @Test
    void magneticAndMountingOptions(@TempDir Path dir) throws Exception {
        assertThat(Main.run(
                        "simulate",
                        "straight",
                        "--seed",
                        "2",
                        "--out",
                        dir.toString(),
                        "--length",
                        "20",
                        "--declination",
                        "2.5",
                        "--inclination",
                        "60",
                        "--total-field",
                        "48",
                        "--no-body-iron",
                        "--mounting",
                        "3,-1,0.5",
                        "--raw",
                        "--pace-change",
                        "5:1.3"))
                .isZero();
        GroundTruth t = TruthJson.read(dir.resolve("truth.json"));
        assertThat(t.magnetic().declinationDeg()).isEqualTo(2.5);
        assertThat(t.magnetic().inclinationDeg()).isEqualTo(60);
        assertThat(t.magnetic().totalFieldUt()).isEqualTo(48);
        assertThat(t.magnetic().hardIronUt()).containsExactly(0, 0, 0);
        assertThat(t.mounting().yawDeg()).isEqualTo(3);
        assertThat(t.mounting().headingCorrectionDeg()).isEqualTo(-3);
        assertThat(t.lines()).anyMatch(l -> l.kind().equals("R"));
        assertThat(t.steps()).anyMatch(s -> s.pace() > 1.2);
    }

    @Test
    void strongSteelAlongTheWalkIsInTheTruth(@TempDir Path dir) throws Exception {
        assertThat(Main.run("simulate", "building", "--seed", "3", "--out", dir.toString(), "--disturbances", "strong"))
                .isZero();
        GroundTruth t = TruthJson.read(dir.resolve("truth.json"));
        assertThat(t.magnetic().dipoles()).hasSizeGreaterThan(5);
        double lo =
                t.steps().stream().mapToDouble(s -> s.field().fieldUt()).min().orElseThrow();
        double hi =
                t.steps().stream().mapToDouble(s -> s.field().fieldUt()).max().orElseThrow();
        assertThat(lo).isLessThan(45);
        assertThat(hi).isGreaterThan(60).isLessThan(100);
        assertThat(t.steps()).anyMatch(s -> Math.abs(s.field().headingDeg()) > 10);
        Path none = dir.resolve("none");
        assertThat(Main.run("simulate", "building", "--seed", "3", "--out", none.toString(), "--disturbances", "none"))
                .isZero();
        GroundTruth c = TruthJson.read(none.resolve("truth.json"));
        assertThat(c.magnetic().dipoles()).isEmpty();
        assertThat(c.steps())
                .allSatisfy(s -> assertThat(s.field().disturbanceUt()).isZero());
        // the default keeps the site's own mild steel (a few uT at the fire doors)
        Path site = dir.resolve("site");
        assertThat(Main.run("simulate", "building", "--seed", "3", "--out", site.toString()))
                .isZero();
        GroundTruth d = TruthJson.read(site.resolve("truth.json"));
        assertThat(d.steps())
                .anyMatch(s -> s.field().disturbanceUt() > 2)
                .allSatisfy(s -> assertThat(s.field().disturbanceUt()).isLessThan(8));
    }

    @Test
    void badArgumentsAreOneLineAndExitTwo(@TempDir Path dir) {
        PrintStream old = System.err;
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        System.setErr(new PrintStream(err, true));
        try {
            assertThat(Main.run("simulate", "moon", "--seed", "1", "--out", dir.toString()))
                    .isEqualTo(2);
            assertThat(Main.run("simulate", "track", "--seed", "1", "--out", dir.toString(), "--loss-profile", "x"))
                    .isEqualTo(2);
            assertThat(Main.run("simulate", "track", "--seed", "1", "--out", dir.toString(), "--k", "7"))
                    .isEqualTo(2);
            assertThat(Main.run("simulate", "polyline", "--seed", "1", "--out", dir.toString(), "--points", "1,2;x"))
                    .isEqualTo(2);
            assertThat(Main.run("simulate", "track", "--seed", "1", "--out", dir.toString(), "--disturbances", "iron"))
                    .isEqualTo(2);
        } finally {
            System.setErr(old);
        }
        String[] lines = err.toString().strip().split("\n");
        assertThat(lines).hasSize(5);
        assertThat(lines).allSatisfy(l -> assertThat(l).startsWith("simulate: ").doesNotContain("Exception"));
    }
}
