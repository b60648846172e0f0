package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import javax.swing.JButton;
import javax.swing.JSpinner;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.toolkit.EdtWatchdog;

/** The knob panel as a view of the session document (no window is shown; Swing components work headless). */
@ExtendWith(EdtWatchdog.class)
class KnobPanelTest {
    private static KnobPanel panel(SessionDocument doc) {
        return new KnobPanel(doc, UiAction.of("Undo", doc::undo), UiAction.of("Redo", doc::redo));
    }

    @Test
    void openingASessionShowsItsValuesAndEditsGoToTheDocument() throws Exception {
        SessionDocument doc = new SessionDocument();
        KnobPanel p = EdtWatchdog.exempt("building the panel", () -> panel(doc));
        SwingUtilities.invokeAndWait(() -> {
            List<SessionDocument.Change> heard = new ArrayList<>();
            Knobs d = new Knobs(40, 20, 0.55, -1.5, 0.5, 0, 0);
            doc.open(d, d);
            doc.addListener((x, c) -> heard.add(c));
            assertThat(doc.canUndo()).isFalse();
            JSpinner e = component(p, JSpinner.class, "spinner.START_E");
            assertThat(((Number) e.getValue()).doubleValue()).isEqualTo(40.0);
            e.setValue(42.5); // the operator types a value
            assertThat(doc.knobs().startEast()).isEqualTo(42.5);
            assertThat(heard).hasSize(1);
            doc.editStart(45, 25, true); // dragging the start marker
            doc.editStart(46, 26, false);
            assertThat(((Number) component(p, JSpinner.class, "spinner.START_N").getValue()).doubleValue())
                    .isEqualTo(26.0); // the panel shows what the document holds
            doc.undo();
            assertThat(doc.knobs().startEast()).isEqualTo(42.5); // the drag was one step
            assertThat(((Number) e.getValue()).doubleValue()).isEqualTo(42.5);
            // the reset button sets the computed default, undoably
            component(p, JButton.class, "reset.START_E").doClick(0); // doClick() sleeps 68 ms on the EDT
            assertThat(doc.knobs().startEast()).isEqualTo(40.0);
            component(p, JButton.class, "undo").doClick(0); // doClick() sleeps 68 ms on the EDT
            assertThat(doc.knobs().startEast()).isEqualTo(42.5);
        });
    }

    @Test
    void aGrowingSessionKeepsTheOperatorsKnobsAndTheirUndo() throws Exception {
        SessionDocument doc = new SessionDocument();
        KnobPanel p = EdtWatchdog.exempt("building the panel", () -> panel(doc));
        SwingUtilities.invokeAndWait(() -> {
            Knobs d = new Knobs(40, 20, 0.55, -1.5, 0.5, 0, 0);
            doc.open(d, d);
            component(p, JSpinner.class, "spinner.START_E").setValue(42.5);
            Knobs edited = doc.knobs();
            // more lines arrived: the computed defaults move, the operator's edit and its undo stay
            Knobs grown = new Knobs(40, 20, 0.55, -1.2, 0.7, 0, 0);
            doc.regrow(grown);
            assertThat(doc.defaults()).isEqualTo(grown);
            assertThat(doc.knobs()).isEqualTo(edited);
            assertThat(doc.canUndo()).isTrue();
            doc.undo();
            assertThat(doc.knobs()).isEqualTo(d);
            // a new session starts a new history
            doc.open(grown, grown);
            assertThat(doc.canUndo()).isFalse();
        });
    }

