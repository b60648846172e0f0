package org.netconsole.app.gui;

import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Writes a PNG of every tab on the demo field test, light and dark, to target/screenshots/ (look at
 * them). Run with {@code -DargLine=-Dsun.java2d.uiScale=2} for the HiDPI pictures ({@code *@2x.png}).
 */
@org.junit.jupiter.api.extension.ExtendWith(EdtWatchdog.class)
class ScreenshotsGuiTest {
    @TempDir
    Path dir;

    @Test
    void everyViewLightAndDark() throws Exception {
        GuiTestSupport.assumeDisplay();
        for (boolean dark : new boolean[] {false, true}) {
            MainWindow w = GuiTestSupport.open(dir, "shots", dark, true);
            try {
                GuiTestSupport.demoToTheEnd(w);
                int n = onEdt(() -> w.tabs().getTabCount());
                for (int i = 0; i < n; i++) {
                    int tab = i;
                    String name = onEdt(() -> {
                        w.tabs().setSelectedIndex(tab);
                        return w.tabs().getTitleAt(tab).toLowerCase();
                    });
                    GuiTestSupport.awaitSettled(w, "the " + name + " tab");
                    double scale = onEdt(() -> GuiTestSupport.screenScale(w.getRootPane()));
                    GuiTestSupport.png(w.getRootPane(), Path.of("target", "screenshots",
                            name + (dark ? "-dark" : "-light") + (scale != 1 ? "@" + (int) scale + "x" : "") + ".png"));
                }
                // the Trajectory view with the loop closed (issue 7): the closed walk, the misclosure removed
                onEdt(() -> {
                    w.tabs().setSelectedIndex(w.tabs().indexOfTab("Trajectory"));
                    w.setLoopClosed(true);
                    return null;
                });
                await("the loop closed", () -> w.trajectoryView().loopMark() != null, 5);
                GuiTestSupport.awaitSettled(w, "the closed loop");
                double s0 = onEdt(() -> GuiTestSupport.screenScale(w.getRootPane()));
                GuiTestSupport.png(w.getRootPane(), Path.of("target", "screenshots",
                        "trajectory-closed" + (dark ? "-dark" : "-light") + (s0 != 1 ? "@" + (int) s0 + "x" : "") + ".png"));
                if (!dark) {
                    // zoomed on the start, as an operator inspects the closure: the open end and the arrow
                    onEdt(() -> {
                        var t = w.trajectoryView().trajectory();
                        var at = w.trajectoryView().screenOf(t.startEast(), t.startNorth());
                        var c = w.trajectoryView().canvas();
                        for (int i = 0; i < 13; i++) {
                            c.dispatchEvent(new java.awt.event.MouseWheelEvent(c, java.awt.event.MouseEvent.MOUSE_WHEEL,
                                    System.currentTimeMillis(), 0, (int) at.getX(), (int) at.getY(), 0, false,
                                    java.awt.event.MouseWheelEvent.WHEEL_UNIT_SCROLL, 1, -1));
                        }
                        return null;
                    });
                    GuiTestSupport.awaitSettled(w, "the zoom on the start");
                    GuiTestSupport.png(w.getRootPane(), Path.of("target", "screenshots",
                            "trajectory-closed-zoom-light" + (s0 != 1 ? "@" + (int) s0 + "x" : "") + ".png"));
                }
                // the Listener's compare report opened from the Data view (the test fixture)
                onEdt(() -> {
                    w.dataView().openCompareReport(CompareReportPanelTest.fixture());
                    return null;
                });
                await("the compare report window laid out", () -> w.dataView().compareWindow() != null
                        && w.dataView().compareWindow().isShowing() && w.dataView().compareWindow().isValid(), 10);
                double scale = onEdt(() -> GuiTestSupport.screenScale(w.getRootPane()));
                GuiTestSupport.png(w.dataView().compareWindow().getRootPane(), Path.of("target", "screenshots",
                        "compare-report" + (dark ? "-dark" : "-light") + (scale != 1 ? "@" + (int) scale + "x" : "")
                                + ".png"));
            } finally {
                onEdt(() -> {
                    w.dispose();
                    return null;
                });
            }
        }
    }
}
