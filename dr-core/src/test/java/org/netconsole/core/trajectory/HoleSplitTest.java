package org.netconsole.core.trajectory;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** Issue 12 section 2: how a hole of lost lines is split between standing and walking, on made-up numbers. */
class HoleSplitTest {
    private static final double RS = 0.44; // noise extrema a tick in the middle of a stand (13/s)

    @Test
    void aStandsEdgesWriteTheirMeasuredDeficitFewerLines() {
        double none = 0;
        double thin = 6; // the session's received bout edges wrote 6 lines fewer than RS in their 45 ticks
        // a 90-tick stand before a walk's start, the stand begun 10 ticks before the hole (its settling partly seen)
        double plain = StandEdges.standLines(1, 90, 100, 300, 90, Double.NaN, RS, none);
        double edged = StandEdges.standLines(1, 90, 100, 300, 90, Double.NaN, RS, thin);
        assertThat(plain).isCloseTo(RS * 90, within(1e-9));
        // the start's whole window and the settling's 35 of 45 ticks inside the hole
        assertThat(edged).isCloseTo(RS * 90 - 6 - 6 * 35 / 45.0, within(1e-9));
        // a stand that began long before the hole: only the start's window thins it
        assertThat(StandEdges.standLines(1, 90, 100, 300, 0, Double.NaN, RS, thin))
                .isCloseTo(RS * 90 - 6, within(1e-9));
        // a stop inside a hole walked on both sides holds both edges; a short one a share of each
        assertThat(StandEdges.standLines(0, 45, 100, 300, Double.NaN, Double.NaN, RS, thin))
                .isCloseTo(RS * 45 - 6, within(1e-9));
        assertThat(StandEdges.standLines(0, 0, 100, 300, Double.NaN, Double.NaN, RS, thin))
                .isZero();
    }

    @Test
    void aHoleWalkedOnOneSideCountsAtThatSidesCadence() {
        // steps 1-4 a calibration circle's (22 ticks), then a gap at 5, then a walk (16 ticks)
        double[] delta = {0, 22, 22, 22, 22, 0, 16, 16, 16, 16};
        boolean[] clean = {false, true, true, true, true, false, true, true, true, true};
        assertThat(NeighbourMedians.localPeriod(delta, clean, 5, 10, 17, 1)).isEqualTo(16);
        assertThat(NeighbourMedians.localPeriod(delta, clean, 5, 10, 17, -1)).isEqualTo(22);
        assertThat(NeighbourMedians.localPeriod(delta, clean, 5, 10, 17, 0)).isEqualTo(19);
    }
}