    @Test
    void spinnersShowThePrecisionThatMattersAndKeysAndTheWheelStepFinely() throws Exception {
        SessionDocument doc = new SessionDocument();
        KnobPanel p = EdtWatchdog.exempt("building the panel", () -> panel(doc));
        SwingUtilities.invokeAndWait(() -> {
            Knobs d = new Knobs(40, 20, 0.55, 0.81, 1.58, 0, 0);
            doc.open(d, d);
            // 0.809 and 0.8075 end 0.07 m apart on a 1.2 km walk: they must not both read "0.8"
            doc.editKnob(Knobs.Knob.K, 0.8075, false);
            String a = p.shown(Knobs.Knob.K);
            doc.editKnob(Knobs.Knob.K, 0.809, false);
            assertThat(p.shown(Knobs.Knob.K)).isNotEqualTo(a).endsWith("8090");
            assertThat(a).endsWith("8075");
            assertThat(p.shown(Knobs.Knob.X_OFF)).endsWith("81"); // 0.81 uT, not 0.8
            doc.editKnob(Knobs.Knob.K, 0.55, false);
            int history = doc.undoDepth();
            // the arrow keys on the K spinner: 0.001 a press, Shift ten times that
            javax.swing.JFormattedTextField kField =
                    ((JSpinner.DefaultEditor) p.spinner(Knobs.Knob.K).getEditor()).getTextField();
            press(kField, java.awt.event.KeyEvent.VK_UP, 0);
            assertThat(doc.knobs().k()).isEqualTo(0.551);
            press(kField, java.awt.event.KeyEvent.VK_UP, java.awt.event.InputEvent.SHIFT_DOWN_MASK);
            assertThat(doc.knobs().k()).isEqualTo(0.561);
            // the wheel on the slider: one notch down is one step down
            javax.swing.JSlider kSlider = p.slider(Knobs.Knob.K);
            kSlider.dispatchEvent(new java.awt.event.MouseWheelEvent(
                    kSlider,
                    java.awt.event.MouseEvent.MOUSE_WHEEL,
                    0,
                    0,
                    5,
                    5,
                    0,
                    false,
                    java.awt.event.MouseWheelEvent.WHEEL_UNIT_SCROLL,
                    3,
                    1));
            assertThat(doc.knobs().k()).isEqualTo(0.560);
            // a burst of steps is one undo step
            p.endNudge();
            assertThat(doc.undoDepth()).isEqualTo(history + 1);
            doc.undo();
            assertThat(doc.knobs().k()).isEqualTo(0.55);
            // positions 0.1 m, angles 0.1 deg a step; Page Up ten steps; on the slider Right is up too
            press(p.slider(Knobs.Knob.START_E), java.awt.event.KeyEvent.VK_RIGHT, 0);
            assertThat(doc.knobs().startEast()).isEqualTo(40.1);
            press(p.slider(Knobs.Knob.ROTATION), java.awt.event.KeyEvent.VK_PAGE_UP, 0);
            assertThat(doc.knobs().rotationDeg()).isEqualTo(1.0);
            press(p.slider(Knobs.Knob.ROTATION), java.awt.event.KeyEvent.VK_LEFT, 0);
            assertThat(doc.knobs().rotationDeg()).isEqualTo(0.9);
            p.endNudge();
            // a K a fit gave, beyond the slider's usual span, is kept exactly, not clamped to the slider
            doc.editKnobs("fit", doc.knobs().with(Knobs.Knob.K, 1.1634), false);
            assertThat(doc.knobs().k()).isEqualTo(1.1634);
            assertThat(p.shown(Knobs.Knob.K)).endsWith("1634");
            assertThat(p.slider(Knobs.Knob.K).getValue())
                    .isEqualTo(p.slider(Knobs.Knob.K).getMaximum());
        });
    }

    @Test
    void theRestoredNoticeAndTheWarningBadgeShowWhatTheyAreGiven() throws Exception {
        SessionDocument doc = new SessionDocument();
        KnobPanel p = EdtWatchdog.exempt("building the panel", () -> panel(doc));
        SwingUtilities.invokeAndWait(() -> {
            assertThat(p.restoredNotice()).isNull();
            assertThat(p.warningText()).isEmpty();
            boolean[] used = {false};
            p.setRestored("Knobs restored from 13 Dec 2026 14:05: K 0.5438", "tip", () -> used[0] = true);
            assertThat(p.restoredNotice()).startsWith("Knobs restored from 13 Dec 2026 14:05");
            component(p, JButton.class, "useComputed").doClick(0);
            assertThat(used[0]).isTrue();
            p.setWarnings(java.util.List.of("K 0.85 is outside the usual 0.3-0.8"));
            assertThat(p.warningText()).contains("K 0.85 is outside the usual 0.3-0.8");
            p.setWarnings(java.util.List.of());
            assertThat(p.warningText()).isEmpty();
        });
    }

    /** A key press as the focused component's bindings take it (a headless test has no focus owner to send it to). */
    private static void press(javax.swing.JComponent c, int key, int modifiers) {
        javax.swing.KeyStroke ks = javax.swing.KeyStroke.getKeyStroke(key, modifiers);
        Object name = c.getInputMap(javax.swing.JComponent.WHEN_FOCUSED).get(ks);
        assertThat(name).as("a binding for " + ks).isNotNull();
        c.getActionMap().get(name).actionPerformed(new java.awt.event.ActionEvent(c, 0, String.valueOf(name)));
    }

    private static <T> T component(java.awt.Container c, Class<T> type, String name) {
        for (java.awt.Component k : c.getComponents()) {
            if (type.isInstance(k) && name.equals(k.getName())) {
                return type.cast(k);
            }
            if (k instanceof java.awt.Container cc) {
                try {
                    return component(cc, type, name);
                } catch (AssertionError e) {
                    // not in there
                }
            }
        }
        throw new AssertionError(name);
    }
}
