package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;

/**
 * {@code process --inclination}: the site's dip takes the body's iron turned by the trunk's lean out of a one-way
 * calibration circle (a sideways move of its centre, said in the calibration note and kept in the parameters);
 * without it nothing changes; an inclination no site has is refused in one line.
 */
class ProcessInclinationTest {

    @TempDir
    Path dir;

    private JsonNode summary(Path capture, String... extra) throws Exception {
        Path out = dir.resolve("o" + extra.length + String.join("", extra));
        String[] args = new String[4 + extra.length];
        args[0] = "process";
        args[1] = capture.toString();
        args[2] = "--out";
        args[3] = out.toString();
        System.arraycopy(extra, 0, args, 4, extra.length);
        DrCommandsTest.Run r = DrCommandsTest.run(args);
        assertThat(r.code()).as(r.err()).isZero();
        return new ObjectMapper().readTree(out.resolve("summary.json").toFile());
    }

    @Test
    void theInclinationMovesAOneWayCirclesCentreSideways() throws Exception {
        SimulationResult sim = FieldTest.run(ScenarioSpec.letterN(20), 1, LossProfile.CLEAN, Dialect.TINYOS1);
        Path cap = dir.resolve("n.uart");
        Files.write(cap, sim.relayCapture());
        JsonNode plain = summary(cap);
        JsonNode dip = summary(cap, "--inclination", "65");
        JsonNode a = plain.get("sessions").get(0).get("calibration");
        JsonNode b = dip.get("sessions").get(0).get("calibration");
        assertThat(plain.get("parameters").has("inclination_deg")).isFalse();
        assertThat(dip.get("parameters").get("inclination_deg").asDouble()).isEqualTo(65);
        assertThat(a.get("note").asText()).doesNotContain("lean");
        assertThat(b.get("note").asText()).contains("lean").contains("inclination 65.0 deg");
        assertThat(Math.abs(b.get("yoff").asDouble() - a.get("yoff").asDouble()))
                .isGreaterThan(0.001);
    }

    @Test
    void anInclinationNoSiteHasIsRefusedInOneLine() throws Exception {
        Path cap = dir.resolve("n.uart");
        Files.write(
                cap,
                FieldTest.run(ScenarioSpec.letterN(20), 1, LossProfile.CLEAN, Dialect.TINYOS1)
                        .relayCapture());
        DrCommandsTest.Run r = DrCommandsTest.run(
                "process", cap.toString(), "--out", dir.resolve("x").toString(), "--inclination", "90");
        assertThat(r.code()).isNotZero();
        assertThat(r.err().strip())
                .contains("--inclination")
                .contains("not a magnetic inclination")
                .doesNotContain("\n");
        DrCommandsTest.Run k =
                DrCommandsTest.run("calibrate-k", cap.toString(), "--distance", "20", "--inclination", "-91");
        assertThat(k.code()).isNotZero();
        assertThat(k.err()).contains("not a magnetic inclination");
    }
}
