package org.netconsole.app.gui;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.GraphicsConfiguration;
import java.awt.GraphicsDevice;
import java.awt.GraphicsEnvironment;
import java.awt.Insets;
import java.awt.Rectangle;
import java.awt.Toolkit;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JFrame;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import org.netconsole.app.session.Settings;

/**
 * The window's layout: its size from the screen it opens on, bounds and the left divider saved between
 * runs and put back inside a screen (a laptop that last ran on a larger monitor), and the knob panel
 * shown only on the tabs it applies to (Trajectory, Plots). EDT only.
 */
final class WindowLayout {
    /** The smallest window every view is laid out for (a 1280 x 720 screen). */
    static final Dimension MINIMUM = new Dimension(1024, 600);
    /** Largest default size: more only spreads the views thin. */
    static final Dimension LARGEST_DEFAULT = new Dimension(1680, 1050);
    /** A screen smaller than this in either direction gets the whole of its usable area. */
    static final Dimension FILL_BELOW = new Dimension(1600, 1000);
    /** The map-matching panel: a knob's name, a spinner of 0.0000 and its reset in one row. */
    static final int KNOB_PANEL_WIDTH = 320;

    private final JFrame frame;
    private final Settings settings;
    private final JSplitPane leftSplit;
    private final JSplitPane rightSplit;
    private final JTabbedPane tabs;

    WindowLayout(JFrame frame, Settings settings, JSplitPane leftSplit, JSplitPane rightSplit, JTabbedPane tabs) {
        this.frame = frame;
        this.settings = settings;
        this.leftSplit = leftSplit;
        this.rightSplit = rightSplit;
        this.tabs = tabs;
    }

    /** The saved bounds and divider, clamped to a screen; or a size from the screen. */
    void restore() {
        frame.setMinimumSize(MINIMUM);
        List<Rectangle> screens = usableScreens();
        var saved = settings.layout();
        if (saved.isPresent()) {
            Settings.Layout l = saved.get();
            frame.setBounds(clamp(new Rectangle(l.x(), l.y(), l.width(), l.height()), screens));
            leftSplit.setDividerLocation(Math.max(160, Math.min(l.leftDivider(), frame.getWidth() / 3)));
            return;
        }
        frame.setBounds(defaultBounds(screens.isEmpty() ? new Rectangle(0, 0, 1440, 900) : screens.get(0)));
    }

    /** The usable area (without task bars) of every screen, the default screen first. */
    static List<Rectangle> usableScreens() {
        List<Rectangle> out = new ArrayList<>();
        GraphicsEnvironment ge = GraphicsEnvironment.getLocalGraphicsEnvironment();
        if (GraphicsEnvironment.isHeadless()) {
            return out;
        }
        GraphicsDevice def = ge.getDefaultScreenDevice();
        List<GraphicsDevice> devices = new ArrayList<>(List.of(ge.getScreenDevices()));
        devices.remove(def);
        devices.add(0, def);
        for (GraphicsDevice d : devices) {
            GraphicsConfiguration gc = d.getDefaultConfiguration();
            Rectangle b = gc.getBounds();
            Insets in = Toolkit.getDefaultToolkit().getScreenInsets(gc);
            out.add(new Rectangle(
                    b.x + in.left, b.y + in.top, b.width - in.left - in.right, b.height - in.top - in.bottom));
        }
        return out;
    }

    /**
     * A window for {@code screen}: all of it when it is a laptop's (below {@link #FILL_BELOW}), else
     * nine tenths of it up to {@link #LARGEST_DEFAULT}, centred.
     */
    static Rectangle defaultBounds(Rectangle screen) {
        if (screen.width < FILL_BELOW.width || screen.height < FILL_BELOW.height) {
            return new Rectangle(screen);
        }
        int w = Math.min(LARGEST_DEFAULT.width, screen.width * 9 / 10);
        int h = Math.min(LARGEST_DEFAULT.height, screen.height * 9 / 10);
        return new Rectangle(screen.x + (screen.width - w) / 2, screen.y + (screen.height - h) / 2, w, h);
    }

    /**
     * {@code saved} moved and shrunk into the screen it overlaps most (the first one when it overlaps
     * none: a monitor that is no longer there), never smaller than {@link #MINIMUM} unless the screen is.
     */
    static Rectangle clamp(Rectangle saved, List<Rectangle> screens) {
        if (screens.isEmpty()) {
            return saved;
        }
        Rectangle best = screens.get(0);
        long area = -1;
        for (Rectangle s : screens) {
            Rectangle i = s.intersection(saved);
            long a = i.isEmpty() ? 0 : (long) i.width * i.height;
            if (a > area) {
                area = a;
                best = s;
            }
        }
        if (area <= 0) {
            return defaultBounds(best);
        }
        int w = Math.min(best.width, Math.max(Math.min(MINIMUM.width, best.width), saved.width));
        int h = Math.min(best.height, Math.max(Math.min(MINIMUM.height, best.height), saved.height));
        int x = Math.max(best.x, Math.min(saved.x, best.x + best.width - w));
        int y = Math.max(best.y, Math.min(saved.y, best.y + best.height - h));
        return new Rectangle(x, y, w, h);
    }

    /** Remembers the bounds and the divider (in memory; written out with the other settings on close). */
    void save() {
        Rectangle b = frame.getBounds();
        settings.setLayout(new Settings.Layout(b.x, b.y, b.width, b.height, leftSplit.getDividerLocation()));
    }

    /** The knobs appear on the Trajectory and Plots tabs only. */
    void updateKnobVisibility() {
        String t = tabs.getSelectedIndex() < 0 ? "" : tabs.getTitleAt(tabs.getSelectedIndex());
        boolean show = t.equals("Trajectory") || t.equals("Plots");
        Component right = rightSplit.getRightComponent();
        right.setVisible(show);
        rightSplit.setDividerSize(show ? 6 : 0);
        if (show) {
            rightSplit.setDividerLocation(rightSplit.getWidth() - KNOB_PANEL_WIDTH - 6);
        }
        rightSplit.revalidate();
    }
}
