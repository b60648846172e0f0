package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import javax.swing.JSpinner;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;

/** The knob panel's logic (no window is shown; Swing components work headless). */
class KnobPanelTest {
    @Test
    void loadingASessionShowsItsValuesAndRecordsNoEdit() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            KnobPanel p = new KnobPanel();
            List<Knobs> heard = new ArrayList<>();
            p.setListener((k, adjusting) -> heard.add(k));
            Knobs d = new Knobs(40, 20, 0.55, -1.5, 0.5, 0, 0);
            p.load(d, d);
            assertThat(p.knobs()).isEqualTo(d);
            assertThat(p.history().canUndo()).isFalse();
            assertThat(heard).isEmpty();
            JSpinner e = spinner(p, "spinner.START_E");
            assertThat(((Number) e.getValue()).doubleValue()).isEqualTo(40.0);
            e.setValue(42.5); // the operator types a value
            assertThat(p.knobs().startEast()).isEqualTo(42.5);
            assertThat(heard).hasSize(1);
            p.editStart(45, 25, true); // dragging the start marker
            p.editStart(46, 26, false);
            assertThat(p.knobs().startNorth()).isEqualTo(26);
            p.history().undo();
            assertThat(p.history().current().startEast()).isEqualTo(42.5); // the drag was one step
        });
    }

    @Test
    void aGrowingSessionKeepsTheOperatorsKnobsAndTheirUndo() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            KnobPanel p = new KnobPanel();
            Knobs d = new Knobs(40, 20, 0.55, -1.5, 0.5, 0, 0);
            p.load(d, d);
            spinner(p, "spinner.START_E").setValue(42.5);
            Knobs edited = p.knobs();
            // more lines arrived: the computed defaults move, the operator's edit and its undo stay
            Knobs grown = new Knobs(40, 20, 0.55, -1.2, 0.7, 0, 0);
            p.regrow(grown);
            assertThat(p.defaults()).isEqualTo(grown);
            assertThat(p.knobs()).isEqualTo(edited);
            assertThat(p.history().canUndo()).isTrue();
            p.history().undo();
            assertThat(p.knobs()).isEqualTo(d);
            // a new session starts a new history
            p.load(grown, grown);
            assertThat(p.history().canUndo()).isFalse();
        });
    }

    private static JSpinner spinner(KnobPanel p, String name) {
        for (java.awt.Component c : p.getComponents()) {
            if (c instanceof JSpinner s && name.equals(s.getName())) {
                return s;
            }
        }
        throw new AssertionError(name);
    }
}
