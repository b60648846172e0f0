package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;

/**
 * Bad option values are one line on stderr naming the option, exit 2; implausible ones a warning
 * (issue 14 item 8, issue 15 section 3). The commands run in-process.
 */
class OptionValidationTest {
    @TempDir
    static Path dir;

    static Path straight;
    static Path twoLaps;

    @BeforeAll
    static void captures() throws Exception {
        SimulationResult s = FieldTest.run(ScenarioSpec.straight(30), 1, LossProfile.FIELD, Dialect.TINYOS1);
        straight = Files.write(dir.resolve("straight.uart"), s.relayCapture());
        SimulationResult t = FieldTest.run(ScenarioSpec.track(2), 2, LossProfile.FIELD, Dialect.TINYOS1);
        twoLaps = Files.write(dir.resolve("laps.uart"), t.relayCapture());
    }

    static DrCommandsTest.Run process(String... extra) {
        List<String> args = new ArrayList<>(List.of(
                "process", straight.toString(), "--out", dir.resolve("o").toString()));
        args.addAll(Arrays.asList(extra));
        return DrCommandsTest.run(args.toArray(String[]::new));
    }

    /** Exit 2 and one line "command: --option: ..." that says something about the value. */
    static void refused(DrCommandsTest.Run r, String prefix, String... contains) {
        assertThat(r.code()).as(r.err()).isEqualTo(2);
        assertThat(r.err().strip().lines()).as(r.err()).hasSize(1);
        assertThat(r.err()).startsWith(prefix).doesNotContain("Exception").doesNotContain("\tat ");
        for (String c : contains) {
            assertThat(r.err()).contains(c);
        }
    }

    @Test
    void aNonFiniteNumberNamesItsOptionNotAnotherOne() {
        DrCommandsTest.Run r = process("--declination", "1e309");
        refused(r, "process: --declination: ", "1e309", "not a finite number");
        assertThat(r.err()).doesNotContain("K must be positive");
        refused(process("--rotation", "Infinity"), "process: --rotation: ", "Infinity");
        refused(process("--k", "NaN"), "process: --k: ", "NaN");
    }

    @Test
    void aNonFiniteDetectorKnobIsOneLineNotASettingsDump() {
        DrCommandsTest.Run r = process("--relative-threshold", "NaN");
        refused(r, "process: --relative-threshold: ", "NaN");
        assertThat(r.err()).doesNotContain("DetectorSettings").doesNotContain("=0.0");
        refused(process("--relative-threshold", "1.5"), "process: --relative-threshold: ", "1.5", "0..1");
        refused(process("--min-delta", "-1"), "process: --min-delta: ", "negative");
        refused(process("--min-period", "x"), "process: --min-period: ", "'x' is not a number");
    }

    @Test
    void impossibleKnobsAreRefused() {
        refused(process("--k", "50"), "process: --k: ", "K 50", "0 < K <= 3");
        refused(process("--k", "0"), "process: --k: ", "K 0");
        refused(process("--k", "-0.5"), "process: --k: ");
        refused(process("--declination", "400"), "process: --declination: ", "400", "-180..360");
        refused(process("--rotation", "-200"), "process: --rotation: ", "-200");
        refused(
                DrCommandsTest.run("calibrate-k", straight.toString(), "--distance", "30", "--direction", "400"),
                "calibrate-k: --direction: ",
                "400");
        refused(
                DrCommandsTest.run("calibrate-k", straight.toString(), "--distance", "0"),
                "calibrate-k: --distance: ",
                "not above 0");
        refused(
                DrCommandsTest.run("calibrate-k", straight.toString(), "--distance", "30", "--declination", "1e400"),
                "calibrate-k: --declination: ",
                "1e400");
    }

