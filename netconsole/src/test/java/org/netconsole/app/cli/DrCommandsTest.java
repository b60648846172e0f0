package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;

class DrCommandsTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    record Run(int code, String out, String err) {}

    /**
     * Runs {@code args} as the jar does ({@link Main#execute}: plain decode without picocli, other
     * commands with only their own model); a decode and every refusal (cheap) also through picocli's
     * whole command line, which must give the same exit code, output and messages.
     */
    static Run run(String... args) {
        boolean decode = args.length > 0 && args[0].equals("decode");
        DecodeCommandTest.Run r = decode ? DecodeCommandTest.bothPaths(args) : DecodeCommandTest.asTheJar(args);
        if (!decode && r.code() != 0) {
            assertThat(r)
                    .as("%s as the jar runs it and through picocli", String.join(" ", args))
                    .isEqualTo(DecodeCommandTest.throughPicocli(args));
        }
        if (r.code() == 0) { // every summary.json a test's process writes follows docs/summary.schema.json
            SUMMARY_SCHEMA.checkOutput("process", ProcessCommand.SUMMARY, args);
        }
        return new Run(r.code(), r.out(), r.err());
    }

    @Test
    void aCorruptedHeaderRateIsReadAtTheUsualRateAndSaidSo() throws Exception {
        List<Message> msgs =
                SyntheticWalk.straight(20, 90, SyntheticWalk.Gait.normal(), 4).exfilWithCorruptedRate(0x8001, 1);
        Path out = dir.resolve("o");
        Run r = run("process", write("h.uart", capture(msgs, 0)).toString(), "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err())
                .contains(
                        "process: warning: 8001-1: the header's sample rate 301.36 Hz is not one a NavMote samples at")
                .contains("read at 30 Hz");
    }

    static final org.netconsole.link.testing.JsonSchemas SUMMARY_SCHEMA =
            org.netconsole.link.testing.JsonSchemas.docs("summary.schema.json");

    static byte[] capture(List<Message> msgs, int dropEvery) {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        for (int i = 0; i < msgs.size(); i++) {
            if (dropEvery > 0 && i > 0 && i % dropEvery == 0) {
                continue;
            }
            Message m = msgs.get(i);
            b.writeBytes(FrameEncoder.encode(Packet.tinyos1(m.am(), 0x007E, 0x7D, m.encodePayload())));
            if (i % 50 == 0) {
                b.writeBytes(FrameEncoder.encode(Packet.tinyos1(m.am(), 0x007E, 0x7D, m.encodePayload()))); // duplicate
            }
        }
        return b.toByteArray();
    }

    private Path write(String name, byte[] data) throws Exception {
        Path p = dir.resolve(name);
        Files.write(p, data);
        return p;
    }

    /** A walk with a calibration circle (between 'E' 1 and 2) then a straight leg, hard iron on the sensor. */
    static SyntheticWalk.Result calibratedWalk(long seed) {
        SyntheticWalk.Gait g = SyntheticWalk.Gait.normal().withHardIron(6, -4, 2, 1.1, 1.0);
        List<SyntheticWalk.Segment> segs = List.of(
                new SyntheticWalk.Segment(2, 0, false),
                new SyntheticWalk.Segment(24, 15, true),
                new SyntheticWalk.Segment(2, 0, false),
                new SyntheticWalk.Segment(40, 0, true),
                new SyntheticWalk.Segment(2, 0, false));
        return SyntheticWalk.generate(
                segs, 0, g, false, seed, 30, 40, List.of(new int[] {55, Line.Event.CALIBRATION_START}, new int[] {
                    26 * 30, Line.Event.CALIBRATION_END
                }));
    }

    @Test
    void processWritesCsvGeoJsonAndSummaryPerSession() throws Exception {
        SyntheticWalk.Result w = calibratedWalk(1);
        List<Message> msgs = new ArrayList<>(w.exfil(0x8001, 2));
        msgs.addAll(
                SyntheticWalk.straight(20, 90, SyntheticWalk.Gait.normal(), 4).exfil(0x8003, 1));
        Path cap = write("walk.uart", capture(msgs, 29));
        Path out = dir.resolve("out");
        Run r = run("process", cap.toString(), "--out", out.toString(), "--k", "0.6");
        assertThat(r.code()).as(r.err()).isZero();
        List<String> csv = Files.readAllLines(out.resolve("8001-2.csv"));
        // the GUI export's columns: point 0 is the start (no heading), point i step i (docs/MAPS.md)
        assertThat(csv.get(0))
                .isEqualTo(
                        "point,t_s,time_utc,east_m,north_m,heading_deg,length_m,interpolated,disturbed," + "bridged");
        assertThat(csv).hasSizeGreaterThan(100);
        String[] start = csv.get(1).split(",", -1);
        assertThat(start[0]).isEqualTo("0");
        assertThat(start[1]).isEqualTo("0.000");
        assertThat(start[5]).isEmpty();
        String[] first = csv.get(2).split(",");
        assertThat(first[0]).isEqualTo("1");
        assertThat(java.time.Instant.parse(first[2]))
                .isEqualTo(Files.getLastModifiedTime(cap)
                        .toInstant()
                        .truncatedTo(java.time.temporal.ChronoUnit.MILLIS)
                        .plusMillis(Math.round(Double.parseDouble(first[1]) * 1000)));
        assertThat(Double.parseDouble(first[3])).isCloseTo(30, within(2.0)); // header start 30,40
        assertThat(csv.stream().skip(2).filter(l -> l.split(",")[7].equals("true")))
                .isNotEmpty(); // lost lines interpolated
        assertThat(Files.exists(out.resolve("8003-1.csv"))).isTrue();
        JsonNode geo = JSON.readTree(out.resolve("8001-2.geojson").toFile());
        assertThat(geo.at("/features/0/geometry/type").asText()).isEqualTo("LineString");
        assertThat(geo.at("/features/0/geometry/coordinates").size()).isEqualTo(csv.size() - 1); // start + steps
        JsonNode sum = JSON.readTree(out.resolve("summary.json").toFile());
        JsonNode s0 = sum.at("/sessions/0");
        assertThat(s0.path("file").asText()).isEqualTo("8001-2");
        assertThat(s0.at("/reassembly/missing").asLong()).isGreaterThan(5);
        assertThat(s0.at("/reassembly/duplicates").asLong()).isGreaterThan(5);
        assertThat(s0.at("/reassembly/missing_ranges").size()).isGreaterThan(5);
        // the calibration walk's stride means through a conic, levelled with the walk (docs/DEAD_RECKONING.md)
        assertThat(s0.at("/calibration/method").asText()).isEqualTo("circle");
        assertThat(s0.at("/steps/rejected_extrema/threshold").asLong()).isGreaterThan(0);
        assertThat(s0.at("/steps/interpolated").asInt()).isGreaterThan(0);
        assertThat(sum.at("/parameters/k").asDouble()).isEqualTo(0.6);
        assertThat(sum.at("/sessions").size()).isEqualTo(2);
    }

    @Test
    void processReportsImplausibleLinesTakenAsLost() throws Exception {
        SyntheticWalk.Result w = SyntheticWalk.straight(30, 0, SyntheticWalk.Gait.normal(), 2);
        List<Message> msgs = new ArrayList<>(w.exfil(0x8001, 1));
        List<Long> bad = new ArrayList<>();
        for (int i = msgs.size() / 3; bad.size() < 2; i += msgs.size() / 4) {
            Message.Exfil x = (Message.Exfil) msgs.get(i);
            if (x.line() instanceof Line.Sample s && s.isExtremum()) { // az high byte flipped in EEPROM
                msgs.set(
                        i,
                        x.withLine(new Line.Sample(
                                s.sampleKind(),
                                s.tick(),
                                s.ax(),
                                s.ay(),
                                (short) (s.az() ^ 0x6000),
                                s.mx(),
                                s.my(),
                                s.mz())));
                bad.add((long) x.lineSeq());
            }
        }
        Path out = dir.resolve("o");
        Run r = run("process", write("c.uart", capture(msgs, 0)).toString(), "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("0.0% lines lost (+2 implausible, taken as lost)");
        JsonNode s0 = JSON.readTree(out.resolve("summary.json").toFile()).at("/sessions/0");
        assertThat(s0.at("/reassembly/implausible").asInt()).isEqualTo(2);
        assertThat(s0.at("/reassembly/implausible_seq").get(0).asLong()).isEqualTo(bad.get(0));
        assertThat(s0.at("/reassembly/implausible_seq").get(1).asLong()).isEqualTo(bad.get(1));
        assertThat(s0.at("/reassembly/missing").asInt()).isZero(); // the radio lost nothing
    }

    @Test
    void processFormatAndKnobs() throws Exception {
        Path cap = write(
                "s.uart",
                capture(
                        SyntheticWalk.straight(30, 0, SyntheticWalk.Gait.normal(), 2)
                                .exfil(0x8001, 1),
                        0));
        Path out = dir.resolve("o");
        assertThat(run(
                                "process",
                                cap.toString(),
                                "--out",
                                out.toString(),
                                "--format",
                                "csv",
                                "--start",
                                "100,-20",
                                "--rotation",
                                "90",
                                "--calibration",
                                "none")
                        .code())
                .isZero();
        assertThat(Files.exists(out.resolve("8001-1.geojson"))).isFalse();
        List<String> csv = Files.readAllLines(out.resolve("8001-1.csv"));
        String[] last = csv.get(csv.size() - 1).split(",");
        assertThat(Double.parseDouble(last[3])).isGreaterThan(120); // walked north, rotated 90: east
        assertThat(Double.parseDouble(last[4])).isCloseTo(-20, within(1.5));
        assertThat(Double.parseDouble(last[5])).isCloseTo(90, within(2.0));
    }

    @Test
    void calibrateKPrintsTheKThatReproducesTheDistanceDespiteLoss() throws Exception {
        SyntheticWalk.Result w = SyntheticWalk.straight(75, 20, SyntheticWalk.Gait.normal(), 3);
        Path full = write("k.uart", capture(w.exfil(0x8001, 1), 0));
        Path lossy = write("kl.uart", capture(w.exfil(0x8001, 1), 13));
        Run a = run("calibrate-k", full.toString(), "--distance", String.valueOf(w.trueDistance()));
        Run b = run("calibrate-k", lossy.toString(), "--distance", String.valueOf(w.trueDistance()));
        assertThat(a.code()).as(a.err()).isZero();
        assertThat(b.code()).as(b.err()).isZero();
        double ka = Double.parseDouble(a.out().trim());
        double kb = Double.parseDouble(b.out().trim());
        assertThat(kb).isCloseTo(ka, within(0.02 * ka));
        // K back into process gives the distance
        Path out = dir.resolve("k");
        assertThat(run(
                                "process",
                                full.toString(),
                                "--out",
                                out.toString(),
                                "--k",
                                a.out().trim())
                        .code())
                .isZero();
        JsonNode sum = JSON.readTree(out.resolve("summary.json").toFile());
        assertThat(sum.at("/sessions/0/distance_m").asDouble()).isCloseTo(w.trueDistance(), within(0.01));
    }

    @Test
    void calibrateKWithADirectionPrintsTheRotationAndItsStandardError() throws Exception {
        SyntheticWalk.Result w = SyntheticWalk.straight(75, 20, SyntheticWalk.Gait.normal(), 3);
        Path cap = write("kd.uart", capture(w.exfil(0x8001, 1), 0));
        Run r = run("calibrate-k", cap.toString(), "--distance", String.valueOf(w.trueDistance()), "--direction", "20");
        assertThat(r.code()).as(r.err()).isZero();
        String[] out = r.out().trim().split("\\s+");
        assertThat(out).hasSize(2);
        assertThat(Double.parseDouble(out[1])).isCloseTo(0, within(1.0)); // no mounting offset in the synthetic walk
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("rotation (-?[0-9.]+) deg \\+- ([0-9.]+) ")
                .matcher(r.err());
        assertThat(m.find()).as(r.err()).isTrue();
        assertThat(Double.parseDouble(m.group(1))).isEqualTo(Double.parseDouble(out[1]));
        assertThat(Double.parseDouble(m.group(2))).isGreaterThan(0).isLessThan(0.5);
    }

    @Test
    void calibrateCompassWritesAFileProcessReads() throws Exception {
        Path cap = write("c.uart", capture(calibratedWalk(5).exfil(0x8001, 1), 0));
        Path file = dir.resolve("cal.json");
        Run r = run("calibrate-compass", cap.toString(), "--save", file.toString());
        assertThat(r.code()).as(r.err()).isZero();
        JsonNode c = JSON.readTree(r.out());
        assertThat(c.path("xoff").asDouble()).isLessThan(-2); // hard iron +6 along x, damped by 0.8
        assertThat(JSON.readTree(file.toFile())).isEqualTo(c);
        Path out = dir.resolve("c");
        assertThat(run("process", cap.toString(), "--out", out.toString(), "--calibration", file.toString())
                        .code())
                .isZero();
        JsonNode sum = JSON.readTree(out.resolve("summary.json").toFile());
        assertThat(sum.at("/sessions/0/calibration/method").asText()).isEqualTo("file");
        assertThat(sum.at("/sessions/0/calibration/xoff").asDouble())
                .isEqualTo(c.path("xoff").asDouble());
        // the straight leg after the circle: no span of it covers all headings
        Run partial = run("calibrate-compass", cap.toString(), "--from", "30", "--to", "60");
        assertThat(partial.code()).isNotZero();
        assertThat(partial.err().strip())
                .contains("does not cover all headings")
                .doesNotContain("\n")
                .doesNotContain("Exception");
    }

    @Test
    void badInputIsOneLineAndNonZero() throws Exception {
        Path empty = write("empty.uart", new byte[0]);
        Path foreign = write(
                "foreign.bin", "just some text, not frames at all\n".repeat(20).getBytes(StandardCharsets.UTF_8));
        byte[] good = capture(
                SyntheticWalk.straight(10, 0, SyntheticWalk.Gait.normal(), 1).exfil(0x8001, 1), 0);
        Path truncated = write("trunc.uart", Arrays.copyOf(good, 30)); // cut inside the second frame
        Path telemetryOnly = write(
                "tel.uart",
                FrameEncoder.encode(Packet.tinyos1(
                        Message.AM_TELEMETRY,
                        0x7E,
                        0x7D,
                        new Message.Telemetry(101, 0, 1, 0x0F, 1, 1000, 10, 20, 0, List.of()).encodePayload())));
        Path badCal = write("bad.json", "{\"xsf\": 1}".getBytes(StandardCharsets.UTF_8));
        Path ok = write("ok.uart", good);
        String out = dir.resolve("x").toString();
        List<String[]> cases = List.of(
                new String[] {"process", empty.toString(), "--out", out},
                new String[] {"process", foreign.toString(), "--out", out},
                new String[] {"process", truncated.toString(), "--out", out},
                new String[] {"process", telemetryOnly.toString(), "--out", out},
                new String[] {"process", dir.resolve("missing.uart").toString(), "--out", out},
                new String[] {"process", ok.toString(), "--out", out, "--calibration", badCal.toString()},
                new String[] {"process", ok.toString(), "--out", out, "--start", "12"},
                new String[] {"calibrate-k", empty.toString(), "--distance", "75"},
                new String[] {"calibrate-k", ok.toString(), "--distance", "-3"},
                new String[] {"calibrate-compass", foreign.toString()},
                new String[] {"calibrate-compass", ok.toString()});
        for (String[] args : cases) {
            Run r = run(args);
            assertThat(r.code()).as(String.join(" ", args)).isNotZero();
            assertThat(r.err().strip())
                    .as(String.join(" ", args))
                    .isNotEmpty()
                    .doesNotContain("\n")
                    .doesNotContain("Exception")
                    .doesNotContain("\tat ");
        }
        assertThat(run("process", telemetryOnly.toString(), "--out", out).err()).contains("no NavMote data");
        assertThat(run("process", empty.toString(), "--out", out).err()).contains("empty");
    }
}
