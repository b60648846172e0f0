package org.netconsole.app.gui;

import java.awt.GraphicsEnvironment;
import javax.swing.SwingUtilities;
import org.netconsole.link.cli.Cli;
import org.netconsole.toolkit.LookAndFeel;

/** Starts the window: the shared look and feel ({@link LookAndFeel}), then the frame on the EDT. */
public final class NetConsoleGui {
    private NetConsoleGui() {}

    /** Opens the window and waits until it is closed and its link and recording are closed. */
    public static void launchAndWait(MainWindow.Options options) throws InterruptedException {
        java.util.concurrent.CompletableFuture<MainWindow> window = new java.util.concurrent.CompletableFuture<>();
        launch(options, window::complete);
        try {
            // the link and its recording are closed on the window's link thread after the window is gone
            window.get().whenClosed().get();
        } catch (java.util.concurrent.ExecutionException e) {
            throw new IllegalStateException(e.getCause());
        }
    }

    /**
     * Opens the window; returns at once. {@code created} is called on the EDT with the new window
     * before it starts. Fails with a one-line message when there is no display.
     */
    public static void launch(MainWindow.Options options, java.util.function.Consumer<MainWindow> created) {
        if (GraphicsEnvironment.isHeadless()) {
            throw new Cli.UserException("no display for the GUI (DISPLAY is not set); "
                    + "use a subcommand, e.g. 'netconsole decode', or run under xvfb-run");
        }
        SwingUtilities.invokeLater(() -> {
            LookAndFeel.install(options.settings().dark());
            MainWindow w = new MainWindow(options);
            created.accept(w);
            w.setVisible(true);
            w.start();
        });
    }
}
