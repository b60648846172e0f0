package org.netconsole.e2e.arch;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** No main source file over 600 lines (issue 16): a class that long does more than one thing. */
class SourceSizeTest {
    private static final int MAX_LINES = 600;

    @Test
    void noMainSourceFileIsOver600Lines() throws IOException {
        Path root = Path.of(System.getProperty("user.dir")).getParent(); // e2e runs in its module folder
        List<String> tooLong;
        try (Stream<Path> files = Files.walk(root)) {
            tooLong = files.filter(p -> p.toString().endsWith(".java"))
                    .filter(p -> p.toString().contains("/src/main/java/"))
                    .filter(p -> !p.toString().contains("/target/"))
                    .filter(p -> lines(p) > MAX_LINES)
                    .map(p -> root.relativize(p) + ": " + lines(p) + " lines")
                    .toList();
        }
        assertThat(tooLong).isEmpty();
        assertThat(root.resolve("dr-core/src/main/java")).isDirectory(); // the walk saw the tree
    }

    private static long lines(Path p) {
        try (Stream<String> s = Files.lines(p)) {
            return s.count();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
