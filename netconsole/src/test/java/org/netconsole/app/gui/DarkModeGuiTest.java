package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.awt.Component;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JSplitPane;
import org.junit.jupiter.api.Test;
import org.netconsole.link.replay.CaptureTimeline;
import org.netconsole.link.replay.ReplaySource;
import org.netconsole.toolkit.EdtWatchdog;

/**
 * View > Dark mode while the window runs: every split keeps its place (the Network view's details pane
 * and node table stayed, the knob panel stays hidden off its tabs), and the menu item carries the check
 * mark of the theme shown.
 */
class DarkModeGuiTest extends WindowTest {

    /**
     * Switches the theme as View > Dark mode does. Every component's UI is rebuilt on the EDT (FlatLaf), like
     * building the window, so the watchdog does not time it.
     */
    static void switchTheme(MainWindow w, boolean dark) throws Exception {
        EdtWatchdog.exempt("switching the theme rebuilds every component's UI, as building the window does", () -> {
            w.setDarkMode(dark);
            w.validate();
            return null;
        });
        onEdt(() -> {
            w.validate();
            return null;
        });
    }

    @Test
    void switchingToDarkAndBackKeepsEverySplitAndChecksTheMenuItem() throws Exception {
        w = GuiTestSupport.open(dir, "darkswitch", false, false);
        byte[] capture = FieldCapture.build(12, 40, 55);
        onEdt(() -> {
            w.replay(new CaptureTimeline("field.uart", capture, 57600, 1_700_000_000_000_000L), "file:field.uart");
            return null;
        });
        await("the replay", () -> w.controller().sourceInfo().replay() != null, 10);
        onEdt(() -> {
            w.controller().sourceInfo().replay().setSpeed(ReplaySource.FULL_SPEED);
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Network"));
            return null;
        });
        await("all nodes", () -> w.snapshot().network().nodes().size() == 13, 10);
        int[] before = layout();
        JCheckBoxMenuItem item =
                onEdt(() -> (JCheckBoxMenuItem) ((JMenu) w.getJMenuBar().getMenu(2)).getItem(0));
        assertThat(onEdt(item::isSelected)).isFalse();
        switchTheme(w, true);
        assertThat(onEdt(() -> w.palette().dark())).isTrue();
        assertThat(onEdt(item::isSelected)).as("Dark mode checked").isTrue();
        assertThat(layout()).as("splits after the switch to dark").containsExactly(before);
        switchTheme(w, false);
        assertThat(onEdt(item::isSelected)).isFalse();
        assertThat(layout()).as("splits after the switch back").containsExactly(before);
        // switched while another tab is shown: the Network view is laid out again when it comes back
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
            return null;
        });
        switchTheme(w, true);
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Network"));
            w.validate();
            return null;
        });
        assertThat(layout()).as("splits after a switch on another tab").containsExactly(before);
    }

    /** The Network view's canvas, details pane and table sizes, and the knob column's divider and visibility. */
    private int[] layout() throws Exception {
        onEdt(() -> {
            w.validate();
            return null;
        });
        return onEdt(() -> {
            w.validate();
            JSplitPane h = (JSplitPane) MainWindowGuiTest.find(w, "networkSplit");
            JSplitPane v = (JSplitPane) MainWindowGuiTest.find(w, "networkTableSplit");
            Component details = h.getRightComponent();
            Component table = v.getBottomComponent();
            JSplitPane right = (JSplitPane) w.tabs().getParent();
            return new int[] {
                h.getLeftComponent().getWidth(),
                details.getWidth(),
                details.isShowing() ? 1 : 0,
                v.getTopComponent().getHeight(),
                table.getHeight(),
                right.getDividerSize(),
                right.getRightComponent().isVisible() ? 1 : 0
            };
        });
    }
}
