package org.netconsole.listener.gui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.time.LocalTime;
import java.time.format.DateTimeFormatter;
import java.util.List;
import java.util.function.Supplier;
import javax.swing.BorderFactory;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSpinner;
import javax.swing.JTextArea;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;
import org.netconsole.core.msg.Message;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.link.heard.NetMoteActivity;
import org.netconsole.listener.ListenerLink;
import org.netconsole.listener.control.ControlOutcome;
import org.netconsole.listener.control.ControlRequest;
import org.netconsole.listener.control.PaPower;

/**
 * The controls beside the NetMote map: restart, RF power, telemetry interval for the selected
 * NetMote or all (a broadcast asks first), NAV_RESET of a NavMote, and a log of every CONTROL_ACK.
 * EDT only; outcomes arrive on the control thread and are moved to the EDT.
 */
final class ControlPanel extends JPanel {
    private static final DateTimeFormatter HMS = DateTimeFormatter.ofPattern("HH:mm:ss");

    private final Supplier<ListenerLink> link;
    private final JLabel target = new JLabel("no NetMote selected");
    private final JLabel detail = new JLabel(" ");
    private final JCheckBox all = new JCheckBox("All NetMotes (broadcast 0xFFFF)");
    private final JComboBox<PaPower.Setting> power =
            new JComboBox<>(PaPower.AT_433_MHZ.toArray(new PaPower.Setting[0]));
    private final JSpinner interval = new JSpinner(new SpinnerNumberModel(10, 1, 255, 1));
    private final JComboBox<String> navmote = new JComboBox<>();
    private final JSpinner startE = new JSpinner(new SpinnerNumberModel(0.0, -3276.7, 3276.7, 0.5));
    private final JSpinner startN = new JSpinner(new SpinnerNumberModel(0.0, -3276.7, 3276.7, 0.5));
    private final JTextArea log = new JTextArea(8, 30);
    private int selected = -1;

    ControlPanel(Supplier<ListenerLink> link) {
        super(new BorderLayout(0, 8));
        this.link = link;
        setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
        power.setSelectedItem(PaPower.forRegister(0x0F).orElseThrow());
        JPanel form = new JPanel(new GridBagLayout());
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(3, 3, 3, 3);
        c.anchor = GridBagConstraints.WEST;
        c.fill = GridBagConstraints.HORIZONTAL;
        int y = 0;
        target.setFont(
                target.getFont().deriveFont(java.awt.Font.BOLD, target.getFont().getSize2D() + 2f));
        add(form, c, 0, y++, 3, target);
        add(form, c, 0, y++, 3, detail);
        add(form, c, 0, y++, 3, all);
        JButton restart = new JButton("Restart");
        restart.addActionListener(e -> sendToTarget(ControlRequest::restart));
        add(form, c, 0, y, 1, new JLabel("Restart"));
        add(form, c, 2, y++, 1, restart);
        JButton setPower = new JButton("Set");
        setPower.addActionListener(e ->
                sendToTarget(t -> ControlRequest.rfPower(t, ((PaPower.Setting) power.getSelectedItem()).paPow())));
        add(form, c, 0, y, 1, new JLabel("RF power (433 MHz)"));
        add(form, c, 1, y, 1, power);
        add(form, c, 2, y++, 1, setPower);
        JButton setInterval = new JButton("Set");
        setInterval.addActionListener(
                e -> sendToTarget(t -> ControlRequest.telemetryInterval(t, (Integer) interval.getValue())));
        add(form, c, 0, y, 1, new JLabel("Telemetry interval (s)"));
        add(form, c, 1, y, 1, interval);
        add(form, c, 2, y++, 1, setInterval);
        add(form, c, 0, y++, 3, new javax.swing.JSeparator());
        add(form, c, 0, y, 1, new JLabel("NAV_RESET NavMote"));
        navmote.setEditable(true);
        add(form, c, 1, y++, 2, navmote);
        add(form, c, 0, y, 1, new JLabel("start east / north (m)"));
        JPanel start = new JPanel(new java.awt.GridLayout(1, 2, 4, 0));
        start.add(startE);
        start.add(startN);
        add(form, c, 1, y, 1, start);
        JButton reset = new JButton("Reset");
        reset.addActionListener(e -> navReset());
        add(form, c, 2, y++, 1, reset);
        add(form, new JPanel(), c, y);
        add(form, BorderLayout.NORTH);
        log.setEditable(false);
        log.setLineWrap(true);
        log.setWrapStyleWord(true);
        JScrollPane sp = new JScrollPane(log);
        sp.setBorder(BorderFactory.createTitledBorder("Commands and CONTROL_ACKs"));
        add(sp, BorderLayout.CENTER);
        setPreferredSize(new Dimension(380, 480));
        select(-1, null);
    }

