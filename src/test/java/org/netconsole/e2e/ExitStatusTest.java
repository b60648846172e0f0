package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameEncoder;
import org.netconsole.core.wire.Packet;
import org.netconsole.link.cli.Cli;
import org.netconsole.listener.ListenerMain;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import picocli.CommandLine;

/** The README's one exit-status table covers every command of both jars, and each command keeps to it. */
class ExitStatusTest {
    private static final Pattern ROW =
            Pattern.compile("^\\| `(netconsole|listener)( [a-z-]+)?`[^|]*\\| ([0-9, ]+) \\|$");

    @TempDir
    static Path dir;

    static Path relay;
    static Path listener;
    static Map<String, Set<Integer>> table;

    record Run(int code, String out, String err) {}

    @BeforeAll
    static void setUp() throws Exception {
        SimulationResult sim = FieldTest.run(ScenarioSpec.straight(30), 2, LossProfile.CLEAN, Dialect.TINYOS1);
        relay = Files.write(dir.resolve("relay.uart"), sim.relayCapture());
        listener = Files.write(dir.resolve("listener.uart"), sim.listenerCapture());
        table = new TreeMap<>();
        for (String l : Files.readAllLines(Path.of("..", "README.md"))) {
            Matcher m = ROW.matcher(l.strip());
            if (m.matches()) {
                Set<Integer> codes = new TreeSet<>();
                Arrays.stream(m.group(3).split(","))
                        .map(String::strip)
                        .map(Integer::valueOf)
                        .forEach(codes::add);
                table.put(m.group(1) + (m.group(2) == null ? "" : m.group(2)), codes);
            }
        }
    }

    /**
     * A netconsole command runs as the jar runs it ({@link Main#execute}: plain decode without
     * picocli, another command with only its own model) and through picocli's whole command line:
     * both must end alike.
     */
    private static Run run(boolean netconsole, String... args) {
        Run r = run(netconsole ? Main.commandLine() : Cli.newCommandLine(new ListenerMain()), args);
        if (netconsole) {
            StringWriter out = new StringWriter();
            StringWriter err = new StringWriter();
            int code = Main.execute(args, new PrintWriter(out, true), new PrintWriter(err, true));
            assertThat(code).as("%s as the jar runs it", String.join(" ", args)).isEqualTo(r.code());
            assertThat(err.toString())
                    .as("%s as the jar runs it", String.join(" ", args))
                    .isEqualTo(r.err());
        }
        return r;
    }

    private static Run run(CommandLine cl, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return new Run(cl.execute(args), out.toString(), err.toString());
    }

    /** Runs the command and checks it exits with {@code expected}, a code the table gives that command. */
    private static Run expect(int expected, boolean netconsole, String... args) {
        Run r = run(netconsole, args);
        String command = (netconsole ? "netconsole" : "listener") + (args[0].startsWith("-") ? "" : " " + args[0]);
        assertThat(table).as("README rows").containsKey(command);
        assertThat(table.get(command)).as(command + " in the README").contains(expected);
        assertThat(r.code()).as(String.join(" ", args) + "\n" + r.err()).isEqualTo(expected);
        if (expected != 0) {
            assertThat(r.err())
                    .as(String.join(" ", args))
                    .doesNotContain("Exception")
                    .doesNotContain("\tat ");
        }
        return r;
    }

    @Test
    void theTableNamesEveryCommandOfBothJars() {
        Set<String> commands = new TreeSet<>(List.of("netconsole", "listener"));
        Main.commandLine().getSubcommands().keySet().stream()
                .filter(c -> !c.equals("help"))
                .forEach(c -> commands.add("netconsole " + c));
        Cli.newCommandLine(new ListenerMain()).getSubcommands().keySet().stream()
                .filter(c -> !c.equals("help"))
                .forEach(c -> commands.add("listener " + c));
        assertThat(table.keySet()).containsExactlyInAnyOrderElementsOf(commands);
        table.values().forEach(codes -> assertThat(codes).contains(0, 2, 4)); // every command: done, bad input, memory
    }

    @Test
    void netconsoleCommands() throws Exception {
        Path missing = dir.resolve("missing.uart");
        Path noise = Files.write(dir.resolve("noise.bin"), new byte[] {1, 2, 3, 4, 5, 6, 7, 8, 9});
        expect(0, true, "decode", relay.toString());
        expect(2, true, "decode", missing.toString());
        Run d = expect(2, true, "decode", noise.toString());
        expect(0, true, "process", relay.toString(), "--out", dir.resolve("out").toString());
        Run p = expect(
                2, true, "process", noise.toString(), "--out", dir.resolve("o2").toString());
        String line = noise + ": not a RelayMote capture or a NetConsole dump (no valid packet in 9 bytes)";
        assertThat(d.err()).contains("decode: " + line);
        assertThat(p.err().strip()).isEqualTo("process: " + line);
        Path notDir = Files.writeString(dir.resolve("plain-file"), "x");
        expect(
                3,
                true,
                "process",
                relay.toString(),
                "--out",
                notDir.resolve("out").toString());
        expect(2, true, "calibrate-k", missing.toString(), "--distance", "30");
        expect(2, true, "calibrate-compass", missing.toString());
        expect(
                3,
                true,
                "calibrate-compass",
                relay.toString(),
                "-o",
                notDir.resolve("compass.json").toString());
        expect(2, true, "accuracy", "--seeds", "0");
        expect(2, true, "simulate", "nowhere", "--out", dir.resolve("s").toString());
        expect(
                3,
                true,
                "simulate",
                "straight",
                "--seed",
                "1",
                "--length",
                "10",
                "--out",
                notDir.resolve("s").toString());
        expect(2, true, "gateway", "--source", "serial@/dev/ttyUSB0", "--sf1", "nine");
        expect(1, true, "gateway", "--source", "serial@" + dir.resolve("ttyUSB9"), "--sf1", "0", "--sf2", "0");
        expect(2, true, "gui", "--no-such-option");
        expect(2, true, "--no-such-option");
    }

    @Test
    void listenerCommands() throws Exception {
        Path missing = dir.resolve("missing.uart");
        expect(0, false, "stats", listener.toString());
        expect(2, false, "stats", missing.toString());
        expect(0, false, "compare", listener.toString(), relay.toString());
        expect(2, false, "compare", missing.toString(), relay.toString());
        expect(2, false, "compare", relay.toString(), listener.toString()); // swapped: no NAV_DUMP on the first
        // a RelayMote recording with valid packets but no EXFIL is bad input, not "every line missing"
        byte[] telemetry = FrameEncoder.encode(Packet.tinyos1(
                Message.AM_TELEMETRY,
                0,
                0x7D,
                new Message.Telemetry(101, 0, 1, 15, 1, 99, 100, 0, 0, List.of()).encodePayload()));
        Path noExfil = Files.write(dir.resolve("telemetry-only.uart"), telemetry);
        Run r = expect(2, false, "compare", listener.toString(), noExfil.toString());
        assertThat(r.err()).contains("no EXFIL among its 1 packets");
        expect(2, false, "capture", "--source", "bogus@x");
        expect(1, false, "capture", "--source", "serial@" + dir.resolve("nope") + ":57600", "--out", dir.toString());
        expect(2, false, "control", "restart", "--node", "x", "--source", "serial@" + dir.resolve("nope"));
        expect(1, false, "control", "restart", "--node", "101", "--source", "serial@" + dir.resolve("nope"));
        expect(2, false, "--no-such-option");
        List<String> lines = new ArrayList<>(table.keySet());
        assertThat(lines).contains("listener compare");
    }
}
