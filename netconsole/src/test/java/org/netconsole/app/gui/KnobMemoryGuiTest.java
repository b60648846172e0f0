package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.util.Arrays;
import javax.swing.JButton;
import org.junit.jupiter.api.Test;
import org.netconsole.app.Demo;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.Settings;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;

/**
 * Nothing silent in the result (issue 15 section 1): knobs saved by an earlier run come back only for the
 * same capture (its header time and first lines), with a notice, an Undo and one click back to the computed
 * values; another day's session of the same NavMote and session number inherits nothing; a session that
 * grows (a partial capture, then the full one) never saves the computed values as the operator's.
 */
class KnobMemoryGuiTest extends WindowTest {

    @Test
    void knobsTurnedOnACaptureComeBackForThatCaptureOnlyWithANoticeAndOneClickBack() throws Exception {
        Settings settings = GuiTestSupport.freshSettings("memory");
        w = GuiTestSupport.open(dir, settings, true, null);
        GuiTestSupport.demoToTheEnd(w);
        Knobs computed = onEdt(() -> w.document().defaults());
        onEdt(() -> {
            w.document().editKnob(Knobs.Knob.K, 0.6012, false); // the operator's edit, as the spinner makes it
            return null;
        });
        dispose();
        // the console again, on the same capture: the operator's K, the computed offsets, and it says so
        w = GuiTestSupport.open(dir, settings, true, null);
        GuiTestSupport.demoToTheEnd(w);
        await("the knobs restored", () -> w.document().knobs().k() == 0.6012, 10);
        // the restored K prepares the session again (its turns' centripetal correction): computed offsets for it
        await(
                "the session prepared for the restored K",
                () -> onEdt(() -> w.analysis().speedK() == 0.6012 && w.sessionsSettled()),
                30);
        Knobs k = onEdt(() -> w.document().knobs());
        Knobs computedForK = onEdt(() -> w.document().defaults());
        assertThat(k).isEqualTo(computedForK.with(Knobs.Knob.K, 0.6012));
        assertThat(computedForK.k()).isEqualTo(computed.k());
        assertThat(computedForK.xOff()).isCloseTo(computed.xOff(), within(0.05));
        assertThat(computedForK.yOff()).isCloseTo(computed.yOff(), within(0.05));
        assertThat(onEdt(() -> w.knobs().restoredNotice()))
                .startsWith("Knobs restored from ")
                .contains("K 0.6012");
        assertThat(onEdt(() -> w.events().events()))
                .anySatisfy(e -> assertThat(e.text()).contains("knobs restored from"));
        assertThat(onEdt(() -> w.document().canUndo()))
                .as("the restore is an edit Undo takes back")
                .isTrue();
        // one click back to the computed values, itself undoable
        onEdt(() -> {
            ((JButton) MainWindowGuiTest.find(w, "useComputed")).doClick(0);
            return null;
        });
        await(
                "the typical K's preparation",
                () -> onEdt(() -> w.analysis().speedK() == computed.k() && w.sessionsSettled()),
                30);
        assertThat(onEdt(() -> w.document().knobs())).isEqualTo(computed);
        assertThat(onEdt(() -> w.knobs().restoredNotice())).isNull();
        onEdt(() -> {
            w.document().undo();
            return null;
        });
        assertThat(onEdt(() -> w.document().knobs().k())).isEqualTo(0.6012);
        await("the restored K's preparation", () -> onEdt(w::sessionsSettled), 30);
        // another capture of NavMote 0x8001 session 1 (another walk, another day): nothing inherited
        var key = onEdt(() -> w.analysis().key());
        byte[] other = FieldTest.run(ScenarioSpec.track(1), 2, LossProfile.FIELD, Dialect.TINYOS1)
                .relayCapture();
        GuiTestSupport.replayToTheEnd(w, other, "other-day.uart");
        assertThat(onEdt(() -> w.analysis().key())).isEqualTo(key); // the same NavMote and session number ...
        assertThat(onEdt(() -> w.document().knobs()))
                .isEqualTo(onEdt(() -> w.document().defaults())); // ... its own knobs
        assertThat(onEdt(() -> w.knobs().restoredNotice())).isNull();
    }

    @Test
    void aPartialCaptureThenTheFullOneGetsTheFullOnesComputedValues() throws Exception {
        Settings settings = GuiTestSupport.freshSettings("growing");
        byte[] full = FieldTest.run(ScenarioSpec.track(Demo.LAPS), Demo.SEED, LossProfile.FIELD, Dialect.TINYOS1)
                .relayCapture();
        byte[] partial = Arrays.copyOf(full, full.length * 2 / 5);
        w = GuiTestSupport.open(dir, settings, false, null);
        GuiTestSupport.replayToTheEnd(w, partial, "partial.uart");
        Knobs partialDefaults = onEdt(() -> w.document().defaults());
        var id = onEdt(() -> w.analysis().identity());
        // nobody turned a knob: nothing is saved for the capture
        assertThat(settings.savedKnobs(id)).isNull();
        dispose();
        w = GuiTestSupport.open(dir, settings, false, null);
        GuiTestSupport.replayToTheEnd(w, full, "full.uart");
        assertThat(onEdt(() -> w.analysis().identity())).as("the same walk").isEqualTo(id);
        Knobs fullDefaults = onEdt(() -> w.document().defaults());
        // the calibration walk complete moves the offsets: the full capture's are used, not the partial's
        assertThat(fullDefaults.xOff()).isNotEqualTo(partialDefaults.xOff());
        assertThat(onEdt(() -> w.document().knobs())).isEqualTo(fullDefaults);
        assertThat(onEdt(() -> w.knobs().restoredNotice())).isNull();
        assertThat(onEdt(() -> w.document().canUndo())).isFalse();
    }
}