    private static void add(JPanel p, GridBagConstraints c, int x, int y, int w, Component comp) {
        c.gridx = x;
        c.gridy = y;
        c.gridwidth = w;
        c.weightx = x == 1 ? 1 : 0;
        p.add(comp, c);
    }

    private static void add(JPanel p, Component filler, GridBagConstraints c, int y) {
        c.gridx = 0;
        c.gridy = y;
        c.weighty = 1;
        p.add(filler, c);
        c.weighty = 0;
    }

    void select(int id, NetMoteActivity a) {
        selected = id;
        if (id < 0) {
            target.setText("No NetMote selected");
            detail.setText("Click a NetMote on the map, or tick All NetMotes.");
        } else {
            target.setText("NetMote " + id);
            detail.setText(String.format(
                    "<html>grid col %d, row %d  |  RF %s<br>%s</html>",
                    id / 100,
                    id % 100,
                    a == null ? "unknown" : PaPower.describe(a.rfPower()),
                    a == null ? "not heard yet" : "last heard " + when(a) + ": " + a.lastActivity()));
        }
    }

    /** Wall-clock time for live data; the byte offset for a capture, which carries no time. */
    static String when(NetMoteActivity a) {
        if (a.lastHeardMicros() > 0) {
            return java.time.Instant.ofEpochMilli(a.lastHeardMicros() / 1000)
                    .atZone(java.time.ZoneId.systemDefault())
                    .toLocalTime()
                    .format(HMS);
        }
        return String.format("at byte %,d", a.lastOffset());
    }

    void setNavMotes(List<Integer> ids) {
        Object cur = navmote.getEditor().getItem();
        DefaultComboBoxModel<String> m = new DefaultComboBoxModel<>();
        for (int id : ids) {
            m.addElement(PacketSummaries.id(id));
        }
        if (m.getSize() != navmote.getModel().getSize()) {
            navmote.setModel(m);
            if (cur != null && !cur.toString().isBlank()) {
                navmote.getEditor().setItem(cur);
            }
        }
    }

    private void sendToTarget(java.util.function.IntFunction<ControlRequest> make) {
        int t = all.isSelected() ? ControlRequest.BROADCAST : selected;
        if (t < 0) {
            append("Select a NetMote on the map first (or tick All NetMotes).");
            return;
        }
        send(make.apply(t));
    }

    private void navReset() {
        String s = String.valueOf(navmote.getEditor().getItem()).strip().toLowerCase(java.util.Locale.ROOT);
        int id;
        try {
            id = s.startsWith("0x") ? Integer.parseInt(s.substring(2), 16) : Integer.parseInt(s, 16);
        } catch (NumberFormatException e) {
            append("NAV_RESET needs a NavMote address such as 0x8001.");
            return;
        }
        try {
            send(ControlRequest.navReset(id, (int) Math.round((Double) startE.getValue() * 10), (int)
                    Math.round((Double) startN.getValue() * 10)));
        } catch (IllegalArgumentException e) {
            append(e.getMessage());
        }
    }

    void send(ControlRequest r) {
        ListenerLink l = link.get();
        if (l == null) {
            append("Not connected: connect to the sniffer's base station first.");
            return;
        }
        if (r.isBroadcast()) {
            int ok = JOptionPane.showConfirmDialog(
                    this,
                    "Send " + r.describe() + "?\nEvery mote that hears it will act on it.",
                    "Broadcast command",
                    JOptionPane.OK_CANCEL_OPTION,
                    JOptionPane.WARNING_MESSAGE);
            if (ok != JOptionPane.OK_OPTION) {
                append("Cancelled: " + r.describe());
                return;
            }
        }
        append("Sending " + r.describe() + " ...");
        l.control()
                .send(r)
                .whenComplete((o, ex) -> SwingUtilities.invokeLater(() -> {
                    if (ex != null) {
                        append("  failed: " + ex.getMessage());
                        return;
                    }
                    report(l, o);
                }));
    }

    private void report(ListenerLink l, ControlOutcome o) {
        StringBuilder b = new StringBuilder(String.format(
                "  seq %d: %s, %d frame%s",
                o.seq(),
                o.linkAcked() ? "base station ack" : "no base station ack",
                o.attempts(),
                o.attempts() == 1 ? "" : "s"));
        for (Message.ControlAck a : o.acks()) {
            b.append(String.format(
                    "%n  CONTROL_ACK from %s: %s", PacketSummaries.id(a.node()), ControlOutcome.status(a.status())));
            if (o.request().command() == Message.Control.SET_RF_POWER && a.status() == Message.ControlAck.OK) {
                l.tracker().noteRfPower(a.node(), o.request().arg());
            }
        }
        if (o.error() != null) {
            b.append("\n  ").append(o.error());
        }
        b.append(o.ok() ? "\n  done" : "\n  FAILED");
        append(b.toString());
    }

    void append(String s) {
        log.append(LocalTime.now().format(HMS) + "  " + s + "\n");
        log.setCaretPosition(log.getDocument().getLength());
    }
}
