package org.netconsole.core.dr;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class TimeSpanTest {
    @Test
    void aSpanContainsItsEndsAndWhatLiesBetween() {
        TimeSpan s = new TimeSpan(2.0, 30.5);
        assertThat(s.exists()).isTrue();
        assertThat(s.contains(2.0)).isTrue();
        assertThat(s.contains(30.5)).isTrue();
        assertThat(s.contains(10)).isTrue();
        assertThat(s.contains(1.99)).isFalse();
        assertThat(s.contains(30.51)).isFalse();
    }

    @Test
    void noSpanContainsNothing() {
        assertThat(TimeSpan.NONE.exists()).isFalse();
        assertThat(TimeSpan.NONE.contains(0)).isFalse();
        assertThat(TimeSpan.NONE.contains(Double.NaN)).isFalse();
    }

    @Test
    void aSessionWithoutMarksHasNoCalibrationSpan() {
        assertThat(CalibrationSpan.findCalibrationSpan(
                        new org.netconsole.core.reassembly.SessionLines(null, java.util.List.of(), new long[0], null),
                        30,
                        null,
                        null,
                        null))
                .isEqualTo(TimeSpan.NONE);
    }
}
