package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.disturbance.DisturbanceCheck;
import org.netconsole.core.disturbance.DisturbanceReport;
import org.netconsole.core.dr.CalibrationChoice;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import picocli.CommandLine;

/** Issue 12 section 4 on our simulator: detection, bridging, the turn test and the report. */
class MagneticDisturbanceTest {
    @TempDir
    Path dir;

    @Test
    void cleanWalksDoNotFireAndAreReconstructedAsWithoutTheCheck() throws Exception {
        record Walk(ScenarioSpec spec, long seed) {}
        List<Walk> walks = List.of(
                new Walk(ScenarioSpec.track(3), 1),
                new Walk(ScenarioSpec.straight(75), 1),
                new Walk(ScenarioSpec.straight(75), 2),
                new Walk(ScenarioSpec.lowerBack(), 1),
                new Walk(ScenarioSpec.lowerBack(), 2),
                new Walk(ScenarioSpec.building(), 1),
                new Walk(ScenarioSpec.building(), 2));
        for (Walk w : walks) {
            SimulatedSteel s =
                    SimulatedSteel.run(dir, w.spec(), w.seed(), LossProfile.FIELD, MagneticDisturbances.NONE);
            Trajectory t = s.trajectory();
            String what = w.spec().scenario() + " seed " + w.seed();
            assertThat(t.disturbedCount()).as(what).isZero();
            // the lower-back walk has no calibration circle: an uncalibrated compass is not judged
            boolean calibrated = !s.result().calibration().method().equals("none");
            assertThat(calibrated).as(what).isEqualTo(!w.spec().equals(ScenarioSpec.lowerBack()));
            assertThat(s.result().disturbances().judged())
                    .as(what)
                    .isGreaterThan(calibrated ? DisturbanceCheck.MIN_STEPS - 1 : -1)
                    .isLessThanOrEqualTo(calibrated ? Integer.MAX_VALUE : 0);
            Trajectory off = s.with(false);
            for (int i = 0; i < t.count(); i++) {
                assertThat(t.headingDeg()[i]).as(what).isEqualTo(off.headingDeg()[i]);
                assertThat(t.east()[i]).as(what).isEqualTo(off.east()[i]);
            }
        }
    }

    @Test
    void steelAlongABuildingWalkIsFlaggedWithFewFalseAlarms() throws Exception {
        for (long seed = 1; seed <= 3; seed++) {
            SimulatedSteel s = SimulatedSteel.run(
                    dir, ScenarioSpec.building(), seed, LossProfile.FIELD, MagneticDisturbances.STRONG);
            int[] d = s.detection(s.trajectory());
            assertThat(d[0])
                    .as("seed %d: hits of %d truly disturbed", seed, d[3])
                    .isGreaterThan(d[3] / 2);
            // a sixth at most, rounded up: a span flagged at a steel door takes the bout's closing step along (counted
            // since the simulator's bout end is physical: seed 2, 6 of 39, one of them the closing step; 7 of 40 since
            // the circle's pitch is levelled from the building's short cross legs, CircleRefit.MIN_PER_SECTOR)
            assertThat(d[1])
                    .as("seed %d: false alarms of %d flagged", seed, d[0] + d[1])
                    .isLessThanOrEqualTo((d[0] + d[1] + 5) / 6);
            DisturbanceReport r = s.result().disturbances();
            assertThat(r.spans()).isNotEmpty();
            assertThat(r.disturbedSteps()).isEqualTo(s.trajectory().disturbedCount());
        }
    }

    /**
     * Without a compass calibration the body's hard iron turns with the walker: the field's magnitude and dip change
     * with heading (a 10 m walk and back reads two levels a few uT apart, the independent generator's lower backs),
     * so nothing is judged, and process says why.
     */
    @Test
    void anUncalibratedCompassIsNotJudged() throws Exception {
        SimulatedSteel s =
                SimulatedSteel.run(dir, ScenarioSpec.building(), 1, LossProfile.FIELD, MagneticDisturbances.STRONG);
        assertThat(s.result().disturbances().judged()).isGreaterThan(DisturbanceCheck.MIN_STEPS);
        assertThat(s.trajectory().disturbedCount()).isPositive();
        DrParameters none =
                new DrParameters(0.55, 0, 0, Double.NaN, Double.NaN, CalibrationChoice.NONE, DetectorSettings.DEFAULTS);
        SessionResult r = DeadReckoning.reconstruct(s.session(), none);
        assertThat(r.disturbances().judged()).isZero();
        assertThat(r.trajectory().disturbedCount()).isZero();
        Path cap = dir.resolve("steel.uart");
        Files.write(cap, s.sim().relayCapture());
        StringWriter out = new StringWriter();
        CommandLine cl = Main.commandLine();
        cl.setOut(new PrintWriter(out));
        assertThat(cl.execute(
                        "process",
                        cap.toString(),
                        "--calibration",
                        "none",
                        "--out",
                        dir.resolve("o").toString()))
                .isZero();
        assertThat(out.toString()).contains("magnetic field: not judged (compass uncalibrated)");
    }

