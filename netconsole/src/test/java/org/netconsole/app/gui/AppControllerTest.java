package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.io.SessionRecorder;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.TestFrames;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;

/** The controller without a window: a live source is recorded byte for byte and packet by packet. */
class AppControllerTest {

    /** A live source fed by the test, on the test's thread. */
    static final class TestSource implements ByteSource {
        ByteSink sink;

        @Override
        public String describe() {
            return "test@loopback";
        }

        @Override
        public void start(ByteSink s) {
            sink = s;
            s.onStatus(new SourceStatus(SourceStatus.State.CONNECTED, "connected", 1));
        }

        @Override
        public void close() {
        }
    }

    @Test
    void liveBytesAreRecordedAndReachTheEdtAsSnapshots(@TempDir Path dir) throws Exception {
        AtomicReference<ModelSnapshot> last = new AtomicReference<>();
        try (AppController c = new AppController(dir, last::set)) {
            TestSource src = new TestSource();
            c.connect(src);
            Path folder = c.sourceInfo().recordingFolder();
            assertThat(folder).startsWith(dir);
            TestFrames f = new TestFrames();
            for (int i = 0; i < 20; i++) {
                f.add(TestFrames.telemetry(101, 0, 1, i, 0, List.of()));
            }
            byte[] bytes = f.bytes();
            src.sink.onBytes(bytes, 0, 7, 10); // a frame split across reads
            src.sink.onBytes(bytes, 7, bytes.length - 7, 20);
            // flushed per packet: the files hold everything before the source is even closed
            assertThat(Files.readAllBytes(folder.resolve(SessionRecorder.CAPTURE_FILE))).isEqualTo(bytes);
            assertThat(Files.readAllLines(folder.resolve(SessionRecorder.DUMP_FILE))).hasSize(20);
            await("a snapshot with the 20 packets").atMost(Duration.ofSeconds(5))
                    .until(() -> last.get() != null && last.get().packets().size() >= 20);
            assertThat(last.get().packets()).hasSize(20);
            assertThat(last.get().status().state()).isEqualTo(SourceStatus.State.CONNECTED);
            assertThat(c.sourceInfo().live()).isTrue();
            c.stop();
            assertThat(c.sourceInfo().live()).isFalse();
            assertThat(c.sourceInfo().recordingFolder()).isEqualTo(folder);
        }
    }

    @Test
    void aRecordingFolderThatCannotBeCreatedRefusesTheConnection(@TempDir Path dir) throws Exception {
        Path notADir = dir.resolve("file");
        Files.writeString(notADir, "x");
        try (AppController c = new AppController(notADir, s -> { })) {
            try {
                c.connect(new TestSource());
                throw new AssertionError("a recording folder under a plain file cannot be created");
            } catch (IOException e) {
                assertThat(e.getMessage()).isNotBlank();
            }
        }
    }
}
