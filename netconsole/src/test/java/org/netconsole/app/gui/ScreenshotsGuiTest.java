package org.netconsole.app.gui;

import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.awt.Dimension;
import java.nio.file.Path;
import javax.swing.JComponent;
import javax.swing.JMenu;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.toolkit.EdtWatchdog;

/**
 * Writes a PNG of every tab on the demo field test, light and dark, at 1600 x 1000 and at 1366 x 768
 * (a laptop), to target/screenshots/ (look at them): {@code network-light.png} is 1600 x 1000,
 * {@code network-light-1366x768.png} the laptop. Also the loop closed, the View menu, the event log and
 * the compare report. Run with {@code -DargLine=-Dsun.java2d.uiScale=2} for the HiDPI pictures
 * ({@code *@2x.png}).
 */
@org.junit.jupiter.api.extension.ExtendWith(EdtWatchdog.class)
class ScreenshotsGuiTest {
    static final Dimension LARGE = new Dimension(1600, 1000);
    static final Dimension LAPTOP = new Dimension(1366, 768);

    @TempDir
    Path dir;

    @Test
    void everyViewLightAndDarkAtBothSizes() throws Exception {
        GuiTestSupport.assumeDisplay();
        java.awt.Rectangle screen = GuiTestSupport.screen();
        org.junit.jupiter.api.Assumptions.assumeTrue(
                screen.width >= LARGE.width && screen.height >= LARGE.height,
                "the screenshots need a 1600 x 1000 screen");
        for (boolean dark : new boolean[] {false, true}) {
            MainWindow w = GuiTestSupport.open(dir, "shots", dark, true, LARGE);
            try {
                GuiTestSupport.demoToTheEnd(w);
                String theme = dark ? "-dark" : "-light";
                for (Dimension size : new Dimension[] {LARGE, LAPTOP}) {
                    String suffix = theme + (size == LARGE ? "" : "-" + size.width + "x" + size.height);
                    onEdt(() -> {
                        w.setSize(size);
                        w.validate();
                        w.setLoopClosed(false);
                        return null;
                    });
                    int n = onEdt(() -> w.tabs().getTabCount());
                    for (int i = 0; i < n; i++) {
                        int tab = i;
                        String name = onEdt(() -> {
                            w.tabs().setSelectedIndex(tab);
                            return w.tabs().getTitleAt(tab).toLowerCase();
                        });
                        GuiTestSupport.awaitSettled(w, "the " + name + " tab");
                        shot(w.getRootPane(), name + suffix);
                    }
                    // the Trajectory view with the loop closed (issue 7): the closed walk, the misclosure removed
                    onEdt(() -> {
                        w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
                        w.setLoopClosed(true);
                        return null;
                    });
                    await("the loop closed", () -> w.trajectoryView().loopMark() != null, 5);
                    GuiTestSupport.awaitSettled(w, "the closed loop");
                    shot(w.getRootPane(), "trajectory-closed" + suffix);
                }
                onEdt(() -> {
                    w.setSize(LARGE);
                    w.validate();
                    return null;
                });
                if (!dark) {
                    zoomOnTheStart(w);
                    shot(w.getRootPane(), "trajectory-closed-zoom-light");
                    // View > Dark mode while running: every view takes the theme, the splits keep their places
                    onEdt(() -> {
                        w.tabs().setSelectedIndex(w.tabs().indexOfTab("Network"));
                        return null;
                    });
                    DarkModeGuiTest.switchTheme(w, true);
                    GuiTestSupport.awaitSettled(w, "the switch to dark");
                    shot(w.getRootPane(), "network-switched-to-dark");
                    DarkModeGuiTest.switchTheme(w, false);
                }
                // View menu: the check mark of Dark mode and the radio mark of the map shown (popups are windows
                // of their own: taken from the screen)
                JMenu view = onEdt(() -> {
                    w.toFront();
                    JMenu m = w.getJMenuBar().getMenu(2);
                    m.doClick(0);
                    return m;
                });
                await("the View menu", () -> view.getPopupMenu().isShowing(), 20);
                // the submenu opened by its selection path: a click toggles it, so a pointer left resting where the
                // View menu opens (hover opens it first) would close it again
                JMenu map = (JMenu) view.getItem(1);
                onEdt(() -> {
                    javax.swing.MenuSelectionManager.defaultManager().setSelectedPath(new javax.swing.MenuElement[] {
                        w.getJMenuBar(), view, view.getPopupMenu(), map, map.getPopupMenu()
                    });
                    return null;
                });
                await("the Map menu", () -> map.getPopupMenu().isShowing(), 20);
                // a screen capture: the X server must have drawn the popups, which nothing here can await
                Thread.sleep(300);
                screenShot(w, "view-menu" + theme);
                onEdt(() -> {
                    javax.swing.MenuSelectionManager.defaultManager().clearSelectedPath();
                    w.eventWindow().show();
                    return null;
                });
                await(
                        "the event log laid out",
                        () -> w.eventWindow().dialog().isShowing()
                                && w.eventWindow().dialog().isValid(),
                        5);
                shot(w.eventWindow().dialog().getRootPane(), "event-log" + theme);
                // the Listener's compare report opened from the Data view (the test fixture)
                onEdt(() -> {
                    w.eventWindow().dialog().setVisible(false);
                    w.dataView().openCompareReport(CompareReportPanelTest.fixture());
                    return null;
                });
                await(
                        "the compare report window laid out",
                        () -> w.dataView().compareWindow() != null
                                && w.dataView().compareWindow().isShowing()
                                && w.dataView().compareWindow().isValid(),
                        10);
                shot(w.dataView().compareWindow().getRootPane(), "compare-report" + theme);
            } finally {
                onEdt(() -> {
                    w.dispose();
                    return null;
                });
            }
        }
    }

