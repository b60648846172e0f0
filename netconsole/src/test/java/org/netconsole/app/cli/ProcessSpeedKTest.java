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
 * {@code process --k} sizes the calibration circle's centripetal correction with that K's speed: a slower
 * walker's circle (K 0.45 where the typical K is 0.55) tilts its stride means less, so the circle's fitted
 * centre moves.
 */
class ProcessSpeedKTest {

    @TempDir
    Path dir;

    private JsonNode calibration(Path capture, String k) throws Exception {
        Path out = dir.resolve("k" + k);
        DrCommandsTest.Run r = DrCommandsTest.run("process", capture.toString(), "--out", out.toString(), "--k", k);
        assertThat(r.code()).as(r.err()).isZero();
        return new ObjectMapper()
                .readTree(out.resolve("summary.json").toFile())
                .get("sessions")
                .get(0)
                .get("calibration");
    }

    @Test
    void theCalibratedKSizesTheCirclesCentripetalCorrection() throws Exception {
        SimulationResult sim = FieldTest.run(ScenarioSpec.letterN(20), 1, LossProfile.CLEAN, Dialect.TINYOS1);
        Path cap = dir.resolve("n.uart");
        Files.write(cap, sim.relayCapture());
        JsonNode typical = calibration(cap, "0.55");
        JsonNode slow = calibration(cap, "0.45");
        // 0.55 -> 0.45 is 18 % less speed in the circle: its centre moves by about a tenth of a microtesla
        double moved = Math.hypot(
                slow.get("xoff").asDouble() - typical.get("xoff").asDouble(),
                slow.get("yoff").asDouble() - typical.get("yoff").asDouble());
        assertThat(moved).isGreaterThan(0.05);
        assertThat(calibration(cap, "0.55")).isEqualTo(typical);
    }
}
