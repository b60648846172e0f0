package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.Rectangle;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Test;

/**
 * The window on the screens people have (issue 15 section 2): it fits the screen it opens on, every view
 * is usable, the toolbar keeps the seek bar and the replay position on screen, and an error is visible in
 * the status bar. Runs on the 1600 x 1000 display of the suite and, in the second surefire run, on a
 * 1366 x 768 Xvfb screen of its own; at the laptop sizes it also fits the window into 1280 x 720,
 * 1366 x 768 and 1440 x 900.
 */
class ScreenFitGuiTest extends WindowTest {
    /** The laptop screens of the issue; each is tried when the display is at least that large. */
    static final Dimension[] LAPTOPS = {new Dimension(1280, 720), new Dimension(1366, 768), new Dimension(1440, 900)};

    @Test
    void theWindowSizesItselfToTheScreenAndEveryViewIsUsableThere() throws Exception {
        w = GuiTestSupport.open(dir, "fit", false, true);
        GuiTestSupport.demoToTheEnd(w);
        Rectangle screen = GuiTestSupport.screen();
        Rectangle b = onEdt(w::getBounds);
        assertThat(screen.contains(b))
                .as("window %s inside the screen %s", b, screen)
                .isTrue();
        if (screen.width < WindowLayout.FILL_BELOW.width || screen.height < WindowLayout.FILL_BELOW.height) {
            assertThat(b.getSize()).as("a laptop screen is filled").isEqualTo(screen.getSize());
        }
        everyViewUsable("own size " + b.width + "x" + b.height);
    }

    @Test
    void atLaptopSizesTheToolbarWrapsAndEveryViewStaysUsable() throws Exception {
        w = GuiTestSupport.open(dir, "laptops", false, true);
        GuiTestSupport.demoToTheEnd(w);
        Rectangle screen = GuiTestSupport.screen();
        int tried = 0;
        for (Dimension d : LAPTOPS) {
            if (d.width > screen.width || d.height > screen.height) {
                continue;
            }
            tried++;
            onEdt(() -> {
                w.setBounds(screen.x, screen.y, d.width, d.height);
                w.validate();
                return null;
            });
            await(
                    "the layout at " + d.width + "x" + d.height,
                    () -> {
                        w.validate();
                        return toolbarFits();
                    },
                    5);
            everyViewUsable(d.width + "x" + d.height);
        }
        assertThat(tried).isPositive();
    }

    @Test
    void aConnectThatFailsShowsItsErrorLeavesConnectAndNoFolder() throws Exception {
        Path rec = dir.resolve("recordings");
        w = GuiTestSupport.open(rec, "failed", false, false);
        onEdt(() -> {
            javax.swing.JComboBox<?> source = (javax.swing.JComboBox<?>) MainWindowGuiTest.find(w, "source");
            source.getEditor().setItem("serial@/dev/netconsole-no-such-port");
            w.connectToSource();
            return null;
        });
        await("the error", () -> w.status().message().startsWith("cannot connect"), 15);
        onEdt(() -> {
            JComponent message = w.status().messageLabel();
            assertVisibleInWindow(message, "the status message");
            // the whole line fits, or what is cut off is in the tooltip
            String text = message.getToolTipText();
            assertThat(text).contains("/dev/netconsole-no-such-port");
            assertThat(message.getWidth())
                    .isGreaterThanOrEqualTo(Math.min(StatusBar.MIN_MESSAGE_PX, message.getPreferredSize().width));
            assertThat(w.status().level()).isEqualTo(EventLog.Level.ERROR);
            assertThat(((javax.swing.AbstractButton) MainWindowGuiTest.find(w, "connect")).getText())
                    .isEqualTo("Connect");
            assertThat(MainWindowGuiTest.find(w, "share").isEnabled()).isFalse();
            assertThat(w.events().events()).anySatisfy(e -> {
                assertThat(e.level()).isEqualTo(EventLog.Level.ERROR);
                assertThat(e.text()).contains("cannot connect").contains("/dev/netconsole-no-such-port");
            });
            return null;
        });
        // no recording folder is made for a connection that never opened
        assertThat(!Files.exists(rec) || Files.list(rec).findAny().isEmpty()).isTrue();
    }

    /** The seek bar, the position and every toolbar group inside the toolbar and the window. */
    private boolean toolbarFits() {
        JComponent bar = (JComponent) MainWindowGuiTest.find(w, "toolbar");
        Rectangle inWindow = SwingUtilities.convertRectangle(bar, new Rectangle(bar.getSize()), w.getRootPane());
        if (inWindow.getMaxX() > w.getRootPane().getWidth()) {
            return false;
        }
        for (Component group : bar.getComponents()) {
            if (group.getX() + group.getWidth() > bar.getWidth()
                    || group.getY() + group.getHeight() > bar.getHeight()) {
                return false;
            }
        }
        return fullyShown(MainWindowGuiTest.find(w, "seek")) && fullyShown(MainWindowGuiTest.find(w, "position"));
    }