    /** As an operator inspects the closure: 13 wheel notches in, on the start. */
    private static void zoomOnTheStart(MainWindow w) throws Exception {
        onEdt(() -> {
            w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
            w.setLoopClosed(true);
            return null;
        });
        await("the loop closed", () -> w.trajectoryView().loopMark() != null, 5);
        GuiTestSupport.awaitSettled(w, "the closed loop");
        onEdt(() -> {
            var t = w.trajectoryView().trajectory();
            var at = w.trajectoryView().screenOf(t.startEast(), t.startNorth());
            var c = w.trajectoryView().canvas();
            for (int i = 0; i < 13; i++) {
                c.dispatchEvent(new java.awt.event.MouseWheelEvent(
                        c,
                        java.awt.event.MouseEvent.MOUSE_WHEEL,
                        System.currentTimeMillis(),
                        0,
                        (int) at.getX(),
                        (int) at.getY(),
                        0,
                        false,
                        java.awt.event.MouseWheelEvent.WHEEL_UNIT_SCROLL,
                        1,
                        -1));
            }
            return null;
        });
        GuiTestSupport.awaitSettled(w, "the zoom on the start");
    }

    /** The window as the screen shows it, popups included. */
    static void screenShot(java.awt.Window w, String name) throws Exception {
        java.awt.Rectangle r = onEdt(w::getBounds);
        java.awt.image.BufferedImage img = new java.awt.Robot().createScreenCapture(r);
        java.nio.file.Files.createDirectories(Path.of("target", "screenshots"));
        javax.imageio.ImageIO.write(
                img, "png", Path.of("target", "screenshots", name + ".png").toFile());
    }

    /** {@code name}.png (with @2x under HiDPI) in target/screenshots. */
    static void shot(JComponent c, String name) throws Exception {
        double scale = onEdt(() -> GuiTestSupport.screenScale(c));
        GuiTestSupport.png(
                c, Path.of("target", "screenshots", name + (scale != 1 ? "@" + (int) scale + "x" : "") + ".png"));
    }
}
