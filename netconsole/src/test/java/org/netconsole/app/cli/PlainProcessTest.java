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

/** The plain {@code process CAPTURE... --out DIR} without picocli: what picocli's run of the same arguments does. */
@Timeout(value = 120, unit = TimeUnit.SECONDS)
class PlainProcessTest {
    @TempDir
    Path dir;

    @Test
    void onlyAPlainDirIsTakenWithoutPicocli() {
        assertThat(PlainProcess.outDir(new String[] {"process", "a", "--out", "o"}))
                .isEqualTo(Path.of("o"));
        assertThat(PlainProcess.outDir(new String[] {"process", "--out=o/p", "a"}))
                .isEqualTo(Path.of("o/p"));
        for (String[] other : List.of(
                new String[] {"process", "a"},
                new String[] {"process", "a", "--out"},
                new String[] {"process", "a", "--out="},
                new String[] {"process", "a", "--out", "-o"},
                new String[] {"process", "a", "--out", "--k"},
                new String[] {"process", "a", "--out", "@args"},
                new String[] {"process", "a", "--out=@args"})) {
            assertThat(PlainProcess.outDir(other)).as(String.join(" ", other)).isNull();
        }
    }

    @Test
    void otherFormsAreLeftToPicocli() throws Exception {
        Path cap = SimulatedLap.write(dir, 5).capture();
        String c = cap.toString();
        String o = dir.resolve("o").toString();
        for (String[] other : List.of(
                new String[] {"process", c, "--out", o, "--k", "0.6"},
                new String[] {"process", c, "--out", "-o"},
                new String[] {"process", c, "--report", dir.resolve("r.html").toString()},
                new String[] {"process", "--help"},
                new String[] {"process", c})) {
            StringWriter out = new StringWriter();
            StringWriter err = new StringWriter();
            assertThat(PlainProcess.run(other, new PrintWriter(out), new PrintWriter(err), null))
                    .as(String.join(" ", other))
                    .isNull();
            assertThat(out.toString() + err).isEmpty();
        }
        assertThat(dir.resolve("o")).doesNotExist();
    }

    @Test
    void aPlainRunWritesWhatPicocliRunsWrite() throws Exception {
        Path cap = SimulatedLap.write(dir, 5).capture();
        Path other = SimulatedLap.write(Files.createDirectories(dir.resolve("other")), 6)
                .capture();
        String[] one = {"process", cap.toString(), "--out", dir.resolve("one").toString()};
        Output p = plain(one);
        assertThat(p).isEqualTo(picocli(one, "one-p"));
        assertThat(p.code()).isZero();
        assertThat(p.out()).contains("steps");
        assertThat(p.files()).hasSize(3); // the session's CSV and GeoJSON, summary.json
        // two captures of one session (8001-1): refused, as picocli's run refuses them
        String[] two = {"process", "--out=" + dir.resolve("two"), other.toString(), cap.toString()};
        Output both = plain(two);
        assertThat(both).isEqualTo(picocli(two, "two-p"));
        assertThat(both.err()).startsWith("process: ");
    }

    @Test
    void thePlainFormsKnobsAreThePrefetchsDefaults() throws Exception {
        // a plain run takes the prefetch's DrParameters as its own, uncompared: they must be the options' defaults
        assertThat(new DrOptions().parameters()).isEqualTo(org.netconsole.core.dr.DrParameters.defaults());
        assertThat(new DrOptions().warnings()).isEmpty();
        Path cap = SimulatedLap.write(dir, 5).capture();
        String[] args = {
            "process", cap.toString(), "--out", dir.resolve("ahead").toString()
        };
        ProcessPrefetch pre = ProcessPrefetch.begin(List.of(cap));
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        assertThat(PlainProcess.run(args, new PrintWriter(out, true), new PrintWriter(err, true), pre))
                .isZero();
        assertThat(pre.taken()).isTrue();
        Output alone = plain(new String[] {
            "process", cap.toString(), "--out", dir.resolve("alone").toString()
        });
        assertThat(out.toString()).isEqualTo(alone.out());
        assertThat(err.toString()).isEqualTo(alone.err());
        assertThat(run(args, true).files()).isEqualTo(alone.files()); // the same folder again: the same files
    }

    @Test
    void aPlainRunFailsAsPicocliRunsFail() throws Exception {
        Path cap = SimulatedLap.write(dir, 5).capture();
        Path file = Files.writeString(dir.resolve("file"), "not a folder");
        Path garbage = Files.writeString(dir.resolve("garbage.uart"), "{ this is no capture");
        for (String[] bad : List.of(
                new String[] {"process", cap.toString(), "--out", file.toString()},
                new String[] {
                    "process", cap.toString(), "--out", file.resolve("below").toString()
                },
                new String[] {
                    "process", garbage.toString(), "--out", dir.resolve("g").toString()
                })) {
            Output p = plain(bad);
            assertThat(p.code()).as(String.join(" ", bad)).isNotZero();
            assertThat(p.err()).startsWith("process: ").hasLineCount(1);
            // the same folder where it is a file (neither run writes one), a folder of its own otherwise
            assertThat(p).isEqualTo(bad[3].startsWith(file.toString()) ? run(bad, false) : picocli(bad, "g-p"));
        }
    }

    /** A run's exit code, stdout, stderr and output files (their folder's path taken out). */
    record Output(int code, String out, String err, List<String> files) {}

    private static Output plain(String[] args) throws Exception {
        return run(args, true);
    }

    /** The same arguments through picocli, into the folder {@code to} beside the plain run's. */
    private static Output picocli(String[] args, String to) throws Exception {
        String[] moved = args.clone();
        for (int i = 0; i < moved.length; i++) {
            if (moved[i].equals("--out")) {
                moved[i + 1] = Path.of(moved[i + 1]).resolveSibling(to).toString();
            } else if (moved[i].startsWith("--out=")) {
                moved[i] = "--out=" + Path.of(moved[i].substring(6)).resolveSibling(to);
            }
        }
        Output o = run(moved, false);
        String folder = outOf(moved).toString();
        String mine = outOf(args).toString();
        return new Output(o.code(), o.out().replace(folder, mine), o.err().replace(folder, mine), o.files());
    }

    private static Output run(String[] args, boolean plain) throws Exception {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        PrintWriter o = new PrintWriter(out, true);
        PrintWriter e = new PrintWriter(err, true);
        Integer code = plain
                ? PlainProcess.run(args, o, e, null)
                : (Integer) Main.commandLine().setOut(o).setErr(e).execute(args);
        assertThat(code).as("taken").isNotNull();
        Path folder = outOf(args);
        List<String> files = List.of();
        if (Files.isDirectory(folder)) {
            try (Stream<Path> s = Files.list(folder)) {
                files = s.sorted()
                        .map(p -> p.getFileName() + "\n" + read(p).replace(folder.toString(), "OUT"))
                        .toList();
            }
        }
        return new Output(code, out.toString(), err.toString(), files);
    }

    private static Path outOf(String[] args) {
        for (int i = 0; i < args.length; i++) {
            if (args[i].equals("--out")) {
                return Path.of(args[i + 1]);
            }
            if (args[i].startsWith("--out=")) {
                return Path.of(args[i].substring(6));
            }
        }
        throw new IllegalArgumentException("no --out");
    }

    private static String read(Path p) {
        try {
            return Files.readString(p);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
