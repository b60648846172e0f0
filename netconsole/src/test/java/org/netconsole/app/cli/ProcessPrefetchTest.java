package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;

/**
 * The plain {@code process CAPTURE --out DIR} read and reconstructed ahead: taken only for the same inputs and knobs,
 * and the run writes the same bytes as one without it.
 */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class ProcessPrefetchTest {
    @TempDir
    Path dir;

    @Test
    void onlyThePlainFormIsTakenAhead() throws Exception {
        Path a = Files.writeString(dir.resolve("a.uart"), "x");
        Path b = Files.writeString(dir.resolve("b.uart"), "y");
        String sa = a.toString();
        String sb = b.toString();
        assertThat(ProcessPrefetch.plainInputs(new String[] {"process", sa, "--out", "o"}))
                .containsExactly(a);
        assertThat(ProcessPrefetch.plainInputs(new String[] {"process", "--out=o", sa, sb}))
                .containsExactly(a, b);
        assertThat(ProcessPrefetch.plainInputs(new String[] {"process", "--out", "o", sb, sa}))
                .containsExactly(b, a);
        for (String[] other : List.of(
                new String[] {"process", sa},
                new String[] {"process", sa, "--out", "o", "--k", "0.6"},
                new String[] {"process", sa, "--out", "o", "--out", "p"},
                new String[] {"process", sa, "--out"},
                new String[] {"process", "@" + sa, "--out", "o"},
                new String[] {"process", sa, "--out", "o", "--report", "r.html"},
                new String[] {"process", dir.resolve("missing.uart").toString(), "--out", "o"},
                new String[] {"process", dir.toString(), "--out", "o"},
                new String[] {"decode", sa},
                new String[] {"process", "-h"})) {
            assertThat(ProcessPrefetch.plainInputs(other))
                    .as(String.join(" ", other))
                    .isNull();
        }
    }

    @Test
    void aRunThatTakesTheWorkAheadWritesTheBytesOfARunWithout() throws Exception {
        Path cap = SimulatedLap.write(dir, 5).capture();
        Output alone = run(
                null, "process", cap.toString(), "--out", dir.resolve("alone").toString());
        ProcessPrefetch pre = ProcessPrefetch.begin(List.of(cap));
        Output ahead = run(
                pre, "process", cap.toString(), "--out", dir.resolve("ahead").toString());
        assertThat(pre.taken()).isTrue();
        assertThat(ahead).isEqualTo(alone);
    }

    @Test
    void otherKnobsOrOtherInputsAreNotTakenFromIt() throws Exception {
        Path cap = SimulatedLap.write(dir, 5).capture();
        Path other = SimulatedLap.write(Files.createDirectories(dir.resolve("other")), 6)
                .capture();
        // K moves the turns' centripetal correction in prepare and every length in reconstruct
        Output k = run(
                null,
                "process",
                cap.toString(),
                "--k",
                "0.6",
                "--out",
                dir.resolve("k").toString());
        Output kAhead = run(
                ProcessPrefetch.begin(List.of(cap)),
                "process",
                cap.toString(),
                "--k",
                "0.6",
                "--out",
                dir.resolve("k-ahead").toString());
        assertThat(kAhead).isEqualTo(k);
        assertThat(k)
                .isNotEqualTo(run(
                        null,
                        "process",
                        cap.toString(),
                        "--out",
                        dir.resolve("plain").toString()));
        Output o = run(
                null,
                "process",
                other.toString(),
                "--out",
                dir.resolve("x-other").toString());
        ProcessPrefetch elsewhere = ProcessPrefetch.begin(List.of(cap));
        assertThat(run(
                        elsewhere,
                        "process",
                        other.toString(),
                        "--out",
                        dir.resolve("x-other-ahead").toString()))
                .isEqualTo(o);
        assertThat(elsewhere.taken()).isFalse();
    }

    /** A run's exit code, stdout, stderr and output files (summary.json with its folder's path taken out). */
    record Output(int code, String out, String err, List<String> files) {}

    private static Output run(ProcessPrefetch pre, String... args) throws Exception {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.execute(args, new PrintWriter(out, true), new PrintWriter(err, true), pre);
        Path folder = Path.of(args[args.length - 1]);
        List<String> files;
        try (Stream<Path> s = Files.list(folder)) {
            files = s.sorted()
                    .map(p -> p.getFileName() + "\n" + read(p).replace(folder.toString(), "OUT"))
                    .toList();
        }
        return new Output(code, out.toString(), err.toString(), files);
    }

    private static String read(Path p) {
        try {
            return Files.readString(p);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
