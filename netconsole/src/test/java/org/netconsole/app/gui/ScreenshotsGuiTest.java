package org.netconsole.app.gui;

import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.replay.CaptureTimeline;
import org.netconsole.app.replay.ReplaySource;

/** Writes a PNG of every tab, light and dark, to target/screenshots/ (look at them). */
class ScreenshotsGuiTest {
    @TempDir
    Path dir;

    @Test
    void everyViewLightAndDark() throws Exception {
        GuiTestSupport.assumeDisplay();
        for (boolean dark : new boolean[] {false, true}) {
            MainWindow w = GuiTestSupport.open(dir, "shots", dark);
            try {
                byte[] capture = FieldCapture.build(12, 40, 55);
                onEdt(() -> {
                    w.replay(new CaptureTimeline("field.uart", capture, 57600, 1_700_000_000_000_000L), null);
                    w.controller().sourceInfo().replay().setSpeed(ReplaySource.FULL_SPEED);
                    return null;
                });
                await("data", () -> w.snapshot().network().nodes().size() == 13, 10);
                Thread.sleep(300);
                int n = onEdt(() -> w.tabs().getTabCount());
                for (int i = 0; i < n; i++) {
                    int tab = i;
                    String name = onEdt(() -> {
                        w.tabs().setSelectedIndex(tab);
                        return w.tabs().getTitleAt(tab).toLowerCase();
                    });
                    Thread.sleep(250);
                    GuiTestSupport.png(w.getRootPane(), Path.of("target", "screenshots",
                            name + (dark ? "-dark" : "-light") + ".png"));
                }
            } finally {
                onEdt(() -> {
                    w.dispose();
                    return null;
                });
            }
        }
    }
}
