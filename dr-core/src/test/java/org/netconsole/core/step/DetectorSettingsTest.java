package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class DetectorSettingsTest {
    @Test
    void theBuilderStartsFromTheDocumentedDefaults() {
        DetectorSettings d = DetectorSettings.builder().build();
        assertThat(d).isEqualTo(DetectorSettings.DEFAULTS);
        assertThat(d.minDelta()).isEqualTo(0.15);
        assertThat(d.relativeThreshold()).isEqualTo(0.10);
        assertThat(d.minPeriodS()).isEqualTo(0.25);
        assertThat(d.turnMaxS()).isEqualTo(8.0);
        assertThat(d.turnMinDeg()).isEqualTo(60.0);
        assertThat(d.endMaxSteps()).isEqualTo(3);
        assertThat(d.endMinSwing()).isEqualTo(0.08);
    }

    @Test
    void namedKnobsChangeOnlyThemselves() {
        DetectorSettings d = DetectorSettings.DEFAULTS.toBuilder()
                .minDelta(0.08)
                .turnBridge(0, 60, 1.7, 0.02)
                .build();
        assertThat(d.minDelta()).isEqualTo(0.08);
        assertThat(d.turnMaxS()).isZero();
        assertThat(d.turnMinSwing()).isEqualTo(0.02);
        assertThat(d.toBuilder().minDelta(0.15).turnBridge(8, 60, 1.7, 0.05).build())
                .isEqualTo(DetectorSettings.DEFAULTS);
    }

    @Test
    void outOfRangeKnobsAreRefused() {
        assertThatThrownBy(
                        () -> DetectorSettings.builder().relativeThreshold(1.5).build())
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> DetectorSettings.builder().boutEnds(-1, 0.08).build())
                .isInstanceOf(IllegalArgumentException.class);
    }
}