    private boolean fullyShown(Component c) {
        if (c == null || !c.isShowing()) {
            return false;
        }
        Rectangle r = SwingUtilities.convertRectangle(c.getParent(), c.getBounds(), w.getRootPane());
        return new Rectangle(w.getRootPane().getSize()).contains(r);
    }

    private void assertVisibleInWindow(Component c, String what) {
        assertThat(c.isShowing()).as(what + " showing").isTrue();
        Rectangle r = SwingUtilities.convertRectangle(c.getParent(), c.getBounds(), w.getRootPane());
        assertThat(new Rectangle(w.getRootPane().getSize()).contains(r))
                .as("%s %s inside the window %s", what, r, w.getRootPane().getSize())
                .isTrue();
        assertThat(r.width).as(what + " width").isGreaterThan(20);
        assertThat(r.height).as(what + " height").isGreaterThan(8);
    }

    /**
     * On every tab: the toolbar's seek bar and position, the status message, and the tab's own working
     * parts are on screen with room to use them.
     */
    private void everyViewUsable(String at) throws Exception {
        String[][] parts = {
            {"Network", "networkCanvas", "nodeTable", "nodeDetails"},
            {"Packets", "packetTable", "packetNode", "packetCounters"},
            {"Data", "sessionTable", "sessionDetails", "reconstruct", "openCompareReport"},
            {"Trajectory", "trajectoryCanvas", "export", "slider.K", "spinner.K"},
            {"Plots", "timePlots", "fieldPlot", "fieldNote", "plotsWhole", "slider.K"}
        };
        List<String> problems = new ArrayList<>();
        for (String[] p : parts) {
            onEdt(() -> {
                w.tabs().setSelectedIndex(w.tabs().indexOfTab(p[0]));
                w.validate();
                return null;
            });
            List<String> names = new ArrayList<>(List.of(p).subList(1, p.length));
            names.addAll(List.of("seek", "position", "connect", "status.message"));
            // usable once the tab's layout has settled (a wrapped row asks for its height after a first layout)
            java.util.concurrent.Callable<List<String>> check = () -> onEdt(() -> {
                w.validate();
                return unusable(at + " " + p[0], names);
            });
            List<String> found;
            try {
                found = org.awaitility.Awaitility.await(at + " " + p[0] + " usable")
                        .atMost(Duration.ofSeconds(5))
                        .pollInterval(Duration.ofMillis(50))
                        .until(check, List::isEmpty);
            } catch (org.awaitility.core.ConditionTimeoutException e) {
                found = check.call();
            }
            if (!found.isEmpty()) { // what it looked like, for the report
                problems.addAll(found);
                GuiTestSupport.png(
                        w.getRootPane(),
                        Path.of(
                                "target",
                                "screenshots",
                                "fit-problem-" + at.replace(' ', '-') + "-" + p[0].toLowerCase() + ".png"));
            }
        }
        assertThat(problems).isEmpty();
        // the main views get real room, not a sliver
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
            w.validate();
            return null;
        });
        Rectangle canvas = onEdt(() -> visibleBounds(w.trajectoryView().canvas()));
        assertThat(canvas.height).as(at + " trajectory canvas height").isGreaterThan(300);
        assertThat(canvas.width).as(at + " trajectory canvas width").isGreaterThan(500);
        // the summary above the map is whole in some wording, not cut with an ellipsis (the full one in its tooltip)
        onEdt(() -> {
            javax.swing.JLabel info = (javax.swing.JLabel) MainWindowGuiTest.find(w, "trajectoryInfo");
            var insets = info.getInsets();
            assertThat(info.getFontMetrics(info.getFont()).stringWidth(info.getText()))
                    .as("%s trajectory summary '%s' in its %d px", at, info.getText(), info.getWidth())
                    .isLessThanOrEqualTo(info.getWidth() - insets.left - insets.right);
            assertThat(info.getToolTipText()).contains(" steps, ").contains(" interpolated");
            return null;
        });
    }

    /** The named parts that are not shown with room to use them. EDT only. */
    private List<String> unusable(String where, List<String> names) {
        List<String> out = new ArrayList<>();
        for (String n : names) {
            Component c = MainWindowGuiTest.find(w, n);
            if (c == null || !c.isShowing()) {
                out.add(where + ": " + n + " not shown");
                continue;
            }
            Rectangle r = visibleBounds(c);
            if (r.width < Math.min(40, c.getPreferredSize().width)
                    || r.height < Math.min(16, c.getPreferredSize().height)) {
                out.add(where + ": " + n + " only " + r.width + "x" + r.height + " visible");
            }
        }
        return out;
    }

    /** The part of {@code c} that is inside its scroll pane's view and the window, in window coordinates. */
    private Rectangle visibleBounds(Component c) {
        Rectangle r = ((JComponent) c).getVisibleRect();
        Rectangle inWindow = SwingUtilities.convertRectangle(c, r, w.getRootPane());
        return inWindow.intersection(new Rectangle(w.getRootPane().getSize()));
    }
}
