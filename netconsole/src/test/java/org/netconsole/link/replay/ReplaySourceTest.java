package org.netconsole.link.replay;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.model.LiveModel;
import org.netconsole.app.model.TestFrames;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus;

class ReplaySourceTest {

    private static byte[] capture(int telemetryCount) {
        TestFrames f = new TestFrames();
        for (int i = 0; i < telemetryCount; i++) {
            f.add(TestFrames.telemetry(101 + i % 5, 0, 1, i, 0, List.of()));
        }
        return f.bytes();
    }

    @Test
    void captureTimesComeFromTheBaudRate() {
        byte[] data = new byte[5760];
        CaptureTimeline t = new CaptureTimeline("x", data, 57600, 1_000_000);
        // 5760 bytes at 57600 8N1 take exactly one second
        assertThat(t.timeMicros(t.size() - 1)).isEqualTo(2_000_000);
        assertThat(t.timeMicros(0)).isEqualTo(1_000_000 + 64 * 10 * 1_000_000L / 57600);
        assertThat(CaptureTimeline.durationMicros(5760, 57600)).isEqualTo(1_000_000);
        assertThat(CaptureTimeline.durationMicros(1920, 19200)).isEqualTo(1_000_000);
    }

    @Test
    void captureFileEndsAtItsModificationTime(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("c.uart");
        Files.write(f, new byte[11520]);
        Files.setLastModifiedTime(f, FileTime.fromMillis(1_700_000_000_000L));
        CaptureTimeline t = CaptureTimeline.read(f, 57600);
        assertThat(t.timeMicros(t.size() - 1)).isEqualTo(1_700_000_000_000_000L);
        assertThat(t.timeMicros(0)).isEqualTo(1_700_000_000_000_000L - 2_000_000 + 64 * 10 * 1_000_000L / 57600);
    }

    @Test
    void fullSpeedReplayFeedsTheModelEverythingWithRecordedTimes() throws Exception {
        byte[] data = capture(200);
        LiveModel m = new LiveModel();
        CountDownLatch ended = new CountDownLatch(1);
        try (ReplaySource r = new ReplaySource(new CaptureTimeline("t", data, 57600, 0), ReplaySource.FULL_SPEED)) {
            r.start(endSignal(m, ended));
            assertThat(ended.await(10, TimeUnit.SECONDS)).isTrue();
            assertThat(m.snapshot().packets()).hasSize(200);
            assertThat(m.snapshot().nowMicros()).isEqualTo(CaptureTimeline.durationMicros(data.length, 57600));
        }
    }

    @Test
    void realTimeReplayIsPacedByTheBaudRate() throws Exception {
        byte[] data = capture(40); // ~1300 bytes: ~0.23 s at 57600 baud, 2.3 s at 5760 baud
        LiveModel m = new LiveModel();
        try (ReplaySource r = new ReplaySource(new CaptureTimeline("t", data, 5760, 0), 1.0)) {
            r.start(m);
            await("the first bytes")
                    .atMost(Duration.ofSeconds(5))
                    .until(() -> m.snapshot().counters().bytes() > 0);
            // 0.3 s at 576 bytes/s are about 170 bytes, far from all of them
            await("real-time pacing: under half the capture for 0.3 s")
                    .during(Duration.ofMillis(300))
                    .atMost(Duration.ofSeconds(2))
                    .until(() -> m.snapshot().counters().bytes() < data.length / 2);
            r.setSpeed(ReplaySource.FULL_SPEED);
            awaitBytes(m, data.length);
        }
    }

    @Test
    void pauseStopsDeliveryAndSeekBackwardsRewindsTheModel() throws Exception {
        byte[] data = capture(100);
        LiveModel m = new LiveModel();
        try (ReplaySource r = new ReplaySource(new CaptureTimeline("t", data, 57600, 0), ReplaySource.FULL_SPEED)) {
            r.setRewindListener(m::reset);
            r.start(m);
            awaitBytes(m, data.length);
            r.setPaused(true);
            r.seek(r.startMicros() + (r.endMicros() - r.startMicros()) / 2);
            await("the rewind to half-way")
                    .atMost(Duration.ofSeconds(5))
                    .untilAsserted(() -> assertThat(m.snapshot().counters().bytes())
                            .isBetween(data.length / 2L - 64, data.length / 2L + 64));
            long half = m.snapshot().counters().bytes();
            assertThat(r.isPaused()).isTrue();
            await("paused: nothing more for 0.1 s")
                    .during(Duration.ofMillis(100))
                    .atMost(Duration.ofSeconds(2))
                    .until(() -> m.snapshot().counters().bytes() == half);
            r.setPaused(false);
            awaitBytes(m, data.length);
            assertThat(m.snapshot().packets()).hasSize(100); // not 150: the rewind forgot the first pass
        }
    }

    private static void awaitBytes(LiveModel m, long n) {
        await(n + " bytes replayed")
                .atMost(Duration.ofSeconds(10))
                .untilAsserted(() -> assertThat(m.snapshot().counters().bytes()).isEqualTo(n));
    }

    private static ByteSink endSignal(LiveModel m, CountDownLatch ended) {
        return new ByteSink() {
            @Override
            public void onBytes(byte[] data, int off, int len, long timeMicros) {
                m.onBytes(data, off, len, timeMicros);
            }

            @Override
            public void onStatus(SourceStatus s) {
                m.onStatus(s);
                if (s.state() == SourceStatus.State.ENDED) {
                    ended.countDown();
                }
            }
        };
    }
}
