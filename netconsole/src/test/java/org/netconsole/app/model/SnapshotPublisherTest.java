package org.netconsole.app.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;

class SnapshotPublisherTest {
    @Test
    void publishesOnlyWhenSomethingChangedAndCoalescesBursts() throws Exception {
        LiveModel m = new LiveModel();
        List<ModelSnapshot> got = new CopyOnWriteArrayList<>();
        try (SnapshotPublisher p = new SnapshotPublisher(m, 30, null, got::add)) {
            byte[] b = TestFrames.frame(TestFrames.telemetry(101, 0, 1, 1, 0, List.of()));
            for (int i = 0; i < 2000; i++) {
                m.onBytes(b, 0, b.length, i);
            }
            await("a snapshot with all 2000 packets")
                    .atMost(Duration.ofSeconds(5))
                    .until(() ->
                            !got.isEmpty() && got.get(got.size() - 1).packets().size() >= 2000);
            int n = got.size();
            assertThat(got.get(n - 1).packets()).hasSize(2000);
            // 2000 packets did not cause 2000 snapshots
            assertThat(n).isLessThan(2000);
            await("no data: nothing more published for 0.2 s")
                    .during(Duration.ofMillis(200))
                    .atMost(Duration.ofSeconds(2))
                    .until(() -> got.size() == n);
        }
    }
}
