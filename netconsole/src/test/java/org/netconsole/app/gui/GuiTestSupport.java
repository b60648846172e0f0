package org.netconsole.app.gui;

import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import java.util.prefs.Preferences;
import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.awaitility.Awaitility;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.app.session.Settings;
import org.netconsole.toolkit.EdtWatchdog;
import org.netconsole.toolkit.LookAndFeel;

/** Opens real windows under a display (xvfb-run in CI); skips when there is none. */
final class GuiTestSupport {
    private GuiTestSupport() {}

    static void assumeDisplay() {
        assumeFalse(GraphicsEnvironment.isHeadless(), "no display: run under xvfb-run -a");
        intendedScreen();
    }

    /** Fresh preferences per test, so runs do not see each other's settings. */
    static Settings freshSettings(String name) {
        Preferences p = Preferences.userRoot().node("org/netconsole/test/" + name + "-" + System.nanoTime());
        return new Settings(p);
    }

    static MainWindow open(Path recordings, String name, boolean dark) throws Exception {
        return open(recordings, name, dark, false);
    }

    /**
     * A window as the GUI command opens it, sized from the screen as it sizes itself; with {@code demo} it
     * starts on the demo field test.
     */
    static MainWindow open(Path recordings, String name, boolean dark, boolean demo) throws Exception {
        return open(recordings, name, dark, demo, null);
    }

    /** As {@link #open(Path, String, boolean, boolean)}, at {@code size} when not null. */
    static MainWindow open(Path recordings, String name, boolean dark, boolean demo, java.awt.Dimension size)
            throws Exception {
        Settings s = freshSettings(name);
        s.setDark(dark);
        return open(recordings, s, demo, size);
    }

    /** A window on {@code s} (settings kept from an earlier window: a second run of the console). */
    static MainWindow open(Path recordings, Settings s, boolean demo, java.awt.Dimension size) throws Exception {
        boolean dark = s.dark();
        // building and first painting the window: before the operator sees it, so not timed by the watchdog
        MainWindow w = EdtWatchdog.exempt("building the window", () -> {
            LookAndFeel.install(dark);
            MainWindow m = new MainWindow(new MainWindow.Options(recordings, s, null, demo));
            if (size != null) {
                m.setSize(size);
            }
            m.setVisible(true);
            m.validate();
            m.getRootPane().paintImmediately(m.getRootPane().getBounds());
            return m;
        });
        onEdt(() -> {
            w.start();
            return null;
        });
        return w;
    }

    /**
     * Replays {@code capture} at full speed and waits until its first session is reconstructed from all its
     * lines (the window's own replay path, as Open capture does).
     */
    static void replayToTheEnd(MainWindow w, byte[] capture, String name) throws Exception {
        onEdt(() -> {
            w.replay(
                    new org.netconsole.link.replay.CaptureTimeline(name, capture, 57600, 1_700_000_000_000_000L),
                    "file:" + name);
            return null;
        });
        await(
                "the replay of " + name,
                () -> w.controller().sourceInfo().replay() != null
                        && w.controller().sourceInfo().description().contains(name),
                20);
        onEdt(() -> {
            w.controller().sourceInfo().replay().setSpeed(org.netconsole.link.replay.ReplaySource.FULL_SPEED);
            return null;
        });
        await(
                "the end of " + name,
                () -> w.controller().sourceInfo().replay().atEnd()
                        && w.snapshot().status() != null
                        && w.snapshot().status().state() == org.netconsole.core.source.SourceStatus.State.ENDED,
                20);
        await(
                "the session of " + name + " reconstructed",
                () -> w.analysis() != null
                        && !w.snapshot().sessions().isEmpty()
                        && w.analysis().prepared().lines().size()
                                == w.snapshot().sessions().get(0).received(),
                30);
        // the follow-live timer's last reconstruction may still be due: an edit before it would race it
        await("the reconstructions settled", () -> onEdt(w::sessionsSettled), 30);
    }

    /** Waits for the demo replay to start, runs it at full speed and waits for its whole session. */
    static void demoToTheEnd(MainWindow w) throws Exception {
        await("the demo replay", () -> w.controller().sourceInfo().replay() != null, 20);
        onEdt(() -> {
            w.controller().sourceInfo().replay().setSpeed(org.netconsole.link.replay.ReplaySource.FULL_SPEED);
            return null;
        });
        await(
                "the end of the demo",
                () -> w.controller().sourceInfo().replay().atEnd()
                        && w.snapshot().status() != null
                        && w.snapshot().status().state() == org.netconsole.core.source.SourceStatus.State.ENDED,
                20);
        await(
                "the demo session reconstructed",
                () -> w.analysis() != null
                        && !w.snapshot().sessions().isEmpty()
                        && w.analysis().prepared().lines().size()
                                == w.snapshot().sessions().get(0).received(),
                30);
        await("the reconstructions settled", () -> onEdt(w::sessionsSettled), 30);
    }

    /** The screen's usable area (the whole Xvfb screen). */
    static java.awt.Rectangle screen() {
        return java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
    }

