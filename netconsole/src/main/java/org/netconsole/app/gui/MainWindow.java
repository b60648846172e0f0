package org.netconsole.app.gui;

import com.formdev.flatlaf.FlatLaf;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import javax.swing.BorderFactory;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JToolBar;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.app.session.Settings;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.link.replay.Timeline;
import org.netconsole.maps.export.ExportTrack;
import org.netconsole.toolkit.LookAndFeel;
import org.netconsole.toolkit.Palette;

/**
 * The operator's window: toolbar (source, port, baud, dialect, connect, replay controls), left
 * panel (sessions, nodes), tabs (Network, Packets, Data, Trajectory, Plots), the map-matching
 * knobs on the right, the status bar. It assembles the views and the presenters that do the work
 * (source and replay: {@link SourcePresenter}; the session shown: {@link SessionPresenter}; map
 * matching commands: {@link MatchingPresenter}; maps: {@link MapPresenter}; exports:
 * {@link ExportPresenter}; layout: {@link WindowLayout}) around one {@link SessionDocument}, and
 * builds its menus from their actions. Created and used on the EDT only; model snapshots arrive on
 * the EDT through {@link AppController}.
 */
public final class MainWindow extends JFrame {
    /** How the window is started. */
    public record Options(Path recordingBase, Settings settings, String source, boolean demo) {}

    private final Options options;
    private final Settings settings;
    private final SessionDocument doc = new SessionDocument();
    private final AppController controller;
    private final JTabbedPane tabs = new JTabbedPane();
    private final NetworkView network = new NetworkView();
    private final PacketsView packets = new PacketsView();
    private final DataView data = new DataView();
    private final TrajectoryView trajectory = new TrajectoryView();
    private final PlotsView plots = new PlotsView();
    private final EventLog events = new EventLog(java.time.Clock.systemDefaultZone());
    private final StatusBar status = new StatusBar(events);
    private final EventLogWindow eventWindow;
    private final TaskStrip tasks = new TaskStrip();
    private final KnobPanel knobs;
    private final SessionListPanel lists;
    private final SessionPresenter sessions;
    private final MatchingPresenter matching;
    private final SourcePresenter sources;
    private final MapPresenter maps;
    private final ExportPresenter exports;
    private final WindowLayout layout;
    private final JSplitPane leftSplit;
    private final JSplitPane rightSplit;
    private final CompletableFuture<Void> closed = new CompletableFuture<>();
    private ModelSnapshot snapshot = ModelSnapshot.EMPTY;
    private UiAction dark;
    private HelpMenu help;
    private Palette palette = Palette.LIGHT;

