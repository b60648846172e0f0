package org.netconsole.app.model;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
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
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
            while ((got.isEmpty() || got.get(got.size() - 1).packets().size() < 2000) && System.nanoTime() < deadline) {
                Thread.sleep(10);
            }
            int n = got.size();
            assertThat(got.get(n - 1).packets()).hasSize(2000);
            // 2000 packets did not cause 2000 snapshots
            assertThat(n).isLessThan(2000);
            Thread.sleep(200); // no data: nothing more is published
            assertThat(got).hasSize(n);
        }
    }
}
