package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.app.model.PacketRecord;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.Settings;
import org.netconsole.core.msg.Message;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;

/**
 * The window's headings are {@code process --k}'s for the operator's K (docs/GUI.md "K and the headings"): a
 * turn's centripetal correction goes with the speed, so setting K prepares the session again with it, and undo
 * gives the typical K's headings back.
 */
class SpeedKGuiTest extends WindowTest {

    @Test
    void settingKPreparesTheHeadingsAsProcessWithThatKDoes() throws Exception {
        openOnACircle(GuiTestSupport.freshSettings("speedk"));
        assertThat(onEdt(() -> w.analysis().speedK())).isEqualTo(Weinberg.DEFAULT_K);
        double[] typical = onEdt(() -> shown().headingDeg().clone());

        onEdt(() -> {
            w.document().editKnob(Knobs.Knob.K, 0.62, false); // the operator's edit, as the spinner makes it
            return null;
        });
        awaitPreparedFor(0.62);
        Trajectory gui = onEdt(this::shown);
        List<Message> messages = onEdt(
                () -> w.snapshot().packets().stream().map(PacketRecord::message).toList());
        SessionAnalysis process = SessionAnalysis.prepare(
                messages, onEdt(() -> w.analysis().key()), DetectorSettings.DEFAULTS, 0.62, p -> {}, () -> false);
        Knobs knobs = onEdt(() -> w.document().knobs());
        assertThat(knobs.k()).isEqualTo(0.62);
        assertThat(gui.headingDeg())
                .as("the headings prepared with K 0.62, as process --k 0.62 gives them")
                .containsExactly(process.compute(knobs).headingDeg());
        assertThat(maxDifference(gui.headingDeg(), typical))
                .as("a 13 % faster walker's turns lean more: the headings moved")
                .isGreaterThan(0.05);

        onEdt(() -> {
            w.document().undo();
            return null;
        });
        awaitPreparedFor(Weinberg.DEFAULT_K);
        assertThat(onEdt(() -> shown().headingDeg())).containsExactly(typical);
    }

    @Test
    void anUndoneKSavesOnlyTheOperatorsKnobsOnceTheSessionIsPreparedAgain() throws Exception {
        Settings settings = GuiTestSupport.freshSettings("speedk-saved");
        openOnACircle(settings);
        double xOff = onEdt(() -> w.document().knobs().xOff()) + 0.5;
        onEdt(() -> {
            w.document().editKnob(Knobs.Knob.X_OFF, xOff, false); // the operator turns Xoff ...
            w.document().editKnob(Knobs.Knob.K, 0.62, false); // ... then K
            return null;
        });
        awaitPreparedFor(0.62);
        onEdt(() -> {
            // back to K 0.55 with the Yoff computed for it: while K 0.62's computed values are the defaults, that
            // Yoff looks turned; prepared again for 0.55 it is the computed one, and what is saved says so
            w.document().undo();
            return null;
        });
        awaitPreparedFor(Weinberg.DEFAULT_K);
        var saved = onEdt(() -> settings.savedKnobs(w.analysis().identity()));
        assertThat(saved).isNotNull();
        assertThat(saved.values()).containsOnlyKeys(Knobs.Knob.X_OFF).containsEntry(Knobs.Knob.X_OFF, xOff);
    }

    /** The window on a circle walked one way: every step turns, so the correction shows in every heading. */
    private void openOnACircle(Settings settings) throws Exception {
        byte[] capture = FieldTest.run(ScenarioSpec.circle(2.0, 3), 4, LossProfile.FIELD, Dialect.TINYOS1)
                .relayCapture();
        w = GuiTestSupport.open(dir, settings, false, null);
        GuiTestSupport.replayToTheEnd(w, capture, "circle.uart");
    }

    /** Waits until the session shown was prepared with {@code k} and nothing else is due. */
    private void awaitPreparedFor(double k) {
        await(
                "the session prepared for K " + k,
                () -> onEdt(() -> w.analysis().speedK() == k && w.sessionsSettled()),
                30);
    }

    private Trajectory shown() {
        return w.analysis().compute(w.document().knobs());
    }

    private static double maxDifference(double[] a, double[] b) {
        assertThat(a).hasSameSizeAs(b);
        double worst = 0;
        for (int i = 0; i < a.length; i++) {
            worst = Math.max(worst, Math.abs(a[i] - b[i]));
        }
        return worst;
    }
}
