package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.core.testing.SyntheticWalk.Gait;
import org.netconsole.core.testing.SyntheticWalk.Segment;

class ExtremumExtractorTest {
    private static SessionLines session(boolean raw) {
        List<Segment> segs = List.of(new Segment(2, 0, false), new Segment(30, 10, true), new Segment(2, 0, false));
        return DeadReckoning.reassemble(SyntheticWalk.generate(segs, 10, Gait.normal(), raw, 4, 0, 0, null)
                        .exfil(0x8001, 1))
                .get(0);
    }

    @Test
    void theColumnsHoldTheRecordsOfOnBoardAndRawExtrema() {
        for (boolean raw : new boolean[] {false, true}) {
            SessionLines sl = session(raw);
            List<Extremum> records = ExtremumExtractor.extract(sl);
            ExtremumColumns cols = ExtremumExtractor.extractColumns(sl);
            assertThat(records).hasSizeGreaterThan(100);
            assertThat(cols).as("raw %s", raw).isEqualTo(records);
        }
    }

    @Test
    void theDetectorFindsTheSameStepsInColumnsAsInRecords() {
        SessionLines sl = session(false);
        StepDetector d = new StepDetector(DetectorSettings.DEFAULTS);
        DetectedSteps a = d.detect(new java.util.ArrayList<>(ExtremumExtractor.extract(sl)), 30);
        DetectedSteps b = d.detect(ExtremumExtractor.extractColumns(sl), 30);
        assertThat(b.count()).isEqualTo(a.count()).isPositive();
        assertThat(b.maxima()).isEqualTo(a.maxima());
        assertThat(b.minima()).isEqualTo(a.minima());
        assertThat(b.orphans()).isEqualTo(a.orphans());
        assertThat(b.rejected()).isEqualTo(a.rejected());
    }
}
