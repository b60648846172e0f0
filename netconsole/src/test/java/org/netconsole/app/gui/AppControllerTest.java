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
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.TestFrames;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.link.record.SessionRecorder;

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
        public void close() {}
    }

    @Test
    void liveBytesAreRecordedAndReachTheEdtAsSnapshots(@TempDir Path dir) throws Exception {
        AtomicReference<ModelSnapshot> last = new AtomicReference<>();
        try (AppController c = new AppController(dir, last::set)) {
            TestSource src = new TestSource();
            c.connect(src);
            // the folder comes with the first byte: a link that never sends leaves nothing behind
            assertThat(c.sourceInfo().recordingFolder()).isNull();
            try (var listing = Files.list(dir)) {
                assertThat(listing).isEmpty();
            }
            TestFrames f = new TestFrames();
            for (int i = 0; i < 20; i++) {
                f.add(TestFrames.telemetry(101, 0, 1, i, 0, List.of()));
            }
            byte[] bytes = f.bytes();
            src.sink.onBytes(bytes, 0, 7, 10); // a frame split across reads
            src.sink.onBytes(bytes, 7, bytes.length - 7, 20);
            Path folder = c.sourceInfo().recordingFolder();
            assertThat(folder).startsWith(dir);
            // flushed per packet: the files hold everything before the source is even closed
            assertThat(Files.readAllBytes(folder.resolve(SessionRecorder.CAPTURE_FILE)))
                    .isEqualTo(bytes);
            assertThat(Files.readAllLines(folder.resolve(SessionRecorder.DUMP_FILE)))
                    .hasSize(20);
            await("a snapshot with the 20 packets")
                    .atMost(Duration.ofSeconds(5))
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
    void aChangedRecordingFolderTakesEffectAtTheNextConnection(@TempDir Path dir) throws Exception {
        try (AppController c = new AppController(dir.resolve("first"), s -> {})) {
            TestSource a = new TestSource();
            c.connect(a);
            c.setRecordingBase(dir.resolve("second")); // while connected: this connection keeps its folder
            byte[] bytes = new TestFrames()
                    .add(TestFrames.telemetry(101, 0, 1, 0, 0, List.of()))
                    .bytes();
            a.sink.onBytes(bytes, 0, bytes.length, 10);
            assertThat(c.sourceInfo().recordingFolder()).startsWith(dir.resolve("first"));
            c.stop();
            TestSource b = new TestSource();
            c.connect(b); // the next one records under the new folder, no restart
            b.sink.onBytes(bytes, 0, bytes.length, 20);
            assertThat(c.sourceInfo().recordingFolder()).startsWith(dir.resolve("second"));
            assertThat(Files.readAllBytes(c.sourceInfo().recordingFolder().resolve(SessionRecorder.CAPTURE_FILE)))
                    .isEqualTo(bytes);
        }
    }

    @Test
    void aReplaysModelClockIsTheDataTimeNotTheWallClock() throws Exception {
        AtomicReference<ModelSnapshot> last = new AtomicReference<>();
        long start = 1_600_000_000_000_000L; // September 2020: far from the wall clock
        byte[] capture = FieldCapture.build(6, 40, 55);
        try (AppController c = new AppController(null, last::set)) {
            var r = c.replay(
                    new org.netconsole.link.replay.CaptureTimeline("old.uart", capture, 57600, start),
                    org.netconsole.link.replay.ReplaySource.FULL_SPEED);
            await("the replay ended")
                    .atMost(Duration.ofSeconds(10))
                    .until(() -> r.atEnd()
                            && last.get() != null
                            && last.get().status() != null
                            && last.get().status().state() == SourceStatus.State.ENDED);
            // nodes go stale by the replay's time: the publisher never moves a replay's clock to now
            assertThat(last.get().nowMicros()).isEqualTo(r.endMicros());
            assertThat(last.get().network().nodes()).noneMatch(n -> n.stale() && n.telemetry() != null);
            // and nothing flows once it ended: the rates are 0, not the last second's
            assertThat(last.get().packetsPerSecond()).isZero();
            assertThat(last.get().bytesPerSecond()).isZero();
        }
    }

    @Test
    void aRecordingFolderThatCannotBeCreatedRefusesTheConnection(@TempDir Path dir) throws Exception {
        Path notADir = dir.resolve("file");
        Files.writeString(notADir, "x");
        try (AppController c = new AppController(notADir, s -> {})) {
            try {
                c.connect(new TestSource());
                throw new AssertionError("a recording folder under a plain file cannot be created");
            } catch (IOException e) {
                assertThat(e.getMessage()).isNotBlank();
            }
        }
    }
}
