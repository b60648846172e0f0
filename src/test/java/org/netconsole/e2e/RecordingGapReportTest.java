package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.record.RecordingGap;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.listener.ListenerMain;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import picocli.CommandLine;

/** A recording whose holes the recorder marked: decode, process, stats and compare all say so. */
class RecordingGapReportTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final RecordingGap GAP = new RecordingGap(
            -1, 1_765_000_000_000_000L, 1_765_000_064_000_000L, 61_234, 1_988, "No space left on device");

    @TempDir
    Path dir;

    /** A recorder's folder for {@code stream}, with a gap line in the middle of packets.jsonl and a sidecar note. */
    private Path recording(String name, byte[] stream) throws Exception {
        Path folder = dir.resolve(name);
        try (SessionRecorder rec = new SessionRecorder(folder)) {
            PacketDecoder d = new PacketDecoder(rec::onPacket);
            rec.onBytes(stream, 0, stream.length, 1_765_000_000_000_000L);
            d.onBytes(stream, 0, stream.length, 1_765_000_000_000_000L);
        }
        Path dump = folder.resolve(SessionRecorder.DUMP_FILE);
        List<String> lines = new ArrayList<>(Files.readAllLines(dump));
        lines.add(lines.size() / 2, GAP.toJsonLine());
        Files.write(dump, lines);
        RecordingGap hole =
                new RecordingGap(stream.length / 2, GAP.fromMicros(), GAP.toMicros(), 61_234, -1, GAP.error());
        Files.writeString(folder.resolve(SessionRecorder.CAPTURE_GAPS_FILE), hole.toJsonLine() + "\n");
        return folder;
    }

    private static String[] run(boolean netconsole, String... args) {
        CommandLine cl = netconsole ? Main.commandLine() : Cli.newCommandLine(new ListenerMain());
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new String[] {Integer.toString(code), out.toString(), err.toString()};
    }

    @Test
    void everyToolReportsTheHoles() throws Exception {
        SimulationResult sim = FieldTest.run(ScenarioSpec.straight(30), 3, LossProfile.FIELD, Dialect.TINYOS1);
        Path relay = recording("relay", sim.relayCapture());
        Path listener = recording("listener", sim.listenerCapture());
        Path relayDump = relay.resolve(SessionRecorder.DUMP_FILE);
        Path relayCapture = relay.resolve(SessionRecorder.CAPTURE_FILE);

        String[] d = run(true, "decode", relayDump.toString());
        assertThat(d[0]).isEqualTo("0");
        assertThat(d[2]).contains("decode: " + relayDump + ": recording gap: 1,988 packets (61,234 bytes) missed");
        JsonNode counters = JSON.readTree(d[2].lines().reduce((a, b) -> b).orElseThrow());
        assertThat(counters.get("recordingGaps").asInt()).isEqualTo(1);
        assertThat(counters.get("gapPackets").asLong()).isEqualTo(1_988);
        assertThat(run(true, "decode", relayCapture.toString())[2])
                .contains("recording gap: 61,234 bytes missed at byte");

        String[] p = run(
                true,
                "process",
                relayDump.toString(),
                "--out",
                dir.resolve("out").toString());
        assertThat(p[0]).as(p[2]).isEqualTo("0");
        assertThat(p[2]).contains("RECORDING GAP: 1,988 packets (61,234 bytes) missed");
        JsonNode sum = JSON.readTree(dir.resolve("out").resolve("summary.json").toFile());
        assertThat(sum.at("/inputs/0/recording_gaps/0/packets").asLong()).isEqualTo(1_988);

        String[] s =
                run(false, "stats", listener.resolve(SessionRecorder.DUMP_FILE).toString(), "--json");
        assertThat(s[2]).contains("RECORDING GAP: 1,988 packets");
        assertThat(JSON.readTree(s[1]).at("/recordingGaps/0/bytes").asLong()).isEqualTo(61_234);

        String[] c = run(
                false, "compare", listener.resolve(SessionRecorder.DUMP_FILE).toString(), relayDump.toString());
        assertThat(c[1]).contains("RECORDING GAP: 1,988 packets (61,234 bytes) missed");
        String[] cj = run(
                false,
                "compare",
                listener.resolve(SessionRecorder.CAPTURE_FILE).toString(),
                relayCapture.toString(),
                "--json");
        JsonNode report = JSON.readTree(cj[1]);
        assertThat(report.at("/relay/recordingGaps/0/file_offset").asLong()).isEqualTo(sim.relayCapture().length / 2);
        assertThat(report.at("/listener/recordingGaps/0/bytes").asLong()).isEqualTo(61_234);
    }
}
