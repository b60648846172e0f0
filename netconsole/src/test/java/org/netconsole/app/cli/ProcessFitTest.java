package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;

/** {@code process --control-point}: the map-matching fit, headless. */
class ProcessFitTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    static double[] truePosition(GroundTruth t, double time) {
        List<GroundTruth.PathPoint> p = t.path();
        for (int i = 1; i < p.size(); i++) {
            if (p.get(i).t() >= time) {
                GroundTruth.PathPoint a = p.get(i - 1);
                GroundTruth.PathPoint b = p.get(i);
                double f = (time - a.t()) / (b.t() - a.t());
                return new double[] {a.east() + f * (b.east() - a.east()), a.north() + f * (b.north() - a.north())};
            }
        }
        GroundTruth.PathPoint last = p.get(p.size() - 1);
        return new double[] {last.east(), last.north()};
    }

    JsonNode process(Path capture, String name, List<String> extra) throws Exception {
        Path out = dir.resolve(name);
        List<String> args = new ArrayList<>(List.of("process", capture.toString(), "--out", out.toString()));
        args.addAll(extra);
        DrCommandsTest.Run r = DrCommandsTest.run(args.toArray(String[]::new));
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("fitted to 3 control points");
        return JSON.readTree(out.resolve("summary.json").toFile())
                .get("sessions")
                .get(0)
                .get("fit");
    }

    @Test
    void threeControlPointsUndoASpoiltStartKAndRotation() throws Exception {
        SimulatedLap lap = SimulatedLap.write(dir, 3);
        Path cap = lap.capture();
        GroundTruth t = lap.truth();
        double t0 = t.calibration().endS();
        List<String> cps = new ArrayList<>();
        for (double f : new double[] {0.05, 0.5, 0.95}) {
            double time = t0 + f * (t.durationS() - t0);
            double[] p = truePosition(t, time);
            cps.add("--control-point");
            cps.add(String.format(Locale.ROOT, "%.3f:%.3f,%.3f", time, p[0], p[1]));
        }
        double k = t.subject().k();
        double rot = t.mounting().headingCorrectionDeg();
        String decl = Double.toString(t.magnetic().declinationDeg());
        List<String> right = new ArrayList<>(
                List.of("--k", Double.toString(k), "--rotation", Double.toString(rot), "--declination", decl));
        right.addAll(cps);
        List<String> spoilt = new ArrayList<>(List.of(
                "--k",
                Double.toString(k * 1.10),
                "--rotation",
                Double.toString(rot + 8),
                "--declination",
                decl,
                "--start",
                (t.startEast() + 3) + "," + (t.startNorth() + 4)));
        spoilt.addAll(cps);
        JsonNode a = process(cap, "right", right);
        JsonNode b = process(cap, "spoilt", spoilt);
        // the fit is a similarity, and so is the spoil: both land on the same knobs, but for the spoilt K's
        // speed in the turns' centripetal correction (measured: 3e-5 of K, 7 cm of start)
        assertThat(b.get("k").asDouble()).isCloseTo(a.get("k").asDouble(), within(2e-4));
        assertThat(b.get("rotation_deg").asDouble())
                .isCloseTo(a.get("rotation_deg").asDouble(), within(0.05));
        assertThat(b.get("start_east_m").asDouble())
                .isCloseTo(a.get("start_east_m").asDouble(), within(0.1));
        assertThat(b.get("start_north_m").asDouble())
                .isCloseTo(a.get("start_north_m").asDouble(), within(0.1));
        // and near the truth, as far as one lap's dead reckoning allows (docs/ACCURACY.md has the figures)
        assertThat(b.get("k").asDouble()).isCloseTo(k, within(0.02 * k));
        assertThat(b.get("rotation_deg").asDouble()).isCloseTo(rot, within(1.5));
        assertThat(Math.hypot(
                        b.get("start_east_m").asDouble() - t.startEast(),
                        b.get("start_north_m").asDouble() - t.startNorth()))
                .isLessThan(2.0);
        assertThat(b.get("residuals")).hasSize(3);
        // the CSV is the fitted trajectory
        List<String> csv = Files.readAllLines(dir.resolve("spoilt").resolve(lap.label() + ".csv"));
        String[] last = csv.get(csv.size() - 1).split(",");
        double[] end = truePosition(t, Double.parseDouble(last[1]));
        assertThat(Math.hypot(Double.parseDouble(last[3]) - end[0], Double.parseDouble(last[4]) - end[1]))
                .isLessThan(3.0);
    }

    @Test
    void badControlPointsAreOneLineErrors() throws Exception {
        SimulationResult sim = FieldTest.run(ScenarioSpec.straight(20), 1, LossProfile.FIELD, Dialect.TINYOS1);
        Path cap = dir.resolve("s.uart");
        Files.write(cap, sim.relayCapture());
        for (String[] bad : new String[][] {
            {"--control-point", "12"},
            {"--control-point", "x:1,2"},
            {"--control-point", "5:1;2"},
            {"--control-point", "-3:1,2"},
            {"--control-point", "5:1,2", "--control-point", "5:1,2"}
        }) {
            List<String> args = new ArrayList<>(
                    List.of("process", cap.toString(), "--out", dir.resolve("o").toString()));
            args.addAll(List.of(bad));
            DrCommandsTest.Run r = DrCommandsTest.run(args.toArray(String[]::new));
            assertThat(r.code()).as(String.join(" ", bad)).isEqualTo(2);
            assertThat(r.err().trim().lines()).as(r.err()).hasSize(1);
            assertThat(r.err()).contains("--control-point").doesNotContain("Exception");
        }
    }
}