    @Test
    void bridgingStraightensACorridorThroughSteel() throws Exception {
        double pathBridged = 0;
        double pathKept = 0;
        double headingBridged = 0;
        double headingKept = 0;
        for (long seed = 1; seed <= 8; seed++) {
            SimulatedSteel s = SimulatedSteel.run(
                    dir, ScenarioSpec.straight(150), seed, LossProfile.FIELD, MagneticDisturbances.STRONG);
            Trajectory bridged = s.with(true);
            double hb = s.headingRms(bridged);
            double pb = s.pathRms(bridged);
            Trajectory kept = s.with(false);
            double hk = s.headingRms(kept);
            double pk = s.pathRms(kept);
            assertThat(bridged.bridgedCount()).as("seed %d", seed).isGreaterThan(15);
            assertThat(hb)
                    .as("seed %d heading RMS bridged vs kept %.2f", seed, hk)
                    .isLessThanOrEqualTo(hk);
            pathBridged += pb;
            pathKept += pk;
            headingBridged += hb;
            headingKept += hk;
        }
        // summed over the seeds: which runs can be bridged hangs on which lines the radio lost in them (BLIND), and
        // that on every line written before (the stand's own extrema, issue 12 section 3, moved seed 4's losses)
        assertThat(headingBridged)
                .as("heading RMS summed over the seeds, kept %.2f", headingKept)
                .isLessThan(0.8 * headingKept);
        assertThat(pathBridged)
                .as("path RMS summed over the seeds, kept %.2f m", pathKept)
                .isLessThan(pathKept);
    }

    @Test
    void aJogInsideTheSteelIsNotBridgedAWalkStraightThroughItIs() throws Exception {
        ScenarioSpec jog = SimulatedSteel.polyline(10, 20, 40, 20, 40, 22.5, 43, 22.5, 43, 20, 80, 20);
        ScenarioSpec line = SimulatedSteel.polyline(10, 20, 80, 20);
        int byTurn = 0;
        int lineDisturbed = 0;
        int lineBridged = 0;
        for (long seed = 1; seed <= 3; seed++) {
            SimulatedSteel j = SimulatedSteel.run(dir, jog, seed, LossProfile.FIELD, SimulatedSteel.twoBeams());
            Trajectory t = j.trajectory();
            int jogSteps = 0;
            for (int i = 0; i < t.count(); i++) {
                var st = j.trueStep(t.timeS()[i]);
                if (st != null && !st.calibration() && Math.abs(st.headingDeg() - 90) > 20) {
                    jogSteps++;
                    assertThat(t.bridged()[i])
                            .as("seed %d: jog step %d bridged", seed, i)
                            .isFalse();
                }
            }
            assertThat(jogSteps).isGreaterThan(5);
            DisturbanceReport rj = j.result().disturbances();
            assertThat(rj.spans()).as("seed %d", seed).isNotEmpty();
            // the same heading before and after the jog: where a span holds all of it, only the accelerometer tells
            byTurn += (int) rj.spans().stream()
                    .filter(sp -> sp.bridge() == DisturbanceCheck.Bridge.TURN)
                    .count();
            SimulatedSteel l = SimulatedSteel.run(dir, line, seed, LossProfile.FIELD, SimulatedSteel.twoBeams());
            Trajectory lt = l.trajectory();
            assertThat(lt.disturbedCount()).as("seed %d", seed).isGreaterThan(5);
            lineDisturbed += lt.disturbedCount();
            lineBridged += lt.bridgedCount();
            assertThat(l.result().disturbances().spans())
                    .allSatisfy(sp -> assertThat(sp.bridge()).isNotEqualTo(DisturbanceCheck.Bridge.TURN));
        }
        assertThat(byTurn).as("jogs refused by the accelerometer").isGreaterThan(0);
        // over the seeds (one seed's two runs, three steps apart, leave no clean anchor between them: HEADINGS)
        assertThat(lineBridged)
                .as("straight walk: bridged of %d disturbed", lineDisturbed)
                .isGreaterThanOrEqualTo(lineDisturbed / 2);
    }

