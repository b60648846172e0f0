package org.netconsole.app.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link OutputFolder#writeAll}: the run's files at once, listed in their order, failures in that order. */
class OutputFolderTest {
    @TempDir
    Path dir;

    private static OutputFolder.Content text(String s) {
        return o -> o.write(s.getBytes(StandardCharsets.UTF_8));
    }

    @Test
    void filesAreWrittenAtOnceAndListedInTheirOrder() throws Exception {
        OutputFolder f = new OutputFolder(dir, "summary.json");
        CountDownLatch second = new CountDownLatch(1);
        boolean[] overlapped = {false};
        f.writeAll(List.of(
                new OutputFolder.Entry("8001-1.csv", o -> {
                    try { // with two cores the second file is written meanwhile
                        overlapped[0] = second.await(30, TimeUnit.SECONDS);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                    o.write('a');
                }),
                new OutputFolder.Entry("8001-1.geojson", o -> {
                    o.write('b');
                    second.countDown();
                }),
                new OutputFolder.Entry("8002-1.csv", text("c"))));
        assertThat(f.written()).containsExactly("8001-1.csv", "8001-1.geojson", "8002-1.csv");
        assertThat(Files.readString(dir.resolve("8001-1.csv"))).isEqualTo("a");
        assertThat(Files.readString(dir.resolve("8001-1.geojson"))).isEqualTo("b");
        assertThat(Files.readString(dir.resolve("8002-1.csv"))).isEqualTo("c");
        if (Runtime.getRuntime().availableProcessors() >= 2) {
            assertThat(overlapped[0]).isTrue();
        }
        try (var s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString()))
                    .doesNotContain("summary.json")
                    .hasSize(3);
        }
    }

    @Test
    void startedWritesLetTheCallerWorkAndAreListedOnceAwaited() throws Exception {
        OutputFolder f = new OutputFolder(dir, "summary.json");
        CountDownLatch callerWorked = new CountDownLatch(1);
        boolean[] waited = {false};
        OutputFolder.Writes w = f.start(List.of(
                new OutputFolder.Entry("8001-1.csv", o -> {
                    try { // the caller's work goes on while this file is being written
                        waited[0] = callerWorked.await(30, TimeUnit.SECONDS);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                    o.write('a');
                }),
                new OutputFolder.Entry("8001-1.geojson", text("b"))));
        if (Runtime.getRuntime().availableProcessors() >= 2) {
            assertThat(f.written()).isEmpty(); // listed only once awaited
        }
        callerWorked.countDown();
        w.await();
        assertThat(f.written()).containsExactly("8001-1.csv", "8001-1.geojson");
        assertThat(Files.readString(dir.resolve("8001-1.csv"))).isEqualTo("a");
        if (Runtime.getRuntime().availableProcessors() >= 2) {
            assertThat(waited[0]).isTrue();
        }
        OutputFolder.Writes failing = f.start(List.of(
                new OutputFolder.Entry("8002-1.csv", o -> {
                    throw new IOException("disk full");
                }),
                new OutputFolder.Entry("8002-1.geojson", text("c"))));
        assertThatThrownBy(failing::await)
                .isInstanceOf(OutputFolder.WriteException.class)
                .hasMessageContaining("8002-1.csv");
    }

    @Test
    void theFirstFailureInTheFilesOrderIsThrown() throws Exception {
        OutputFolder f = new OutputFolder(dir, "summary.json");
        assertThatThrownBy(() -> f.writeAll(List.of(
                        new OutputFolder.Entry("8001-1.csv", text("a")),
                        new OutputFolder.Entry("8001-1.geojson", o -> {
                            throw new IOException("disk full");
                        }),
                        new OutputFolder.Entry("8002-1.csv", o -> {
                            throw new IOException("gone");
                        }))))
                .isInstanceOf(OutputFolder.WriteException.class)
                .hasMessageContaining("8001-1.geojson")
                .hasMessageContaining("disk full");
        assertThat(f.written()).containsExactly("8001-1.csv");
        try (var s = Files.list(dir)) { // no temporary file left behind
            assertThat(s.map(p -> p.getFileName().toString())).containsExactly("8001-1.csv");
        }
    }

    @Test
    void anErrorOfAWriterReachesTheCaller() throws Exception {
        OutputFolder f = new OutputFolder(dir, "summary.json");
        assertThatThrownBy(() -> f.writeAll(List.of(
                        new OutputFolder.Entry("8001-1.csv", text("a")), new OutputFolder.Entry("8001-1.geojson", o -> {
                            throw new OutOfMemoryError("Java heap space");
                        }))))
                .isInstanceOf(OutOfMemoryError.class); // the command's own handler turns it into its one line
    }
}