    public MainWindow(Options options) {
        super("NetConsole");
        Warmup.start();
        this.options = options;
        this.settings = options.settings();
        this.controller = new AppController(options.recordingBase(), this::onSnapshot);
        setDefaultCloseOperation(DISPOSE_ON_CLOSE);
        eventWindow = new EventLogWindow(events, this);
        status.setOpenLog(eventWindow::show);
        matching = new MatchingPresenter(doc, this::analysis, status);
        knobs = new KnobPanel(doc, matching.undo, matching.redo);
        sessions = new SessionPresenter(
                doc, settings, data, trajectory, plots, knobs, status, () -> tabs.getSelectedComponent() == plots);
        sessions.addWalkListener(matching::walkShown);
        matching.setFitListener(sessions::fitted);
        matching.install(knobs);
        maps = new MapPresenter(doc, settings, network, trajectory, status, tasks, this);
        sources = new SourcePresenter(
                controller,
                settings,
                status,
                tasks,
                this,
                this::palette,
                options.source(),
                () -> maps.restoreBundled("stadium"));
        exports = new ExportPresenter(
                doc,
                settings,
                this::analysis,
                () -> snapshot,
                controller::sourceInfo,
                () -> data.compareReport().report(),
                trajectory,
                status,
                tasks,
                this);
        trajectory.addAction(exports.button());
        lists = new SessionListPanel(this::palette, this::selectSession, id -> network.select(id, false));
        network.setSelectionListener(lists::selectNode);

        setJMenuBar(menus());
        JPanel root = new JPanel(new BorderLayout());
        JToolBar bar = new JToolBar();
        bar.setName("toolbar");
        bar.setFloatable(false);
        sources.addTo(bar);
        root.add(bar, BorderLayout.NORTH);
        tabs.setName("tabs");
        // the views shrink with the window and elide their header lines: the knobs keep their width beside them
        tabs.setMinimumSize(new Dimension(400, 200));
        tabs.addTab("Network", network);
        tabs.addTab("Packets", packets);
        tabs.addTab("Data", data);
        tabs.addTab("Trajectory", trajectory);
        tabs.addTab("Plots", plots);
        JScrollPane knobScroll = new JScrollPane(knobs);
        knobScroll.setBorder(BorderFactory.createMatteBorder(0, 1, 0, 0, separatorColor()));
        knobScroll.setPreferredSize(new Dimension(WindowLayout.KNOB_PANEL_WIDTH, 400));
        knobScroll.setHorizontalScrollBarPolicy(JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
        knobScroll.setMinimumSize(new Dimension(WindowLayout.KNOB_PANEL_WIDTH - 40, 100));
        rightSplit = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, tabs, knobScroll);
        rightSplit.setResizeWeight(1.0);
        rightSplit.setBorder(null);
        leftSplit = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, lists, rightSplit);
        leftSplit.setBorder(null);
        leftSplit.setDividerLocation(230);
        root.add(leftSplit, BorderLayout.CENTER);
        JPanel bottom = new JPanel(new BorderLayout());
        bottom.add(status, BorderLayout.CENTER);
        bottom.add(tasks, BorderLayout.EAST);
        root.add(bottom, BorderLayout.SOUTH);
        setContentPane(root);
        layout = new WindowLayout(this, settings, leftSplit, rightSplit, tabs);
        tabs.addChangeListener(
                e -> { // EDT
                    layout.updateKnobVisibility();
                    if (tabs.getSelectedComponent() == plots) {
                        sessions.updatePlots();
                    }
                });
        addWindowListener(new WindowAdapter() {
            /** Called on the EDT once the window is gone: the link and its recording close on the link thread. */
            @Override
            public void windowClosed(WindowEvent e) {
                layout.save();
                sessions.close();
                // preferences are written to disk on the link thread too
                sources.close(settings::flush).whenComplete((v, x) -> closed.complete(null));
            }
        });
        setPalette(settings.dark() ? Palette.DARK : Palette.LIGHT);
        layout.restore();
        layout.updateKnobVisibility();
    }

    /** Called on the EDT once the window is visible: the saved map, then the given source or the demo. */
    public void start() {
        maps.restore(settings.map());
        if (options.source() != null && !options.source().isBlank()) {
            sources.connectToSource();
        } else if (options.demo()) {
            sources.openDemo();
        }
    }

    /** Completes (on another thread) once the window is closed and its link and recording are closed. */
    public CompletableFuture<Void> whenClosed() {
        return closed;
    }

    private static Color separatorColor() {
        Color c = javax.swing.UIManager.getColor("Separator.foreground");
        return c != null ? c : Color.LIGHT_GRAY;
    }

    /** The menus, from the presenters' actions (the same objects as the buttons they share a command with). */
    private JMenuBar menus() {
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.add(new JMenuItem(sources.openCapture));
        file.add(new JMenuItem(sources.openDemo));
        file.add(new JMenuItem(sources.recordingFolder));
        file.addSeparator();
        file.add(UiAction.named(new JMenuItem(exports.report), "exportReportItem"));
        file.addSeparator();
        file.add(new JMenuItem(UiAction.of("Quit", this::dispose)));
        bar.add(file);
        JMenu edit = new JMenu("Edit");
        edit.add(UiAction.named(new JMenuItem(matching.undo), "undoItem"));
        edit.add(UiAction.named(new JMenuItem(matching.redo), "redoItem"));
        edit.addSeparator();
        edit.add(UiAction.named(new JCheckBoxMenuItem(matching.closeLoop), "closeLoopItem"));
        JMenuItem fit = UiAction.named(new JMenuItem(matching.fit), "fitItem");
        fit.setText("Fit to control points");
        edit.add(fit);
        edit.add(new JMenuItem(matching.clearPoints));
        bar.add(edit);
        JMenu view = new JMenu("View");
        dark = UiAction.toggle("Dark mode", this::setDark)
                .tip("Dark theme for a dim room; the map is dimmed, not inverted");
        dark.setSelected(settings.dark());
        view.add(UiAction.named(new JCheckBoxMenuItem(dark), "darkMode"));
        view.add(maps.menu());
        view.addSeparator();
        view.add(UiAction.named(
                new JMenuItem(UiAction.of("Event log", eventWindow::show)
                        .ctrlShift(KeyEvent.VK_E)
                        .tip("Every connect, disconnect, warning and error, with its time")),
                "eventLogItem"));
        bar.add(view);
        help = new HelpMenu(this, bar);
        bar.add(help.menu());
        return bar;
    }

    /** Called on the EDT with the newest model snapshot, at most 30 times a second. */
    private void onSnapshot(ModelSnapshot s) {
        snapshot = s;
        network.update(s);
        packets.update(s);
        data.update(s);
        sessions.onSnapshot(s);
        lists.update(s, sessions.selected(), network.selected());
        sources.onSnapshot(s);
        status.update(s, controller.sourceInfo());
        status.showRecorder(controller.recorderHealth());
    }

    private void setDark(boolean on) {
        settings.setDark(on);
        // a new UI lays a split out again from its children's preferred sizes when it is next shown (the
        // Network view's details pane took half the view): every split keeps the place it had
        java.util.Map<JSplitPane, int[]> dividers = new java.util.HashMap<>();
        splits(getRootPane(), dividers);
        LookAndFeel.install(on);
        FlatLaf.updateUI();
        dividers.forEach(MainWindow::keepDivider);
        layout.updateKnobVisibility();
        dark.setSelected(on);
        setPalette(on ? Palette.DARK : Palette.LIGHT);
    }

    /**
     * Puts {@code split}'s divider back where it was ({@code was}: location and the split's length then): now
     * when it is shown, else once it is shown again, moved by the share of any change of its length that its
     * resize weight gives the first side (a hidden tab's split is laid out afresh by its new UI, from the
     * location alone, when it comes into view at another width).
     */
    private static void keepDivider(JSplitPane split, int[] was) {
        if (was[0] <= 0) {
            return;
        }
        Runnable put = () -> {
            int length = split.getOrientation() == JSplitPane.HORIZONTAL_SPLIT ? split.getWidth() : split.getHeight();
            split.setDividerLocation(was[0] + (int) Math.round((length - was[1]) * split.getResizeWeight()));
        };
        if (split.isShowing()) {
            put.run();
            return;
        }
        split.addHierarchyListener(new java.awt.event.HierarchyListener() {
            /** Called on the EDT. */
            @Override
            public void hierarchyChanged(java.awt.event.HierarchyEvent e) {
                if ((e.getChangeFlags() & java.awt.event.HierarchyEvent.SHOWING_CHANGED) != 0 && split.isShowing()) {
                    split.removeHierarchyListener(this);
                    javax.swing.SwingUtilities.invokeLater(put); // after the layout that gives it its new length
                }
            }
        });
    }

    private static void splits(java.awt.Container c, java.util.Map<JSplitPane, int[]> out) {
        for (Component k : c.getComponents()) {
            if (k instanceof JSplitPane sp) {
                out.put(sp, new int[] {
                    sp.getDividerLocation(),
                    sp.getOrientation() == JSplitPane.HORIZONTAL_SPLIT ? sp.getWidth() : sp.getHeight()
                });
            }
            if (k instanceof java.awt.Container cc) {
                splits(cc, out);
            }
        }
    }

    private void setPalette(Palette p) {
        palette = p;
        network.setPalette(p);
        trajectory.setPalette(p);
        plots.setPalette(p);
        repaint();
    }

    public Palette palette() {
        return palette;
    }

    // ---------------------------------------------------------------- commands (tests drive them too)

    /** Connects to what the source field names (on the link thread). */
    public void connectToSource() {
        sources.connectToSource();
    }

    public void disconnect() {
        sources.disconnect();
    }

    public void openDemo() {
        sources.openDemo();
    }

    public void openCapture(Path file) {
        sources.openCapture(file);
    }

    /** Replays {@code timeline}; {@code sourceText} goes into the source field. Returns at once. */
    public void replay(Timeline timeline, String sourceText) {
        sources.replay(timeline, sourceText, () -> {});
    }

    /** The session that drives Data, Trajectory and Plots. */
    public void selectSession(SessionKey key) {
        sessions.select(key);
    }

    public void reconstruct(SessionKey key) {
        sessions.reconstruct(key);
    }

    public void fitToControlPoints() {
        matching.fitToControlPoints();
    }

    /** "This walk ended where it started", on or off: one undoable edit. */
    public void setLoopClosed(boolean closed) {
        matching.setLoopClosed(closed);
    }

    /** The walk shown, as the exports write it. */
    public ExportTrack exportTrack() {
        return exports.exportTrack();
    }

    /** File > Export report without the file chooser: the session shown, written in a background task. */
    public void exportReport(Path file) {
        exports.exportReport(file);
    }

    // ---------------------------------------------------------------- for tests and screenshots

    public AppController controller() {
        return controller;
    }

    public SessionDocument document() {
        return doc;
    }

    public ModelSnapshot snapshot() {
        return snapshot;
    }

    public JTabbedPane tabs() {
        return tabs;
    }

    public KnobPanel knobs() {
        return knobs;
    }

    public TrajectoryView trajectoryView() {
        return trajectory;
    }

    public PlotsView plotsView() {
        return plots;
    }

    public DataView dataView() {
        return data;
    }

    public SessionAnalysis analysis() {
        return sessions == null ? null : sessions.analysis(); // null while the presenters are built
    }

    /** No session reconstruction running or due; EDT only (tests wait for it). */
    boolean sessionsSettled() {
        return sessions == null || sessions.settled();
    }

    MatchingPresenter matching() {
        return matching;
    }

    TaskStrip tasks() {
        return tasks;
    }

    StatusBar status() {
        return status;
    }

    HelpMenu help() {
        return help;
    }

    EventLog events() {
        return events;
    }

    EventLogWindow eventWindow() {
        return eventWindow;
    }

    SourcePresenter sources() {
        return sources;
    }

    /** Dark mode on or off, as View > Dark mode does. */
    void setDarkMode(boolean on) {
        dark.setSelected(on);
        setDark(on);
    }

    /** How a list cell shows one value: text, tooltip, colour (the label comes styled for selection). */
    @FunctionalInterface
    interface CellStyle<T> {
        void style(JLabel cell, T value, boolean selected);
    }

    /** A list renderer from the default one, styled per value by {@code style}; called on the EDT. */
    static <T> DefaultListCellRenderer cells(CellStyle<T> style) {
        return new DefaultListCellRenderer() {
            @Override
            @SuppressWarnings("unchecked")
            public Component getListCellRendererComponent(JList<?> l, Object v, int i, boolean s, boolean f) {
                super.getListCellRendererComponent(l, v, i, s, f);
                style.style(this, (T) v, s);
                return this;
            }
        };
    }
}