    @Test
    void anUnusualKIsWarnedAboutAndUsed() {
        DrCommandsTest.Run r = process("--k", "0.9");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).contains("process: warning: --k: K 0.9 is outside the usual 0.3-0.8");
        DrCommandsTest.Run usual = process("--k", "0.55");
        assertThat(usual.err()).doesNotContain("warning");
    }

    @Test
    void aControlPointAfterTheSessionEndedIsRefused() {
        Path out = dir.resolve("late");
        DrCommandsTest.Run r = DrCommandsTest.run(
                "process", straight.toString(), "--out", out.toString(), "--control-point", "99999:0,0");
        refused(r, "process: --control-point 99999:0,0 (session 8001-1): ", "t = 99999 s is after the session ended");
        assertThat(out.resolve("summary.json")).doesNotExist();
    }

    @Test
    void calibrateKRefusesADistanceTheWalkCannotHave() {
        // two laps with the calibration circle, about 850 m, said to be 75 m: K 0.05 before
        DrCommandsTest.Run r = DrCommandsTest.run("calibrate-k", twoLaps.toString(), "--distance", "75");
        refused(
                r,
                "calibrate-k: --distance 75 m over ",
                "mean step of",
                "which no walk has",
                "the capture holds another walk (about 8");
        assertThat(r.out()).isEmpty();
    }

    @Test
    void calibrateKWarnsAboutAnUnusualResult() {
        // 30 m walked, said to be 20 m: K about 0.37 x 2/3, a mean step of 0.5 m x 2/3
        DrCommandsTest.Run r = DrCommandsTest.run("calibrate-k", straight.toString(), "--distance", "12");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).contains("calibrate-k: warning: ").contains("outside the usual 0.3-0.8");
        DrCommandsTest.Run fine = DrCommandsTest.run("calibrate-k", straight.toString(), "--distance", "30");
        assertThat(fine.code()).isZero();
        assertThat(fine.err()).doesNotContain("warning");
    }

    @Test
    void aFitThatMovesKAndTheRotationFarIsWarnedAbout() {
        // the README's old example: places made up, not the walk's (K x2, rotation 90 deg)
        DrCommandsTest.Run r = DrCommandsTest.run(
                "process",
                twoLaps.toString(),
                "--out",
                dir.resolve("fit").toString(),
                "--k",
                "0.539",
                "--rotation",
                "-2.4",
                "--control-point",
                "0:120,45",
                "--control-point",
                "300:160,110",
                "--control-point",
                "620:120,45");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err())
                .contains("process: warning: 8001-1: the fit moves K by ")
                .contains("the rotation by")
                .contains("check the control points");
        assertThat(r.out()).contains("fitted to 3 control points");
    }

    @Test
    void oneControlPointIsSingular() {
        DrCommandsTest.Run r = process("--control-point", "0:40,20");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).contains("fitted to 1 control point:").doesNotContain("1 control points");
    }

    @Test
    void anUnreadableFileIsNamedWithTheReason() throws Exception {
        DrCommandsTest.Run missing =
                DrCommandsTest.run("decode", dir.resolve("nope.uart").toString());
        refused(missing, "decode: " + dir.resolve("nope.uart") + ": no such file");
        DrCommandsTest.Run notDir = DrCommandsTest.run("process", straight + "/x.uart", "--out", dir.toString());
        refused(notDir, "process: " + straight + "/x.uart: not a directory");
        refused(
                DrCommandsTest.run(
                        "process",
                        straight.toString(),
                        "--out",
                        dir.resolve("o").toString(),
                        "--calibration",
                        dir.resolve("c.json").toString()),
                "process: --calibration: " + dir.resolve("c.json") + ": no such file");
        Path locked = Files.write(dir.resolve("locked.uart"), new byte[] {1, 2, 3});
        Files.setPosixFilePermissions(locked, PosixFilePermissions.fromString("---------"));
        Assumptions.assumeFalse(Files.isReadable(locked), "root reads any file");
        refused(DrCommandsTest.run("decode", locked.toString()), "decode: " + locked + ": permission denied");
    }

    @Test
    void noProgressBarWhenStderrIsNotATerminal() throws Exception {
        // a capture larger than the progress threshold: the walk, then noise bytes the decoder skips
        Path big = dir.resolve("big.uart");
        Files.write(big, Files.readAllBytes(straight));
        Files.write(big, new byte[(int) DrInputs.PROGRESS_BYTES + 1024], java.nio.file.StandardOpenOption.APPEND);
        DrCommandsTest.Run r = DrCommandsTest.run(
                "process", big.toString(), "--out", dir.resolve("big").toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(Terminal.stderrIsTerminal())
                .as("the test JVM's stderr is a pipe or a file")
                .isFalse();
        assertThat(r.err()).doesNotContain("reading [").doesNotContain("\r");
    }

    @Test
    void terminalDevices() {
        assertThat(Terminal.isTerminalDevice("/dev/pts/3")).isTrue();
        assertThat(Terminal.isTerminalDevice("/dev/tty1")).isTrue();
        assertThat(Terminal.isTerminalDevice("pipe:[123456]")).isFalse();
        assertThat(Terminal.isTerminalDevice("/tmp/err.log")).isFalse();
        assertThat(Terminal.isTerminalDevice("/dev/null")).isFalse();
    }

    @Test
    void otherCommandsNameTheirOptions() {
        refused(DrCommandsTest.run("gateway", "--source", "serial@/dev/x", "--queue", "0"), "gateway: --queue: ", "0");
        refused(
                DrCommandsTest.run("gateway", "--source", "serial@/dev/x", "--bind", "no.such.host.invalid"),
                "gateway: --bind: ",
                "unknown address");
        refused(
                DrCommandsTest.run("gateway", "--source", "serial@/dev/x", "--dialect", "tinyos3"),
                "gateway: --dialect: ",
                "tinyos3");
        refused(DrCommandsTest.run("gateway", "--source", "bogus@x"), "gateway: --source: ", "bogus");
        String out = dir.resolve("sim").toString();
        refused(
                DrCommandsTest.run("simulate", "track", "--seed", "1", "--out", out, "--k", "7"),
                "simulate: --k: ",
                "7");
        refused(
                DrCommandsTest.run("simulate", "track", "--seed", "1", "--out", out, "--pace-change", "40:x"),
                "simulate: --pace-change: ",
                "S:PACE",
                "40:x");
        refused(
                DrCommandsTest.run("simulate", "track", "--seed", "1", "--out", out, "--mounting", "1,2,x"),
                "simulate: --mounting: ",
                "YAW,PITCH,ROLL");
        refused(
                DrCommandsTest.run("simulate", "track", "--seed", "1", "--out", out, "--navmote", "8001"),
                "simulate: --navmote: ",
                "did you mean 0x8001?");
        refused(
                DrCommandsTest.run("simulate", "track", "--seed", "1", "--out", out, "--declination", "NaN"),
                "simulate: --declination: ",
                "NaN");
        refused(
                DrCommandsTest.run("calibrate-compass", straight.toString(), "--from", "5000", "--to", "6000"),
                "calibrate-compass: --from (session 8001-1): ",
                "after the session ended");
        refused(
                DrCommandsTest.run("calibrate-compass", straight.toString(), "--method", "conic"),
                "calibrate-compass: --method: ",
                "conic",
                "circle, percentile or ellipse");
        refused(DrCommandsTest.run("accuracy", "--seeds", "0"), "accuracy: --seeds: ", "0");
        refused(
                DrCommandsTest.run("process", straight.toString(), "--out", out, "--session", "8001"),
                "process: --session: ",
                "8001-1");
        refused(
                DrCommandsTest.run("process", straight.toString(), "--out", out, "--format", "csv,kml"),
                "process: --format: ",
                "kml");
    }

    @Test
    void usageErrorsAreOneLineWithExit2() {
        refused(
                DrCommandsTest.run("process", straight.toString(), "--out", dir.toString(), "--bogus"),
                "process: Unknown option: '--bogus'",
                "netconsole process --help");
        refused(DrCommandsTest.run("process", straight.toString()), "process: nothing to write", "--out", "--report");
        refused(DrCommandsTest.run("decode"), "decode: Missing required parameter");
        // a misspelt option with a value is that, not a missing file named like the value
        refused(
                DrCommandsTest.run("process", straight.toString(), "--out", dir.toString(), "--declinaton", "3"),
                "process: Unknown option: '--declinaton'",
                "did you mean --declination?");
    }

    @Test
    void theDocumentedSyntaxStillReadsAndSessionsAreNumbers() {
        // the forms the README documents
        assertThat(process(
                                "--start",
                                "40,20",
                                "--format",
                                "csv,geojson",
                                "--calibration",
                                "auto",
                                "--calibration-method",
                                "ellipse",
                                "--session",
                                "8001-1")
                        .code())
                .isZero();
        assertThat(process("--session", "0x8001-1", "--format", "GeoJSON", "--calibration", "none")
                        .code())
                .isZero();
        assertThat(process("--control-point", "0:40,20", "--control-point", "10.5: 41 , 20")
                        .code())
                .isZero();
    }
}
