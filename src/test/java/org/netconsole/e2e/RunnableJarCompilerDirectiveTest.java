package org.netconsole.e2e;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.bench.WireCapture;

/**
 * {@code java -jar netconsole.jar decode} adds its compiler directive (app.CompilerDirectives): the jar's manifest
 * opens the JDK packages it needs, and C2's inlining decisions show the directive's refusals. Needs the jar: runs
 * in {@code mvn verify}.
 */
class RunnableJarCompilerDirectiveTest {
    @TempDir
    Path dir;

    @Test
    void decodeThroughTheJarTakesItsDirective() throws Exception {
        assumeTrue(Files.exists(BundledLibrariesTest.JAR), "netconsole.jar is built by 'mvn package' / 'mvn verify'");
        Path capture = dir.resolve("c.uart");
        Files.write(capture, WireCapture.capture(3 << 20, 7, WireCapture.Mix.TINYOS1));
        Path out = dir.resolve("out.txt");
        Process p = new ProcessBuilder(List.of(
                        Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                        "-XX:+UnlockDiagnosticVMOptions",
                        "-XX:+PrintInlining",
                        "-jar",
                        BundledLibrariesTest.JAR.toString(),
                        "decode",
                        capture.toString()))
                .redirectOutput(out.toFile())
                .redirectError(new File("/dev/null"))
                .start();
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).isZero();
        // PrintInlining writes to stdout, among the JSON lines
        try (var lines = Files.lines(out)) {
            assertThat(lines.filter(l -> l.contains("disallowed by CompileCommand"))
                            .anyMatch(l -> l.contains("org.netconsole.")))
                    .isTrue();
        }
    }
}
