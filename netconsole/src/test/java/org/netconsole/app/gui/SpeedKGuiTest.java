package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import org.junit.jupiter.api.Test;
import org.netconsole.app.session.Knobs;
import org.netconsole.core.step.Weinberg;

/**
 * The K knob also sizes the turns' centripetal correction, as {@code process --k} does: a K the operator sets
 * (not while the slider is dragged) prepares the session again in the background, and the calibration
 * circle's computed offsets follow; undone, the typical K's analysis comes back.
 */
class SpeedKGuiTest extends WindowTest {

    @Test
    void aNewKPreparesTheSessionAgainWithItsSpeed() throws Exception {
        w = GuiTestSupport.open(dir, "speedk", false, true);
        GuiTestSupport.demoToTheEnd(w);
        assertThat(onEdt(() -> w.analysis().speedK())).isEqualTo(Weinberg.DEFAULT_K);
        Knobs typical = onEdt(() -> w.analysis().defaults());
        onEdt(() -> {
            w.document().editKnob(Knobs.Knob.K, 0.45, true); // dragging: lengths only
            return null;
        });
        assertThat(onEdt(() -> w.analysis().speedK())).isEqualTo(Weinberg.DEFAULT_K);
        onEdt(() -> {
            w.document().editKnob(Knobs.Knob.K, 0.45, false);
            return null;
        });
        await("prepared with K 0.45", () -> w.analysis().speedK() == 0.45, 30);
        Knobs slow = onEdt(() -> w.analysis().defaults());
        assertThat(Math.hypot(slow.xOff() - typical.xOff(), slow.yOff() - typical.yOff()))
                .isGreaterThan(0.01);
        assertThat(onEdt(() -> w.document().knobs().k())).isEqualTo(0.45);
        onEdt(() -> {
            w.document().undo();
            return null;
        });
        await("prepared with the typical K again", () -> w.analysis().speedK() == Weinberg.DEFAULT_K, 30);
        assertThat(onEdt(() -> w.analysis().defaults())).isEqualTo(typical);
    }
}
