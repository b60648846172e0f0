package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.netconsole.app.model.LiveModel;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.PacketRecord;
import org.netconsole.app.replay.Timeline;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;

/** The Trajectory/Plots presenter on the demo field test, without a display. */
class SessionAnalysisTest {
    static ModelSnapshot demo;
    static List<Message> messages;

    @BeforeAll
    static void feedTheDemo() {
        Timeline t = Demo.timeline(0);
        LiveModel m = new LiveModel();
        byte[] buf = new byte[t.maxChunk()];
        for (int i = 0; i < t.size(); i++) {
            m.onBytes(buf, 0, t.chunk(i, buf), t.timeMicros(i));
        }
        demo = m.snapshot();
        messages = new ArrayList<>();
        for (PacketRecord r : demo.packets()) {
            messages.add(r.message());
        }
    }

    @Test
    void defaultsComeFromTheHeaderAndTheDistanceScalesWithK() {
        SessionKey key = demo.sessions().get(0).key();
        List<Integer> progress = new ArrayList<>();
        SessionAnalysis a = SessionAnalysis.prepare(messages, key, DetectorSettings.DEFAULTS, progress::add, () -> false);
        var header = demo.session(key).header();
        assertThat(a.defaults().startEast()).isEqualTo(header.startXDm() / 10.0);
        assertThat(a.defaults().startNorth()).isEqualTo(header.startYDm() / 10.0);
        assertThat(a.prepared().lines().size()).isEqualTo(demo.session(key).received());
        assertThat(progress).endsWith(100).isSorted();
        Trajectory t = a.compute(a.defaults());
        double d = t.distanceM();
        assertThat(t.count()).isPositive();
        assertThat(a.compute(a.defaults().with(Knobs.Knob.K, 0.66)).distanceM() / d)
                .isCloseTo(0.66 / 0.55, org.assertj.core.data.Offset.offset(1e-9));
        // the start knob moves the whole walk
        Trajectory moved = a.compute(a.defaults().with(Knobs.Knob.START_E, a.defaults().startEast() + 5));
        assertThat(moved.east()[moved.count() - 1] - a.compute(a.defaults()).east()[moved.count() - 1])
                .isCloseTo(5, org.assertj.core.data.Offset.offset(1e-9));
        // the offsets knobs keep the walk's scale factors
        var cal = a.calibration(a.defaults().with(Knobs.Knob.X_OFF, 1.5));
        assertThat(cal.xsf()).isEqualTo(a.autoCalibration().xsf());
        assertThat(cal.xoff()).isEqualTo(1.5);
        long accepted = a.candidates().stream().filter(a::isAccepted).count();
        assertThat(accepted).isEqualTo(2L * a.prepared().steps().count());
        assertThat(a.candidates().size()).isGreaterThan((int) accepted);
    }

    @Test
    void cancellingReturnsNothingAndAnUnknownSessionIsOneClearError() {
        SessionKey key = demo.sessions().get(0).key();
        assertThat(SessionAnalysis.prepare(messages, key, DetectorSettings.DEFAULTS, p -> { }, () -> true)).isNull();
        assertThatThrownBy(() -> SessionAnalysis.prepare(messages, new SessionKey(0x8002, 9), DetectorSettings.DEFAULTS,
                p -> { }, () -> false)).hasMessageContaining("no lines of session 8002-9");
    }
}
