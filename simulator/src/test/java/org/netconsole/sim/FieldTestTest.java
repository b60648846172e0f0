package org.netconsole.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.output.TruthJson;

class FieldTestTest {

    @Test
    void sameSeedGivesIdenticalBytes() {
        ScenarioSpec spec = ScenarioSpec.straight(75);
        SimulationResult a = FieldTest.run(spec, 42, LossProfile.FIELD, Dialect.TINYOS1);
        SimulationResult b = FieldTest.run(spec, 42, LossProfile.FIELD, Dialect.TINYOS1);
        assertThat(a.relayCapture()).isEqualTo(b.relayCapture());
        assertThat(a.listenerCapture()).isEqualTo(b.listenerCapture());
        assertThat(TruthJson.toBytes(a.truth())).isEqualTo(TruthJson.toBytes(b.truth()));
        SimulationResult c = FieldTest.run(spec, 43, LossProfile.FIELD, Dialect.TINYOS1);
        assertThat(c.relayCapture()).isNotEqualTo(a.relayCapture());
    }

    @Test
    void cleanTrackLosesNothing() {
        SimulationResult r = FieldTest.run(ScenarioSpec.track(1), 7, LossProfile.CLEAN, Dialect.TINYOS2);
        GroundTruth t = r.truth();
        assertThat(t.summary().linesMissing()).isZero();
        assertThat(t.summary().duplicateCopies()).isZero();
        CaptureDecoding d = CaptureDecoding.of(r.relayCapture());
        assertThat(d.counters().badFrames()).isZero();
        assertThat(d.counters().noiseBytes()).isZero();
        assertThat(d.of(Message.Exfil.class)).hasSize(t.lines().size());
    }

    @Test
    void relayCaptureAgreesWithTruth() {
        for (LossProfile p : new LossProfile[] {LossProfile.FIELD, LossProfile.HARSH}) {
            SimulationResult r = FieldTest.run(ScenarioSpec.track(1), 11, p, Dialect.TINYOS1);
            GroundTruth t = r.truth();
            CaptureDecoding d = CaptureDecoding.of(r.relayCapture());
            Map<Integer, Integer> copies = new HashMap<>();
            for (Message.Exfil x : d.of(Message.Exfil.class)) {
                copies.merge(x.lineSeq(), 1, Integer::sum);
            }
            for (GroundTruth.LineTruth l : t.lines()) {
                assertThat(copies.getOrDefault(l.lineSeq(), 0))
                        .as("line %d", l.index())
                        .isEqualTo(l.copiesAtRelay());
            }
        }
    }

    @Test
    void timelineTellsWhenTheBytesLeftTheUart() {
        SimulationResult r = FieldTest.run(ScenarioSpec.straight(30), 3, LossProfile.FIELD, Dialect.TINYOS1);
        var tl = r.relayTimeline();
        double[] times = tl.timesS();
        int[] offsets = tl.offsets();
        for (int i = 1; i < times.length; i++) {
            assertThat(times[i]).isGreaterThanOrEqualTo(times[i - 1]);
            assertThat(offsets[i]).isGreaterThan(offsets[i - 1]);
        }
        assertThat(tl.totalBytes()).isEqualTo(r.relayCapture().length);
        assertThat(tl.bytesBy(times[times.length - 1])).isEqualTo(r.relayCapture().length);
        double mid = times[times.length / 2];
        int cut = tl.bytesBy(mid);
        long before = java.util.Arrays.stream(times).filter(t -> t <= mid).count();
        // the prefix holds the frames sent by then (a corrupted one among them decodes to nothing)
        long decoded = CaptureDecoding.of(java.util.Arrays.copyOf(r.relayCapture(), cut))
                .counters()
                .packets();
        assertThat(decoded).isBetween(before - 10, before);
        assertThat(r.listenerTimeline().totalBytes()).isEqualTo(r.listenerCapture().length);
    }
}
