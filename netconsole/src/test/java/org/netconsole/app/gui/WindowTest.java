package org.netconsole.app.gui;

import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.nio.file.Path;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.toolkit.EdtWatchdog;

/** A test of the real window: skipped without a display, the EDT watched, the window {@link #w} closed after. */
@ExtendWith(EdtWatchdog.class)
abstract class WindowTest {
    @TempDir
    Path dir;

    MainWindow w;

    @BeforeEach
    void display() {
        GuiTestSupport.assumeDisplay();
    }

    @AfterEach
    void close() throws Exception {
        dispose();
    }

    /** Closes the window, if one is open. */
    void dispose() throws Exception {
        if (w != null) {
            MainWindow x = w;
            onEdt(() -> {
                x.dispose();
                return null;
            });
            w = null;
        }
    }
}
