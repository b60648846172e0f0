package org.netconsole.listener.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.TreeSet;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JTable;
import javax.swing.JToolBar;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import javax.swing.Timer;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.link.heard.DumpTracker;
import org.netconsole.link.heard.SessionStats;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.link.replay.ReplaySource;
import org.netconsole.link.replay.Replays;
import org.netconsole.link.source.SerialPorts;
import org.netconsole.link.source.SourceSpec;
import org.netconsole.link.source.Sources;
import org.netconsole.listener.ListenerLink;
import org.netconsole.listener.map.Deployment;
import org.netconsole.maps.GeoMap;

/**
 * The Listener window: source picker (the same spec strings as NetConsole), live packet list,
 * per-session dump statistics, the NetMote map with controls, and the compare report. The reader
 * thread only feeds the tracker and the packet queue; a 5 Hz Swing timer moves snapshots to the
 * views, so nothing repaints unless data moved. EDT only, except where noted.
 */
public final class ListenerFrame extends JFrame {
    private static final int REFRESH_MS = 200;

    private final Path recordBase;
    private final JComboBox<String> source = new JComboBox<>();
    private final JButton connect = new JButton("Connect");
    private final JLabel statusDot = new JLabel("\u25CF");
    private final JLabel statusText = new JLabel("not connected");
    private final JLabel recording = new JLabel("not recording");
    private final JLabel counters = new JLabel(" ");
    private final PacketTableModel packets = new PacketTableModel();
    private final SessionTableModel sessions = new SessionTableModel();
    private final NetMoteMap map;
    private final ControlPanel controls;
    private final ComparePanel compare = new ComparePanel();
    private final JTabbedPane tabs = new JTabbedPane();
    private final SessionStrip strip = new SessionStrip();
    private int selectedSession = -1;
    private volatile ListenerLink link;
    private DumpTracker tracker = new DumpTracker();
    private long shownChanges = -1;
    private boolean exitOnClose;

