package org.netconsole.app.gui;

import java.awt.Color;
import java.awt.Component;
import java.awt.FlowLayout;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.function.Supplier;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;
import javax.swing.SwingUtilities;
import org.netconsole.app.Demo;
import org.netconsole.app.model.DialectChoice;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.session.Settings;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.link.replay.Replays;
import org.netconsole.link.replay.Timeline;
import org.netconsole.link.source.SerialPorts;
import org.netconsole.link.source.SourceSpec;
import org.netconsole.link.source.Sources;
import org.netconsole.toolkit.Palette;

/**
 * Source and replay control: the toolbar's source field, port picker, baud, dialect, Connect,
 * link state and Share, and the commands that open a capture or the demo. Opening and closing a
 * link (a SerialForwarder connect and handshake may take 10 s; closing joins the reader) run in
 * {@link BackgroundTask}s on one link thread of their own, so they keep their order and the EDT never
 * waits: while a connect runs, Connect reads Cancel; a failed connect returns the controls to Connect
 * and says why. EDT only, apart from the link thread's task bodies.
 */
final class SourcePresenter {
    /** What the Connect action would do now. */
    private enum Pending {
        NONE,
        CONNECTING,
        DISCONNECTING
    }

    final UiAction connect;
    final UiAction share;
    final UiAction openCapture;
    final UiAction openDemo;
    final UiAction recordingFolder;
    final UiAction refreshPorts;
    final ReplayControls replay;
    private final AppController controller;
    private final Settings settings;
    private final StatusBar status;
    private final TaskStrip tasks;
    private final Component parent;
    private final Supplier<Palette> palette;
    private final Runnable demoOpened;
    private final ExecutorService linkThread = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "link-control");
        t.setDaemon(true);
        return t;
    });
    private final JComboBox<String> source = new JComboBox<>();
    private final JComboBox<SerialPorts.PortInfo> ports = new JComboBox<>();
    private final JComboBox<String> baud = new JComboBox<>(new String[] {"57600", "19200", "38400", "115200"});
    private final JComboBox<DialectChoice> dialect = new JComboBox<>(DialectChoice.values());
    private final JLabel link = new JLabel("no source");
    private Pending pending = Pending.NONE;
    private SourceStatus lastStatus;
    private BackgroundTask<?> connecting;
    private boolean syncing;

    /**
     * @param initialSource the source given on the command line, or null
     * @param demoOpened    run on the EDT once the demo replays (to load its map)
     */
    SourcePresenter(
            AppController controller,
            Settings settings,
            StatusBar status,
            TaskStrip tasks,
            Component parent,
            Supplier<Palette> palette,
            String initialSource,
            Runnable demoOpened) {
        this.controller = controller;
        this.settings = settings;
        this.status = status;
        this.tasks = tasks;
        this.parent = parent;
        this.palette = palette;
        this.demoOpened = demoOpened;
        replay = new ReplayControls(() -> controller.sourceInfo().replay());
        connect = UiAction.of("Connect", this::connectOrDisconnect)
                .tip("Connect to the source (a port, a SerialForwarder or a file), or disconnect");
        share = UiAction.toggle("Share", this::share)
                .tip("Share this connection with SerialForwarder clients (read-only, this machine only)");
        openCapture = UiAction.of("Open capture...", this::chooseCapture)
                .ctrl(java.awt.event.KeyEvent.VK_O)
                .tip("Replay a raw capture or a JSON Lines dump");
        openDemo = UiAction.of("Open the demo field test", this::openDemo);
        recordingFolder = UiAction.of("Recording folder...", this::chooseRecordingFolder);
        refreshPorts = UiAction.of("\u27F3", this::refreshPorts).tip("Refresh the port list");
        source.setEditable(true);
        source.setName("source");
        source.setToolTipText("serial@PORT:BAUD, sf@HOST:PORT, or a capture / JSON Lines file");
        source.setPrototypeDisplayValue("serial@/dev/ttyUSB0:57600");
        if (!settings.lastSource().isEmpty()) {
            source.addItem(settings.lastSource());
        }
        source.setSelectedItem(initialSource != null ? initialSource : settings.lastSource());
        ports.setName("ports");
        ports.setPrototypeDisplayValue(new SerialPorts.PortInfo("/dev/ttyUSB0", "FT232R", ""));
        ports.setToolTipText("Serial ports with their descriptions; pick one to use it");
        ports.setRenderer(MainWindow.cells((JLabel c, Object v, boolean sel) ->
                c.setText(v instanceof SerialPorts.PortInfo p ? p.label() : "no serial port")));
        ports.addActionListener(
                e -> { // EDT
                    if (!syncing && ports.getSelectedItem() instanceof SerialPorts.PortInfo p) {
                        source.setSelectedItem("serial@" + p.path() + ":" + baudValue());
                    }
                });
        baud.setEditable(true);
        baud.setName("baud");
        baud.setSelectedItem(Integer.toString(settings.baud()));
        baud.setPrototypeDisplayValue("115200");
        baud.addActionListener(
                e -> { // EDT
                    Object s = source.getSelectedItem();
                    if (s instanceof String str && str.startsWith("serial@")) {
                        int colon = str.lastIndexOf(':');
                        String port = colon > "serial@".length()
                                ? str.substring("serial@".length(), colon)
                                : str.substring(7);
                        source.setSelectedItem("serial@" + port + ":" + baudValue());
                    }
                });
        dialect.setName("dialect");
        dialect.setToolTipText("Framing: auto accepts TinyOS 1.x and 2.x frame by frame");
        dialect.addActionListener(e -> controller.setDialect((DialectChoice) dialect.getSelectedItem())); // EDT
        link.setName("link");
        refreshPorts();
        updateControls();
    }

    /**
     * Three groups that wrap as whole groups when the window is narrow (two rows at 1366 or 1440 px, so
     * the seek bar and the position never leave the screen): source, port, baud, dialect | Connect,
     * link state, Share | Open capture and the replay controls.
     */
    void addTo(JToolBar bar) {
        bar.setLayout(new WrapLayout(FlowLayout.LEFT, 6, 1));
        JLabel baudLabel = new JLabel("Baud");
        baudLabel.setLabelFor(baud);
        bar.add(group(
                new JLabel("Source"), source, ports, toolButton(new JButton(refreshPorts)), baudLabel, baud, dialect));
        bar.add(group(
                toolButton(UiAction.named(new JButton(connect), "connect")),
                link,
                toolButton(UiAction.named(new JToggleButton(share), "share"))));
        JPanel replayGroup = group(toolButton(UiAction.named(new JButton(openCapture), "openCapture")));
        replay.addTo(replayGroup);
        bar.add(replayGroup);
        // the rows' height depends on the width: lay out again when the window is resized
        bar.addComponentListener(new java.awt.event.ComponentAdapter() {
            /** Called on the EDT. */
            @Override
            public void componentResized(java.awt.event.ComponentEvent e) {
                if (bar.getPreferredSize().height != bar.getHeight()) {
                    bar.revalidate();
                }
            }
        });
    }

    /** A row of toolbar controls that stays together when the toolbar wraps. */
    static JPanel group(java.awt.Component... cs) {
        JPanel p = new JPanel(new FlowLayout(FlowLayout.LEFT, 5, 2));
        p.setOpaque(false);
        for (java.awt.Component c : cs) {
            p.add(c);
        }
        return p;
    }

    /** Drawn flat like a toolbar's own buttons (a group panel sits between them and the toolbar). */
    static <B extends javax.swing.AbstractButton> B toolButton(B b) {
        b.putClientProperty("JButton.buttonType", "toolBarButton");
        b.setFocusable(false);
        return b;
    }

    private int baudValue() {
        Object v = baud.getEditor().getItem();
        try {
            int b = Integer.parseInt(Objects.toString(v, "").trim());
            if (b > 0) {
                return b;
            }
        } catch (NumberFormatException e) {
            // fall through
        }
        status.warn("baud '" + v + "' is not a positive number; using " + Settings.DEFAULT_BAUD);
        return Settings.DEFAULT_BAUD;
    }

    /** Lists the serial ports off the EDT (jSerialComm enumerates devices, and loads its library once). */
    void refreshPorts() {
        new BackgroundTask<List<SerialPorts.PortInfo>>("Listing serial ports", p -> SerialPorts.list())
                .onSuccess(list -> {
                    syncing = true;
                    try {
                        ports.removeAllItems();
                        for (SerialPorts.PortInfo p : list) {
                            ports.addItem(p);
                        }
                        ports.setSelectedIndex(-1);
                    } finally {
                        syncing = false;
                    }
                })
                .onFailure(e -> status.warn("cannot list the serial ports: " + e.getMessage()))
                .start(null);
    }

    private void connectOrDisconnect() {
        switch (pending) {
            case CONNECTING -> connecting.cancelTask();
            case DISCONNECTING -> {}
            default -> {
                if (controller.sourceInfo().live()) {
                    disconnect();
                } else {
                    connectToSource();
                }
            }
        }
    }

    /** Connects to what the source field names: a live link (on the link thread), or a file to replay. */
    void connectToSource() {
        if (pending != Pending.NONE) {
            return;
        }
        String text = Objects.toString(source.getEditor().getItem(), "").trim();
        SourceSpec spec;
        ByteSource s;
        try {
            spec = SourceSpec.parse(text);
            if (spec instanceof SourceSpec.Replay r) {
                openCapture(r.path());
                return;
            }
            s = Sources.live().open(spec); // builds the source; it opens in start()
        } catch (IOException | IllegalArgumentException e) {
            status.error("cannot connect: " + e.getMessage());
            return;
        }
        int b = baudValue();
        pending = Pending.CONNECTING;
        status.info("connecting to " + s.describe() + "...");
        connecting = new BackgroundTask<ByteSource>("Connecting to " + s.describe(), p -> {
                    controller.connect(s);
                    return s;
                })
                .interruptible(false)
                .onSuccess(x -> {
                    pending = Pending.NONE;
                    settings.setLastSource(spec.text());
                    settings.setBaud(b);
                    status.info("connected to " + s.describe() + recordingNote());
                    updateControls();
                })
                .onFailure(e -> {
                    pending = Pending.NONE;
                    status.error("cannot connect: " + e.getMessage());
                    updateControls();
                })
                .onCancel(() -> {
                    pending = Pending.NONE;
                    status.info("connecting to " + s.describe() + " cancelled");
                    updateControls();
                })
                .onLateResult(x -> controller.stop()) // the link opened after Cancel: close it again
                .start(tasks, linkThread);
        updateControls();
    }

    /** Closes the live link and its recording, on the link thread. */
    void disconnect() {
        pending = Pending.DISCONNECTING;
        updateControls();
        new BackgroundTask<Void>("Disconnecting", p -> {
                    controller.stop();
                    return null;
                })
                .interruptible(false)
                .cancellable(false)
                .onSuccess(x -> status.info(
                        "disconnected from " + controller.sourceInfo().description()
                                + (controller.sourceInfo().recordingFolder() != null
                                        ? "; recording closed: "
                                                + controller.sourceInfo().recordingFolder()
                                        : "")))
                .onFailure(e -> status.error("disconnect: " + e.getMessage()))
                .addDone(() -> {
                    pending = Pending.NONE;
                    updateControls();
                })
                .start(tasks, linkThread);
    }

    private void share(boolean on) {
        share.setEnabled(false);
        new BackgroundTask<String>(
                        on ? "Sharing the link" : "Ending the share",
                        p -> controller.share(on, m -> SwingUtilities.invokeLater(() -> status.info("share: " + m))))
                .interruptible(false)
                .onSuccess(status::info)
                .onFailure(e -> status.error("cannot share: " + e.getMessage()))
                .addDone(this::updateControls)
                .start(tasks, linkThread);
    }

    private void chooseCapture() {
        Path last = settings.lastSource().startsWith("file:")
                ? Path.of(settings.lastSource().substring(5)).getParent()
                : null;
        JFileChooser fc = new JFileChooser(last == null ? null : last.toFile());
        fc.setDialogTitle("Open a capture or JSON Lines dump");
        if (fc.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION) {
            openCapture(fc.getSelectedFile().toPath());
        }
    }

    private void chooseRecordingFolder() {
        JFileChooser fc = new JFileChooser(settings.recordingBase().toFile());
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (fc.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION) {
            setRecordingBase(fc.getSelectedFile().toPath());
        }
    }

    /**
     * The folder the next live connection records under (the one running keeps its folder): saved,
     * and in effect from the next Connect, without a restart.
     */
    void setRecordingBase(java.nio.file.Path base) {
        settings.setRecordingBase(base);
        controller.setRecordingBase(base);
        status.info("the next connection records under " + base
                + (controller.sourceInfo().live() ? " (this one keeps its folder)" : ""));
    }

    /** "; recording under BASE (a folder is made with the first byte)". */
    private String recordingNote() {
        java.nio.file.Path base = controller.recordingBase();
        return base == null ? "" : "; recording under " + base + " from the first byte";
    }

    /** Reads a recorded file off the EDT and replays it at the chosen speed. */
    void openCapture(Path file) {
        int b = baudValue();
        status.setMessage("reading " + file.getFileName() + "...");
        new BackgroundTask<Timeline>("Reading " + file.getFileName(), p -> Replays.open(file, b))
                .onSuccess(t -> replay(t, "file:" + file, () -> {}))
                .onFailure(e -> status.error("cannot open: " + e.getMessage()))
                .onCancel(() -> status.setMessage("reading " + file.getFileName() + " cancelled"))
                .start(tasks);
    }

    /** Generates the demo field test in a background worker and replays it at 1x. */
    void openDemo() {
        status.setMessage("no port chosen: generating the demo field test...");
        long now = System.currentTimeMillis() * 1000;
        new BackgroundTask<Timeline>("Generating the demo field test", p -> Demo.timeline(now))
                .onSuccess(t -> replay(t, null, () -> {
                    status.info(Demo.NAME + " (simulated; choose a port or open a capture for real data)");
                    demoOpened.run();
                }))
                .onFailure(e -> status.error("cannot generate the demo: " + e.getMessage()))
                .start(tasks);
    }

    /**
     * Replays {@code timeline} (the previous source is closed on the link thread); {@code sourceText}
     * goes into the source field, {@code then} runs on the EDT once the replay runs.
     */
    void replay(Timeline timeline, String sourceText, Runnable then) {
        double speed = replay.selectedSpeed();
        new BackgroundTask<Void>("Starting the replay", p -> {
                    controller.replay(timeline, speed);
                    return null;
                })
                .interruptible(false)
                .cancellable(false)
                .onSuccess(x -> {
                    replay.started();
                    if (sourceText != null) {
                        source.setSelectedItem(sourceText);
                        settings.setLastSource(sourceText);
                    }
                    status.info("replaying " + timeline.describe());
                    then.run();
                })
                .onFailure(e -> status.error("cannot replay: " + e.getMessage()))
                .addDone(this::updateControls)
                .start(tasks, linkThread);
    }

    /** The Connect action's name, Share and the replay controls after a change of source. */
    void updateControls() {
        AppController.SourceInfo info = controller.sourceInfo();
        connect.setName(
                switch (pending) {
                    case CONNECTING -> "Cancel";
                    case DISCONNECTING -> "Disconnecting...";
                    default -> info.live() ? "Disconnect" : "Connect";
                });
        connect.setEnabled(pending != Pending.DISCONNECTING);
        share.setEnabled(info.live() && pending == Pending.NONE);
        share.setSelected(controller.sharing());
        replay.update();
    }

    /** Called on the EDT with each snapshot: the link state, and its changes in the event log. */
    void onSnapshot(ModelSnapshot s) {
        SourceStatus st = s.status();
        logChange(st);
        Palette p = palette.get();
        if (st == null) {
            link.setText(controller.sourceInfo().description());
            link.setForeground(p.textDim());
            return;
        }
        String text;
        Color c;
        switch (st.state()) {
            case CONNECTED -> {
                text = controller.sourceInfo().live() ? "\u25CF live" : "\u25CF replay";
                c = p.healthy();
            }
            case CONNECTING -> {
                text = "\u25CB connecting";
                c = p.textDim();
            }
            case RECONNECTING -> {
                text = "\u25D0 reconnecting";
                c = p.stop();
            }
            case ENDED -> {
                text = "\u25A0 replay ended";
                c = p.textDim();
            }
            default -> {
                text = "\u25CB " + st.state().name().toLowerCase();
                c = p.end();
            }
        }
        link.setText(text);
        link.setForeground(c);
        link.setToolTipText(st.message());
    }

    /**
     * A link that is lost, back, failed, or a replay that ended says so in the status bar and the event
     * log (the connect and disconnect themselves are logged where they are done).
     */
    private void logChange(SourceStatus st) {
        if (st == null || st.equals(lastStatus)) {
            return;
        }
        SourceStatus before = lastStatus;
        lastStatus = st;
        switch (st.state()) {
            case RECONNECTING -> status.warn(st.message());
            case FAILED -> status.error(st.message());
            case ENDED -> status.info(st.message());
            case CONNECTED -> {
                if (before != null && before.state() == SourceStatus.State.RECONNECTING) {
                    status.info(st.message());
                }
            }
            default -> {
                // connecting and disconnected: the presenter's own connect / disconnect lines say it
            }
        }
    }

    /**
     * Closes the source and its recording on the link thread, then runs {@code then} there too;
     * completes when both are done.
     */
    CompletableFuture<Void> close(Runnable then) {
        replay.stop();
        if (connecting != null) {
            connecting.cancelTask();
        }
        CompletableFuture<Void> done = CompletableFuture.runAsync(
                () -> {
                    controller.close();
                    then.run();
                },
                linkThread);
        linkThread.shutdown();
        return done;
    }
}
