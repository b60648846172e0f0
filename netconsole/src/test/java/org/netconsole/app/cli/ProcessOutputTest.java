package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardWatchEventKinds;
import java.nio.file.WatchService;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import org.netconsole.core.msg.Message;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.link.ChildJvm;

/** `process` never leaves half a file, never follows a symlink, and its summary.json describes its own files. */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class ProcessOutputTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    private Path lap() throws Exception {
        return SimulatedLap.write(dir, 3).capture();
    }

    private static List<String> names(Path d) throws Exception {
        try (Stream<Path> s = Files.list(d)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void aSymlinkInTheOutputFolderIsReplacedNotFollowed() throws Exception {
        Path cap = lap();
        Path out = Files.createDirectories(dir.resolve("out"));
        Path victim = Files.writeString(dir.resolve("victim.txt"), "keep me\n");
        String label = SimulatedLap.write(dir, 3).label();
        Files.createSymbolicLink(out.resolve(label + ".csv"), victim);
        Files.createSymbolicLink(out.resolve("summary.json"), victim);
        DrCommandsTest.Run r = DrCommandsTest.run("process", cap.toString(), "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(Files.readString(victim)).isEqualTo("keep me\n");
        assertThat(Files.isSymbolicLink(out.resolve(label + ".csv"))).isFalse();
        assertThat(Files.readAllLines(out.resolve(label + ".csv")).get(0)).startsWith("point,t_s");
        assertThat(Files.isSymbolicLink(out.resolve("summary.json"))).isFalse();
    }

    @Test
    void summaryListsExactlyItsRunsFilesAndEarlierOnesAreKeptAndReported() throws Exception {
        Path cap = lap();
        String label = SimulatedLap.write(dir, 3).label();
        Path out = Files.createDirectories(dir.resolve("out"));
        Files.writeString(out.resolve(label + ".csv"), "step,t_s\n1,0.5\n"); // an earlier run of the same session
        Files.writeString(out.resolve("8002-7.csv"), "step,t_s\n"); // an earlier run of another session
        Files.writeString(out.resolve("notes.txt"), "the operator's own file\n");
        Files.writeString(out.resolve(".netconsole-" + label + ".csv-1234.tmp"), "half a file a kill -9 left");
        DrCommandsTest.Run r = DrCommandsTest.run("process", cap.toString(), "--out", out.toString());
        assertThat(r.code()).as(r.err()).isZero();
        JsonNode sum = JSON.readTree(out.resolve("summary.json").toFile());
        List<String> files = new ArrayList<>();
        sum.get("files").forEach(n -> files.add(n.asText()));
        assertThat(files).containsExactly(label + ".csv", label + ".geojson");
        assertThat(sum.get("other_files").get(0).asText()).isEqualTo("8002-7.csv");
        assertThat(r.err()).contains("1 file from an earlier run kept, not part of this one: 8002-7.csv");
        assertThat(names(out))
                .containsExactly(label + ".csv", label + ".geojson", "8002-7.csv", "notes.txt", "summary.json");
        assertThat(Files.readAllLines(out.resolve(label + ".csv")).size()) // the header, the start, the steps
                .isEqualTo(sum.at("/sessions/0/steps/total").asInt() + 2);
    }

    /** Every output present is whole, and summary.json, when present, names files that are all there. */
    private static void assertConsistent(Path out) throws Exception {
        List<String> present = names(out);
        JsonNode sum = null;
        List<String> listed = new ArrayList<>();
        if (present.contains("summary.json")) {
            sum = JSON.readTree(out.resolve("summary.json").toFile());
            if (sum.has("files")) {
                sum.get("files").forEach(f -> listed.add(f.asText()));
            } else { // a summary that does not list its files describes these
                sum.get("sessions")
                        .forEach(n -> listed.addAll(List.of(
                                n.get("file").asText() + ".csv", n.get("file").asText() + ".geojson")));
            }
            assertThat(present).containsAll(listed);
        }
        for (String n : present) {
            Path p = out.resolve(n);
            if (n.endsWith(".csv")) {
                String csv = Files.readString(p);
                assertThat(csv).as(n + " is whole").endsWith("\n");
                int columns = org.netconsole.maps.export.CsvWriter.COLUMNS.size();
                assertThat(csv.lines().skip(1)).as(n).allMatch(l -> l.split(",").length == columns);
                if (listed.contains(n)) {
                    assertThat(csv.lines().count())
                            .as(n)
                            .isEqualTo(sum.at("/sessions/0/steps/total").asLong() + 2);
                }
            } else if (n.endsWith(".geojson")) {
                assertThat(JSON.readTree(p.toFile())
                                .at("/features/0/geometry/type")
                                .asText())
                        .as(n)
                        .isNotEmpty();
            } else {
                assertThat(n)
                        .as("only outputs, the summary and our temporary files")
                        .matches("summary\\.json|\\..*\\.tmp");
            }
        }
    }

    @Test
    void killMinus9DuringTheWriteLeavesNoHalfFileAndNoWrongSummary() throws Exception {
        SyntheticWalk.Result walk = SyntheticWalk.straight(40_000, 30, SyntheticWalk.Gait.normal(), 5);
        List<Message> msgs = walk.exfil(0x8001, 1);
        Path cap = Files.write(dir.resolve("long.uart"), DrCommandsTest.capture(msgs, 0));
        Path out = Files.createDirectories(dir.resolve("out"));
        // an earlier, complete run of another input in the same folder
        DrCommandsTest.Run before = DrCommandsTest.run("process", lap().toString(), "--out", out.toString());
        assertThat(before.code()).as(before.err()).isZero();
        for (int attempt = 0; attempt < 2; attempt++) {
            try (WatchService w = FileSystems.getDefault().newWatchService()) {
                out.register(w, StandardWatchEventKinds.ENTRY_CREATE, StandardWatchEventKinds.ENTRY_MODIFY);
                Process p = new ProcessBuilder(
                                ChildJvm.java(Main.class.getName(), "process", cap.toString(), "--out", out.toString()))
                        .redirectErrorStream(true)
                        .redirectOutput(dir.resolve("child.log").toFile())
                        .start();
                try {
                    boolean created = false;
                    while (!created && p.isAlive()) {
                        var key = w.poll(100, TimeUnit.MILLISECONDS);
                        if (key != null) {
                            for (var e : key.pollEvents()) {
                                String n = e.context().toString();
                                created |= n.endsWith(".csv") || n.endsWith(".tmp") || n.endsWith(".geojson");
                            }
                            key.reset();
                        }
                    }
                    p.destroyForcibly(); // SIGKILL while the first output is being written (created or rewritten)
                    assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
                    assertThat(created)
                            .as("the child wrote an output before it ended")
                            .isTrue();
                } finally {
                    p.destroyForcibly();
                }
            }
            assertConsistent(out);
        }
        // the next run cleans up and completes
        DrCommandsTest.Run after = DrCommandsTest.run("process", cap.toString(), "--out", out.toString());
        assertThat(after.code()).as(after.err()).isZero();
        assertConsistent(out);
        assertThat(names(out)).noneMatch(n -> n.endsWith(".tmp"));
    }

    @Test
    void aFullDiskExits3NamingTheFileAndLeavesNoSummary() throws Exception {
        assumeTrue(ChildJvm.canMountTmpfs(), "needs root and unshare -m for a small tmpfs");
        Path cap = lap();
        Path mnt = Files.createDirectories(dir.resolve("small"));
        Path out = mnt.resolve("out");
        String body =
                ChildJvm.shell(ChildJvm.java(Main.class.getName(), "process", cap.toString(), "--out", out.toString()))
                        + "; code=$?; ls -a " + ChildJvm.quote(out.toString()) + "; (exit $code)";
        ChildJvm.Result r = ChildJvm.sh(ChildJvm.inSmallTmpfs(mnt, 16, body), Duration.ofSeconds(60));
        assertThat(r.out()).contains("exit 3");
        assertThat(r.err().strip().lines()).hasSize(1);
        assertThat(r.err())
                .contains(
                        "process: cannot write " + out.resolve(""),
                        "No space left on device",
                        "holds no complete run (no summary.json)")
                .doesNotContain("Exception");
        assertThat(r.out()).doesNotContain("summary.json").doesNotContain(".tmp");
        assertThat(Files.exists(mnt.resolve("out"), LinkOption.NOFOLLOW_LINKS)).isFalse(); // it was on the tmpfs
    }
}
