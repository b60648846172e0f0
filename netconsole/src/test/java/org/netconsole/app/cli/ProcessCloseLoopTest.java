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
import org.netconsole.core.msg.Message;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.sim.output.GroundTruth;

/** {@code process --close-loop}: "this walk ended where it started", headless. */
class ProcessCloseLoopTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    /** One CSV row per step (after the header and the start): t, east, north, heading, length. */
    static List<double[]> csv(Path file) throws Exception {
        List<double[]> rows = new ArrayList<>();
        List<String> lines = Files.readAllLines(file);
        for (String l : lines.subList(2, lines.size())) {
            String[] c = l.split(",");
            rows.add(new double[] {
                Double.parseDouble(c[1]),
                Double.parseDouble(c[3]),
                Double.parseDouble(c[4]),
                Double.parseDouble(c[5]),
                Double.parseDouble(c[6])
            });
        }
        return rows;
    }

    static double rms(List<double[]> rows, GroundTruth t) {
        double ss = 0;
        for (double[] r : rows) {
            double[] p = ProcessFitTest.truePosition(t, r[0]);
            ss += Math.pow(r[1] - p[0], 2) + Math.pow(r[2] - p[1], 2);
        }
        return Math.sqrt(ss / rows.size());
    }

    /** Position on the CSV's walk at time t (the start before the first step, linear between steps). */
    static double[] at(List<double[]> rows, double e0, double n0, double t) {
        double pe = e0, pn = n0, pt = Double.NEGATIVE_INFINITY;
        for (double[] r : rows) {
            if (r[0] >= t) {
                double f = Double.isInfinite(pt) ? 1 : (t - pt) / (r[0] - pt);
                return new double[] {pe + f * (r[1] - pe), pn + f * (r[2] - pn)};
            }
            pe = r[1];
            pn = r[2];
            pt = r[0];
        }
        return new double[] {pe, pn};
    }

    DrCommandsTest.Run process(Path cap, String name, List<String> extra) {
        List<String> args = new ArrayList<>(
                List.of("process", cap.toString(), "--out", dir.resolve(name).toString()));
        args.addAll(extra);
        return DrCommandsTest.run(args.toArray(String[]::new));
    }

    @Test
    void closesATrackLapThatDoesNotClose() throws Exception {
        SimulatedLap lap = SimulatedLap.write(dir, 3);
        Path cap = lap.capture();
        GroundTruth t = lap.truth();
        String file = lap.label();
        // the true knobs but the compass left uncalibrated: a heading-dependent error, so the lap does not close
        List<String> knobs = List.of(
                "--k",
                Double.toString(t.subject().k()),
                "--rotation",
                Double.toString(t.mounting().headingCorrectionDeg()),
                "--declination",
                Double.toString(t.magnetic().declinationDeg()),
                "--calibration",
                "none");
        DrCommandsTest.Run plainRun = process(cap, "plain", knobs);
        assertThat(plainRun.code()).as(plainRun.err()).isZero();
        List<String> withClosure = new ArrayList<>(knobs);
        withClosure.add("--close-loop");
        DrCommandsTest.Run closedRun = process(cap, "closed", withClosure);
        assertThat(closedRun.code()).as(closedRun.err()).isZero();
        assertThat(closedRun.out()).contains("loop closed: misclosure");

        List<double[]> plain = csv(dir.resolve("plain").resolve(file + ".csv"));
        List<double[]> closed = csv(dir.resolve("closed").resolve(file + ".csv"));
        JsonNode s = JSON.readTree(dir.resolve("closed").resolve("summary.json").toFile())
                .at("/sessions/0");
        double e0 = s.at("/start/east_m").asDouble();
        double n0 = s.at("/start/north_m").asDouble();
        double[] end = plain.get(plain.size() - 1);
        double misE = end[1] - e0, misN = end[2] - n0;
        assertThat(Math.hypot(misE, misN)).as("the plain lap's misclosure").isGreaterThan(2.0);

        // the closed walk ends where it started, with the same steps at the same times
        assertThat(closed).hasSameSizeAs(plain);
        for (int i = 0; i < closed.size(); i++) {
            assertThat(closed.get(i)[0]).isEqualTo(plain.get(i)[0]);
        }
        double[] last = closed.get(closed.size() - 1);
        assertThat(last[1]).isCloseTo(e0, within(0.002));
        assertThat(last[2]).isCloseTo(n0, within(0.002));
        JsonNode lc = s.get("loop_closure");
        assertThat(lc.get("misclosure_east_m").asDouble()).isCloseTo(misE, within(0.002));
        assertThat(lc.get("misclosure_north_m").asDouble()).isCloseTo(misN, within(0.002));
        assertThat(lc.get("misclosure_m").asDouble()).isCloseTo(Math.hypot(misE, misN), within(0.003));
        assertThat(s.at("/end/east_m").asDouble()).isCloseTo(e0, within(1e-6));
        // positions are still the sum of the written steps (heading and length of the closed step vectors)
        double pe = e0, pn = n0, sum = 0;
        for (double[] r : closed) {
            pe += r[4] * Math.sin(Math.toRadians(r[3]));
            pn += r[4] * Math.cos(Math.toRadians(r[3]));
            sum += r[4];
            assertThat(Math.hypot(pe - r[1], pn - r[2])).isLessThan(0.05);
        }
        assertThat(s.get("distance_m").asDouble()).isCloseTo(sum, within(0.05 + 0.001 * closed.size()));
        JsonNode coords = JSON.readTree(
                        dir.resolve("closed").resolve(file + ".geojson").toFile())
                .at("/features/0/geometry/coordinates");
        assertThat(coords.get(coords.size() - 1).get(0).asDouble())
                .isCloseTo(coords.get(0).get(0).asDouble(), within(0.002));
        assertThat(coords.get(coords.size() - 1).get(1).asDouble())
                .isCloseTo(coords.get(0).get(1).asDouble(), within(0.002));
        // and, the lap having really ended at its start, it is nearer the truth
        double before = rms(plain, t), after = rms(closed, t);
        System.out.printf(
                Locale.ROOT,
                "close-loop track lap: misclosure %.2f m, path RMS %.2f -> %.2f m%n",
                Math.hypot(misE, misN),
                before,
                after);
        assertThat(after).isLessThan(before);
    }

    /** Closure first, then the fit: the residuals are those of the walk as written (fitted and closed). */
    @Test
    void controlPointsAreFittedToTheClosedWalk() throws Exception {
        SimulatedLap lap = SimulatedLap.write(dir, 4);
        Path cap = lap.capture();
        GroundTruth t = lap.truth();
        String file = lap.label();
        double t0 = t.calibration().endS();
        List<String> args = new ArrayList<>(List.of(
                "--k",
                Double.toString(t.subject().k() * 1.1),
                "--rotation",
                Double.toString(t.mounting().headingCorrectionDeg() + 8),
                "--declination",
                Double.toString(t.magnetic().declinationDeg()),
                "--start",
                (t.startEast() + 3) + "," + (t.startNorth() + 4),
                "--close-loop"));
        List<double[]> cps = new ArrayList<>();
        for (double f : new double[] {0.3, 0.6, 0.9}) {
            double time = t0 + f * (t.durationS() - t0);
            double[] p = ProcessFitTest.truePosition(t, time);
            cps.add(new double[] {time, p[0], p[1]});
            args.add("--control-point");
            args.add(String.format(Locale.ROOT, "%.3f:%.3f,%.3f", time, p[0], p[1]));
        }
        DrCommandsTest.Run r = process(cap, "fit", args);
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("loop closed", "fitted to 3 control points");
        JsonNode s = JSON.readTree(dir.resolve("fit").resolve("summary.json").toFile())
                .at("/sessions/0");
        List<double[]> rows = csv(dir.resolve("fit").resolve(file + ".csv"));
        double e0 = s.at("/fit/start_east_m").asDouble();
        double n0 = s.at("/fit/start_north_m").asDouble();
        assertThat(rows.get(rows.size() - 1)[1]).isCloseTo(e0, within(0.002));
        assertThat(rows.get(rows.size() - 1)[2]).isCloseTo(n0, within(0.002));
        JsonNode res = s.at("/fit/residuals");
        assertThat(res).hasSize(3);
        for (int i = 0; i < 3; i++) {
            double[] p = at(rows, e0, n0, cps.get(i)[0]);
            assertThat(res.get(i).get("error_m").asDouble())
                    .isCloseTo(Math.hypot(p[0] - cps.get(i)[1], p[1] - cps.get(i)[2]), within(0.01));
        }
        assertThat(s.at("/fit/k").asDouble())
                .isCloseTo(t.subject().k(), within(0.03 * t.subject().k()));
    }

    @Test
    void aSessionWithoutStepsIsAOneLineError() throws Exception {
        SyntheticWalk.Result standing = SyntheticWalk.generate(
                List.of(new SyntheticWalk.Segment(20, 0, false)),
                0,
                SyntheticWalk.Gait.normal(),
                false,
                5,
                0,
                0,
                List.of());
        List<Message> msgs = new ArrayList<>(standing.exfil(0x8002, 1));
        Path one = dir.resolve("standing.uart");
        Files.write(one, DrCommandsTest.capture(msgs, 0));
        msgs.addAll(
                SyntheticWalk.straight(30, 0, SyntheticWalk.Gait.normal(), 2).exfil(0x8001, 1));
        Path two = dir.resolve("two.uart");
        Files.write(two, DrCommandsTest.capture(msgs, 0));
        for (Path cap : List.of(one, two)) {
            DrCommandsTest.Run r = process(cap, "o", List.of("--close-loop"));
            assertThat(r.code()).as(r.out()).isEqualTo(2);
            assertThat(r.err().trim().lines()).as(r.err()).hasSize(1);
            assertThat(r.err()).contains("--close-loop", "8002-1", "no steps").doesNotContain("Exception");
            assertThat(Files.exists(dir.resolve("o").resolve("8001-1.csv")))
                    .as("nothing written")
                    .isFalse();
        }
        assertThat(DrCommandsTest.run(
                                "process",
                                two.toString(),
                                "--out",
                                dir.resolve("o").toString(),
                                "--close-loop",
                                "--session",
                                "8001-1")
                        .code())
                .isZero();
        JsonNode lc =
                JSON.readTree(dir.resolve("o").resolve("summary.json").toFile()).at("/sessions/0/loop_closure");
        assertThat(lc.get("misclosure_m").asDouble())
                .as("a 30 m straight walk does not close")
                .isGreaterThan(25);
    }
}