    public ListenerFrame(Deployment deployment, GeoMap geoMap, Path recordBase) {
        super("NetConsole Listener");
        this.recordBase = recordBase;
        this.map = new NetMoteMap(deployment, geoMap);
        this.controls = new ControlPanel(() -> link);
        setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
        addWindowListener(new java.awt.event.WindowAdapter() {
            @Override
            public void windowClosed(java.awt.event.WindowEvent e) {
                // the recorder has written every packet already; its close syncs it, off the EDT, before an exit
                disconnect(exitOnClose ? () -> System.exit(0) : null);
            }
        });

        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        bar.add(new JLabel("Source "));
        source.setEditable(true);
        source.setPrototypeDisplayValue("serial@/dev/ttyUSB0:57600 - FT232R USB UART (0403:6001)");
        source.setToolTipText("serial@PORT[:BAUD], sf@HOST[:PORT], or a capture / JSON Lines file");
        refreshPorts();
        bar.add(source);
        JButton refresh = new JButton("\u21BB");
        refresh.setToolTipText("Look for serial ports again");
        refresh.addActionListener(e -> refreshPorts());
        bar.add(refresh);
        bar.addSeparator();
        connect.addActionListener(e -> {
            if (link == null) {
                connect(specOf(String.valueOf(source.getEditor().getItem())));
            } else {
                disconnect();
            }
        });
        bar.add(connect);
        JButton open = new JButton("Open capture\u2026");
        open.addActionListener(e -> openCapture());
        bar.add(open);
        bar.addSeparator();
        statusDot.setForeground(Color.GRAY);
        bar.add(statusDot);
        bar.add(new JLabel(" "));
        bar.add(statusText);

        JTable packetTable = new JTable(packets);
        packetTable.setAutoResizeMode(JTable.AUTO_RESIZE_LAST_COLUMN);
        packetTable.getColumnModel().getColumn(0).setPreferredWidth(60);
        packetTable.getColumnModel().getColumn(1).setPreferredWidth(80);
        packetTable.getColumnModel().getColumn(2).setPreferredWidth(120);
        packetTable.getColumnModel().getColumn(3).setPreferredWidth(80);
        packetTable.getColumnModel().getColumn(4).setPreferredWidth(700);
        JTable sessionTable = new JTable(sessions);
        sessionTable.getColumnModel().getColumn(8).setPreferredWidth(360);
        sessionTable.setSelectionMode(javax.swing.ListSelectionModel.SINGLE_SELECTION);
        sessionTable.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting()) {
                selectedSession = sessionTable.getSelectedRow();
                shownChanges = -1;
            }
        });
        for (int c = 2; c <= 7; c++) {
            sessionTable.getColumnModel().getColumn(c).setPreferredWidth(110);
        }
        JScrollPane sessionScroll = new JScrollPane(sessionTable);
        sessionScroll.setPreferredSize(new Dimension(800, 170));
        strip.setPreferredSize(new Dimension(800, 320));
        sessionScroll.setBorder(BorderFactory.createTitledBorder("NavMote sessions heard"));
        JPanel stripPanel = new JPanel(new BorderLayout());
        stripPanel.setBorder(BorderFactory.createTitledBorder("Lines of the selected session"));
        stripPanel.add(strip, BorderLayout.CENTER);
        JSplitPane sessionsView = new JSplitPane(JSplitPane.VERTICAL_SPLIT, sessionScroll, stripPanel);
        sessionsView.setResizeWeight(0.35);

        JSplitPane netmotes = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, map, controls);
        netmotes.setResizeWeight(1.0);
        map.onSelect(id -> controls.select(id, map.activity(id)));

        tabs.addTab("Packets", new JScrollPane(packetTable));
        tabs.addTab("Dump sessions", sessionsView);
        tabs.addTab("NetMotes", netmotes);
        tabs.addTab("Compare", compare);
        tabs.addChangeListener(e -> shownChanges = -1);

        JPanel status = new JPanel(new FlowLayout(FlowLayout.LEFT, 14, 3));
        status.setBorder(BorderFactory.createMatteBorder(1, 0, 0, 0, new Color(0, 0, 0, 40)));
        status.add(recording);
        status.add(counters);

        getContentPane().add(bar, BorderLayout.NORTH);
        getContentPane().add(tabs, BorderLayout.CENTER);
        getContentPane().add(status, BorderLayout.SOUTH);
        setPreferredSize(new Dimension(1280, 800));
        pack();
        new Timer(REFRESH_MS, e -> refresh()).start();
    }

    private void refreshPorts() {
        Object typed = source.getEditor().getItem();
        source.removeAllItems();
        for (SerialPorts.PortInfo p : SerialPorts.list()) {
            source.addItem("serial@" + p.path() + ":" + SourceSpec.DEFAULT_BAUD + " - " + p.description());
        }
        if (typed != null && !typed.toString().isBlank()) {
            source.getEditor().setItem(typed);
        }
    }

    /** The spec part of a picker entry ("serial@/dev/ttyUSB0:57600 - FT232R" -> "serial@/dev/ttyUSB0:57600"). */
    static String specOf(String entry) {
        int dash = entry.indexOf(" - ");
        return (dash > 0 ? entry.substring(0, dash) : entry).strip();
    }

    private void openCapture() {
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle("Open a listener capture or JSON Lines dump");
        if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            connect("file:" + fc.getSelectedFile().getPath());
        }
    }

    /** Opens and starts a source (off the EDT: a serial port can take a moment); live sources are recorded. */
    public void connect(String spec) {
        // the link closes first (a serial port is free again only then), off the EDT
        disconnect(() -> open(spec));
    }

    private void open(String spec) {
        SourceSpec parsed;
        try {
            parsed = SourceSpec.parse(spec);
        } catch (IllegalArgumentException e) {
            showStatus(SourceStatus.State.FAILED, e.getMessage());
            return;
        }
        source.getEditor().setItem(parsed.text());
        tracker = new DumpTracker();
        shownChanges = -1;
        packets.clear();
        DumpTracker t = tracker;
        connect.setEnabled(false);
        showStatus(SourceStatus.State.CONNECTING, "opening " + parsed.text());
        new SwingWorker<ListenerLink, Void>() {
            @Override
            protected ListenerLink doInBackground() throws Exception {
                ByteSource src = Sources.withReplay(p ->
                                new ReplaySource(Replays.open(p, SourceSpec.DEFAULT_BAUD), ReplaySource.FULL_SPEED))
                        .open(parsed);
                SessionRecorder rec =
                        parsed instanceof SourceSpec.Replay ? null : SessionRecorder.inNewFolder(recordBase);
                ListenerLink l = new ListenerLink(src, rec, t);
                l.addPacketListener(packets::offer);
                l.addStatusListener(s -> SwingUtilities.invokeLater(() -> showStatus(s.state(), s.message())));
                try {
                    l.start();
                } catch (IOException | RuntimeException e) {
                    l.close();
                    throw e;
                }
                return l;
            }

            @Override
            protected void done() {
                connect.setEnabled(true);
                try {
                    link = get();
                    connect.setText("Disconnect");
                    tabs.requestFocusInWindow();
                    recording.setText(
                            link.recorder() == null
                                    ? "replay (not recorded again)"
                                    : "rec: " + link.recorder().folder());
                    if (link.status() == null) {
                        showStatus(SourceStatus.State.CONNECTED, link.source().describe());
                    }
                } catch (java.util.concurrent.ExecutionException e) {
                    showStatus(SourceStatus.State.FAILED, e.getCause().getMessage());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    public void disconnect() {
        disconnect(null);
    }

    /**
     * Closes the link on a worker thread (joining its reader and syncing the recording can take longer than
     * the EDT may wait), then runs {@code then} on the EDT; EDT only.
     */
    private void disconnect(Runnable then) {
        ListenerLink l = link;
        link = null;
        if (l == null) {
            if (then != null) {
                then.run();
            }
            return;
        }
        connect.setText("Connect");
        connect.setEnabled(false);
        showStatus(
                SourceStatus.State.DISCONNECTED,
                "disconnecting from " + l.source().describe());
        new SwingWorker<Void, Void>() {
            @Override
            protected Void doInBackground() {
                l.close();
                return null;
            }

            @Override
            protected void done() {
                connect.setEnabled(true);
                showStatus(
                        SourceStatus.State.DISCONNECTED,
                        "disconnected from " + l.source().describe());
                if (then != null) {
                    then.run();
                }
            }
        }.execute();
    }

    private void showStatus(SourceStatus.State s, String message) {
        statusText.setText(message);
        statusDot.setForeground(
                switch (s) {
                    case CONNECTED -> new Color(0x1E8449);
                    case CONNECTING, RECONNECTING -> new Color(0xD68910);
                    case FAILED -> new Color(0xC0392B);
                    default -> Color.GRAY;
                });
    }

    /** EDT: whether the views show everything collected so far (a test waits on it before a picture). */
    boolean viewsCurrent() {
        return shownChanges == tracker.changes() && packets.drained();
    }

    /** Timer tick on the EDT: moves what the reader thread collected into the views. */
    private void refresh() {
        packets.drain();
        DumpTracker t = tracker;
        long ch = t.changes();
        if (ch != shownChanges) {
            List<SessionStats> st = t.sessionStats();
            int keep = selectedSession;
            sessions.set(st);
            if (!st.isEmpty()) {
                int row = keep >= 0 && keep < st.size() ? keep : 0;
                JTable table = findSessionTable();
                if (table != null && table.getSelectedRow() != row) {
                    table.setRowSelectionInterval(row, row);
                }
                SessionStats sel = st.get(row);
                if (tabs.getSelectedIndex() == 1) {
                    // the per-line view costs a copy of the session's lines: only while it is visible
                    strip.set(
                            String.format(
                                    "NavMote %s session %d: %,d lines offered, %,d acknowledged",
                                    org.netconsole.link.dump.PacketSummaries.id(
                                            sel.key().navmote()),
                                    sel.key().session(),
                                    sel.offered(),
                                    sel.acknowledged()),
                            t.lines().get(sel.key()));
                }
            }
            map.setNodes(t.netmotes());
            if (map.selected() >= 0) {
                controls.select(map.selected(), map.activity(map.selected()));
            }
            controls.setNavMotes(List.copyOf(
                    new TreeSet<>(st.stream().map(s -> s.key().navmote()).toList())));
            // last: re-selecting the session row above resets it (the selection listener), and every
            // tick would rebuild the views again
            shownChanges = ch;
        }
        ListenerLink l = link;
        if (l != null) {
            DecoderCounters c = l.counters();
            long offered = 0;
            long acked = 0;
            for (SessionStats s : sessions()) {
                offered += s.offered();
                acked += s.acknowledged();
            }
            counters.setText(String.format(
                    "%,d bytes  |  %,d packets  |  CRC errors %d  |  lines offered %,d, acknowledged %,d",
                    c.bytes(), t.packets(), c.crcErrors(), offered, acked));
            if (l.recorder() != null) {
                // a recording that failed once stays marked: its hole is permanent
                org.netconsole.link.record.RecorderHealth h = l.recorder().health();
                recording.setText(h.ok() ? "rec: " + l.recorder().folder() : h.line());
                recording.setForeground(
                        h.ok()
                                ? null
                                : h.state() == org.netconsole.link.record.RecorderHealth.State.FAILING
                                        ? new Color(0xC62828)
                                        : new Color(0xB26A00));
            }
        }
    }

    private JTable findSessionTable() {
        java.awt.Component c = tabs.getComponentAt(1);
        return c instanceof JSplitPane sp
                        && sp.getTopComponent() instanceof JScrollPane scroll
                        && scroll.getViewport().getView() instanceof JTable table
                ? table
                : null;
    }

    private List<SessionStats> sessions() {
        return tracker.sessionStats();
    }

    /** The application's main window ends the JVM when it closes (tests keep it alive). */
    public void exitOnClose() {
        exitOnClose = true;
    }

    // for tests and screenshots
    public JTabbedPane tabs() {
        return tabs;
    }

    public ComparePanel comparePanel() {
        return compare;
    }

    public void selectNetMote(int id) {
        map.select(id);
    }

    public DumpTracker tracker() {
        return tracker;
    }

    public ListenerLink link() {
        return link;
    }

    public ControlPanel controlPanel() {
        return controls;
    }
}
