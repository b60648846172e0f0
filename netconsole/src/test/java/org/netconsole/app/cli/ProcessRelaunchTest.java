package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Launcher;
import org.netconsole.link.ChildJvm;

/**
 * {@code process} from the jar's entry runs in a child JVM with C1 alone ({@code -XX:TieredStopAtLevel=1}): the
 * child writes what a run in this JVM writes, and its exit code, stdout and stderr are the command's.
 */
@Timeout(value = 180, unit = TimeUnit.SECONDS)
class ProcessRelaunchTest {
    @TempDir
    Path dir;

    record Ran(int code, String out, String err, boolean c1Child) {}

    @Test
    void processRunsInAC1ChildThatWritesWhatARunHereWrites() throws Exception {
        Path cap = SimulatedLap.write(dir, 5).capture();
        Path here = dir.resolve("here");
        DrCommandsTest.Run a = DrCommandsTest.run("process", cap.toString(), "--out", here.toString());
        assertThat(a.code()).as(a.err()).isZero();
        Path child = dir.resolve("child");
        Ran b = launcher("process", cap.toString(), "--out", child.toString());
        assertThat(b.c1Child())
                .as("a child JVM with -XX:TieredStopAtLevel=1 ran it")
                .isTrue();
        assertThat(b.code()).as(b.err()).isZero();
        assertThat(b.out()).isEqualTo(a.out());
        assertThat(files(child)).isEqualTo(files(here));
        for (String f : files(here)) {
            assertThat(Files.readAllBytes(child.resolve(f))).as(f).isEqualTo(Files.readAllBytes(here.resolve(f)));
        }
    }

    @Test
    void aRefusalKeepsItsExitCodeAndOneLine() throws Exception {
        String missing = dir.resolve("missing.uart").toString();
        DrCommandsTest.Run a =
                DrCommandsTest.run("process", missing, "--out", dir.resolve("o").toString());
        Ran b = launcher("process", missing, "--out", dir.resolve("o").toString());
        assertThat(a.code()).isNotZero();
        assertThat(b.code()).isEqualTo(a.code());
        assertThat(b.err()).isEqualTo(a.err());
    }

    private static List<String> files(Path d) throws Exception {
        try (Stream<Path> s = Files.list(d)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    /**
     * Runs the jar's entry in a JVM of its own, watching its descendants for the C1 child while it runs. The class
     * path goes in an argument file, as a short command line is what the JVM can read back of its own (a test's class
     * path is kilobytes long: then the command runs in its first JVM).
     */
    private Ran launcher(String... args) throws Exception {
        Path argFile = Files.writeString(
                dir.resolve("classpath.args"), "-cp " + ChildJvm.quote(System.getProperty("java.class.path")));
        List<String> cmd = new ArrayList<>(List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "@" + argFile,
                Launcher.class.getName()));
        cmd.addAll(List.of(args));
        Path out = Files.createTempFile(dir, "out", ".txt");
        Path err = Files.createTempFile(dir, "err", ".txt");
        Process p = new ProcessBuilder(cmd)
                .redirectOutput(out.toFile())
                .redirectError(err.toFile())
                .start();
        boolean c1Child = false;
        while (!p.waitFor(5, TimeUnit.MILLISECONDS)) { // the child lives as long as the command runs
            c1Child |= p.descendants().anyMatch(ProcessRelaunchTest::isC1Child);
        }
        return new Ran(
                p.exitValue(),
                Files.readString(out, StandardCharsets.UTF_8),
                Files.readString(err, StandardCharsets.UTF_8),
                c1Child);
    }

    private static boolean isC1Child(ProcessHandle h) {
        List<String> a = Arrays.asList(h.info().arguments().orElse(new String[0]));
        return a.contains("-XX:TieredStopAtLevel=1") && a.contains("-Dnetconsole.c1=true");
    }
}