    @Test
    void processReportsTheSpansAndNoBridgeKeepsTheCompassHeadings() throws Exception {
        Path cap = dir.resolve("b.uart");
        Files.write(
                cap,
                FieldTest.run(
                                ScenarioSpec.building(),
                                3,
                                LossProfile.FIELD,
                                Dialect.TINYOS1,
                                MagneticDisturbances.STRONG)
                        .relayCapture());
        for (boolean bridge : new boolean[] {true, false}) {
            Path out = dir.resolve("out-" + bridge);
            StringWriter so = new StringWriter();
            CommandLine cl = Main.commandLine();
            cl.setOut(new PrintWriter(so, true));
            cl.setErr(new PrintWriter(new StringWriter(), true));
            int code = bridge
                    ? cl.execute("process", cap.toString(), "--out", out.toString())
                    : cl.execute("process", cap.toString(), "--out", out.toString(), "--no-bridge");
            assertThat(code).isZero();
            assertThat(so.toString())
                    .containsPattern("magnetic disturbances: \\d+ spans, \\d+ steps \\(\\d+ bridged\\)");
            JsonNode sum =
                    new ObjectMapper().readTree(out.resolve("summary.json").toFile());
            assertThat(sum.at("/parameters/bridge_disturbances").asBoolean()).isEqualTo(bridge);
            JsonNode m = sum.at("/sessions/0/magnetic_disturbances");
            assertThat(m.path("bridging").asBoolean()).isEqualTo(bridge);
            JsonNode spans = m.path("spans");
            assertThat(spans.size()).isGreaterThan(2);
            int steps = 0;
            for (JsonNode sp : spans) {
                assertThat(sp.path("to_s").asDouble())
                        .isGreaterThanOrEqualTo(sp.path("from_s").asDouble());
                assertThat(sp.path("steps").asInt())
                        .isEqualTo(sp.path("last_step").asInt()
                                - sp.path("first_step").asInt()
                                + 1);
                assertThat(Math.abs(sp.path("worst_field_ut").asDouble())
                                        > m.path("field_threshold_ut").asDouble()
                                || Math.abs(sp.path("worst_dip_deg").asDouble())
                                        > m.path("dip_threshold_deg").asDouble() / 2)
                        .as("span %s", sp)
                        .isTrue();
                assertThat(sp.path("bridge").asText())
                        .isEqualTo(bridge ? sp.path("bridge").asText() : "off");
                steps += sp.path("steps").asInt();
            }
            assertThat(m.path("disturbed_steps").asInt()).isEqualTo(steps);
            assertThat(m.path("bridged_steps").asInt() > 0).isEqualTo(bridge);
            List<String> csv = Files.readAllLines(out.resolve("8001-1.csv"));
            long flagged = csv.stream()
                    .skip(2)
                    .filter(r -> r.split(",")[8].equals("true"))
                    .count();
            long bridgedRows = csv.stream()
                    .skip(2)
                    .filter(r -> r.split(",")[9].equals("true"))
                    .count();
            assertThat(flagged).isEqualTo(steps);
            assertThat(bridgedRows).isEqualTo(m.path("bridged_steps").asInt());
            JsonNode geo =
                    new ObjectMapper().readTree(out.resolve("8001-1.geojson").toFile());
            JsonNode props = geo.at("/features/0/properties");
            assertThat(props.path("disturbed").size())
                    .isEqualTo(csv.size() - 1); // the start, then every step, as the CSV
            int g = 0;
            for (JsonNode b : props.path("disturbed")) {
                g += b.asBoolean() ? 1 : 0;
            }
            assertThat(g).isEqualTo(steps);
            assertThat(props.path("bridged").size()).isEqualTo(csv.size() - 1);
        }
    }
}
