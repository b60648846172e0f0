package org.netconsole.link.replay;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.model.LiveModel;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.TestFrames;
import org.netconsole.link.record.SessionRecorder;

class DumpTimelineTest {
    @Test
    void aRecordedDumpReplaysWithItsRecordedTimesIntoTheSameModel(@TempDir Path dir) throws Exception {
        // record a live-like session with the real recorder, then replay the dump
        LiveModel live = new LiveModel();
        Path folder;
        try (SessionRecorder rec = new SessionRecorder(dir.resolve("s"))) {
            folder = rec.folder();
            live.addPacketListener(r -> rec.onPacket(r.received()));
            for (int i = 0; i < 30; i++) {
                byte[] b = TestFrames.frame(TestFrames.telemetry(101 + i % 3, 0, 1, i, 0, List.of()));
                rec.onBytes(b, 0, b.length);
                live.onBytes(b, 0, b.length, 1_000_000_000L + i * 1_000_000L);
            }
        }
        Timeline dump = Replays.open(folder.resolve(SessionRecorder.DUMP_FILE), 57600);
        assertThat(dump).isInstanceOf(DumpTimeline.class);
        assertThat(dump.size()).isEqualTo(30);
        assertThat(dump.timeMicros(29)).isEqualTo(1_029_000_000L);
        Timeline capture = Replays.open(folder.resolve(SessionRecorder.CAPTURE_FILE), 57600);
        assertThat(capture).isInstanceOf(CaptureTimeline.class);

        LiveModel replayed = new LiveModel();
        try (ReplaySource r = new ReplaySource(dump, ReplaySource.FULL_SPEED)) {
            r.start(replayed);
            await("30 packets replayed")
                    .atMost(Duration.ofSeconds(5))
                    .until(() -> replayed.snapshot().packets().size() >= 30);
        }
        ModelSnapshot a = live.snapshot();
        ModelSnapshot b = replayed.snapshot();
        assertThat(b.packets()).hasSize(30);
        assertThat(b.nowMicros()).isEqualTo(a.nowMicros());
        assertThat(b.network().nodes()).isEqualTo(a.network().nodes());
    }
}
