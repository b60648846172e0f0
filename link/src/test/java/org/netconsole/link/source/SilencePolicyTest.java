package org.netconsole.link.source;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Duration;
import org.junit.jupiter.api.Test;

class SilencePolicyTest {
    static final long S = 1_000_000_000L;

    @Test
    void limitFollowsTheTrafficSeenWithinFloorAndCeiling() {
        SilencePolicy p = SilencePolicy.DEFAULT;
        assertThat(p.limitNanos(0, 3, 0)).as("too few gaps: the unlearned wait").isEqualTo(120 * S);
        assertThat(p.limitNanos(2 * S, 8, 0))
                .as("telemetry every 2 s: the floor")
                .isEqualTo(30 * S);
        assertThat(p.limitNanos(20 * S, 64, 0)).as("4 x the longest gap").isEqualTo(80 * S);
        assertThat(p.limitNanos(20 * S, 64, 1))
                .as("silent again after a reconnect: twice as long")
                .isEqualTo(160 * S);
        assertThat(p.limitNanos(20 * S, 64, 30)).as("never beyond the ceiling").isEqualTo(600 * S);
        assertThat(p.limitNanos(400 * S, 64, 0))
                .as("a slower network than the ceiling keeps its own pace")
                .isEqualTo(1600 * S);
    }

    @Test
    void nonsenseIsRefused() {
        assertThatThrownBy(() -> new SilencePolicy(Duration.ZERO, 4, 8, Duration.ofMinutes(2), Duration.ofMinutes(10)))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() ->
                        new SilencePolicy(Duration.ofSeconds(1), 0.5, 8, Duration.ofMinutes(2), Duration.ofMinutes(10)))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