    /**
     * The screen the test run is for ({@code -Dnetconsole.screen=1366x768} in the small-screen run), or null;
     * a run for a screen the display does not have is skipped (the run's xvfb-run wrapper is missing).
     */
    static java.awt.Dimension intendedScreen() {
        String v = System.getProperty("netconsole.screen", "");
        if (v.isEmpty()) {
            return null;
        }
        String[] wh = v.split("x");
        java.awt.Dimension d = new java.awt.Dimension(Integer.parseInt(wh[0]), Integer.parseInt(wh[1]));
        java.awt.Rectangle s = screen();
        org.junit.jupiter.api.Assumptions.assumeTrue(
                s.width == d.width && s.height == d.height,
                "this run is for a " + v + " screen; the display is " + s.width + "x" + s.height);
        return d;
    }

    /** The device scale of the screen {@code c} is on (2 under {@code -Dsun.java2d.uiScale=2}). */
    static double screenScale(JComponent c) {
        var gc = c.getGraphicsConfiguration();
        return gc == null ? 1 : gc.getDefaultTransform().getScaleX();
    }

    /** Runs {@code c} on the EDT and returns its result (at once when called on the EDT). */
    static <T> T onEdt(Callable<T> c) throws Exception {
        if (SwingUtilities.isEventDispatchThread()) {
            return c.call();
        }
        AtomicReference<T> r = new AtomicReference<>();
        AtomicReference<Exception> err = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                r.set(c.call());
            } catch (Exception e) {
                err.set(e);
            }
        });
        if (err.get() != null) {
            throw err.get();
        }
        return r.get();
    }

    /** Waits until {@code cond}, evaluated on the EDT (where the GUI's state lives), holds. */
    static void await(String what, Callable<Boolean> cond, long seconds) {
        Awaitility.await(what)
                .atMost(Duration.ofSeconds(seconds))
                .pollInterval(Duration.ofMillis(20))
                .until(() -> onEdt(cond));
    }

    /**
     * Runs the mouse {@code gesture} (a drag) and waits until the document heard the operator's closing
     * (not adjusting) edit of {@code aspect}: an assertion or an undo made earlier, while X events of the
     * drag are still on their way, would race the drag.
     */
    static void dragged(MainWindow w, SessionDocument.Aspect aspect, Runnable gesture) throws Exception {
        java.util.concurrent.atomic.AtomicBoolean closed = new java.util.concurrent.atomic.AtomicBoolean();
        onEdt(() -> {
            w.document().addListener((d, c) -> {
                if (c.aspect() == aspect && c.cause() == SessionDocument.Cause.EDIT && !c.adjusting()) {
                    closed.set(true);
                }
            });
            return null;
        });
        gesture.run();
        await("the drag's closing edit", closed::get, 5);
    }

    /**
     * Waits until the window can be pictured as the operator sees it: the selected view shown (and laid
     * out), no background task on screen, and the replay position (a 200 ms timer) showing the end.
     */
    static void awaitSettled(MainWindow w, String what) {
        Awaitility.await(what + " settled")
                .atMost(Duration.ofSeconds(10))
                .pollInterval(Duration.ofMillis(20))
                .untilAsserted(() -> org.assertj.core.api.Assertions.assertThat(onEdt(() -> unsettled(w)))
                        .as("what is not settled yet")
                        .isEmpty());
    }

    /** What keeps {@code w} from its final picture (empty: nothing). */
    private static String unsettled(MainWindow w) {
        java.awt.Component view = w.tabs().getSelectedComponent();
        var replay = w.controller().sourceInfo().replay();
        javax.swing.JLabel position = find(w.getRootPane(), javax.swing.JLabel.class, "position");
        StringBuilder sb = new StringBuilder();
        // laid out now, as the next paint would (some views revalidate on every refresh tick)
        w.validate();
        if (view == null || !view.isShowing() || view.getWidth() == 0) {
            sb.append("the view is not shown; ");
        }
        if (isVisible(find(w.getRootPane(), TaskStrip.class, null))) {
            sb.append("a background task is shown; ");
        }
        if (replay != null
                && replay.atEnd()
                && position != null
                && !position.getText().contains("end")) {
            sb.append("the replay position says ").append(position.getText()).append("; ");
        }
        return sb.toString();
    }

    private static boolean isVisible(java.awt.Component c) {
        return c != null && c.isVisible();
    }

    /** The first component of {@code type} (named {@code name} unless null) under {@code c}, or null. */
    static <T> T find(java.awt.Container c, Class<T> type, String name) {
        for (java.awt.Component k : c.getComponents()) {
            if (type.isInstance(k) && (name == null || name.equals(k.getName()))) {
                return type.cast(k);
            }
            if (k instanceof java.awt.Container cc) {
                T found = find(cc, type, name);
                if (found != null) {
                    return found;
                }
            }
        }
        return null;
    }

    /**
     * Paints {@code c} as it is on screen into a PNG, at the screen's scale: under
     * {@code -Dsun.java2d.uiScale=2} the image has twice the pixels, painted as a HiDPI screen would.
     */
    static Path png(JComponent c, Path file) throws Exception {
        BufferedImage img = onEdt(() -> {
            double scale = screenScale(c);
            BufferedImage b = new BufferedImage(
                    (int) Math.round(c.getWidth() * scale),
                    (int) Math.round(c.getHeight() * scale),
                    BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D g = b.createGraphics();
            g.scale(scale, scale);
            c.paint(g);
            g.dispose();
            return b;
        });
        Files.createDirectories(file.getParent());
        try {
            ImageIO.write(img, "png", file.toFile());
        } catch (IOException e) {
            throw new AssertionError("cannot write " + file, e);
        }
        return file;
    }
}
