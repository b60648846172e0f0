package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.Font;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.ListSelectionModel;
import org.netconsole.app.io.CompareReportJson;
import org.netconsole.app.io.CompareReportJson.NetMoteBreakdown;
import org.netconsole.app.io.CompareReportJson.Report;
import org.netconsole.app.io.CompareReportJson.Session;
import org.netconsole.app.model.SessionSummary;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.toolkit.ColumnTableModel.Column;
import org.netconsole.toolkit.ListTableModel;

/**
 * The Listener's compare report (what the NavMote downloaded against what reached the PC) as the
 * Data view shows it: one row per session, the selected session's missing ranges, duplicates and
 * mismatched lines, and its per-NetMote breakdown. EDT only.
 */
public final class CompareReportPanel extends JPanel {
    private final JLabel verdict = new JLabel(" ");
    private final JLabel inputs = new JLabel(" ");
    private final ListTableModel<Session> sessions = ListTableModel.of(
            Column.text("NavMote", s -> PacketSummaries.id(s.navmote())),
            Column.of("Session", Long.class, s -> (long) s.session()),
            Column.of("Downloaded", Long.class, Session::downloaded),
            Column.of("Received", Long.class, Session::received),
            Column.of("Missing", Long.class, Session::missingCount),
            Column.of(
                    DataView.DUPLICATED, Long.class, s -> (long) s.duplicates().size()),
            Column.of("Mismatched", Long.class, s -> (long) s.mismatched().size()),
            Column.text("Missing lineSeq", s -> ranges(s.missing(), 6)));
    private final ListTableModel<Map.Entry<Integer, NetMoteBreakdown>> netmotes = ListTableModel.of(
            Column.of("NetMote", Integer.class, Map.Entry::getKey),
            Column.of("Acknowledged", Long.class, e -> e.getValue().acknowledged()),
            Column.of("Exfiltrated", Long.class, e -> e.getValue().exfiltrated()),
            Column.of("Missing", Long.class, e -> e.getValue().missing()),
            Column.text("Missing lineSeq", e -> ranges(e.getValue().missingRanges(), 20)));
    private final JTable sessionTable = new JTable(sessions);
    private final JTable netmoteTable = new JTable(netmotes);
    private final JTextArea details = new JTextArea();
    private Report report;

    public CompareReportPanel() {
        super(new BorderLayout(0, 6));
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        verdict.setName("compareVerdict");
        verdict.setFont(verdict.getFont().deriveFont(Font.BOLD));
        inputs.setName("compareInputs");
        JPanel head = new JPanel(new BorderLayout(0, 2));
        head.add(verdict, BorderLayout.NORTH);
        head.add(inputs, BorderLayout.SOUTH);
        add(head, BorderLayout.NORTH);
        int[] widths = {80, 60, 90, 80, 70, 80, 85, 260};
        for (int i = 0; i < widths.length; i++) {
            sessionTable.getColumnModel().getColumn(i).setPreferredWidth(widths[i]);
        }
        sessionTable.setName("compareSessions");
        Tables.headerTooltip(sessionTable, 5, DataView.DUPLICATED_TIP);
        sessionTable.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        sessionTable.setFillsViewportHeight(true);
        sessionTable.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting()) {
                showSelected();
            }
        });
        netmoteTable.setName("compareNetMotes");
        netmoteTable.setAutoCreateRowSorter(true);
        netmoteTable.setFillsViewportHeight(true);
        details.setName("compareDetails");
        details.setEditable(false);
        details.setLineWrap(true);
        details.setWrapStyleWord(true);
        details.setFont(new Font(Font.MONOSPACED, Font.PLAIN, details.getFont().getSize()));
        details.setBorder(BorderFactory.createEmptyBorder(6, 8, 6, 8));
        JScrollPane ds = new JScrollPane(details);
        ds.setPreferredSize(new java.awt.Dimension(560, 240)); // a mismatch line: two 32-digit hex strings
        JScrollPane ns = new JScrollPane(netmoteTable);
        ns.setPreferredSize(new java.awt.Dimension(470, 240));
        int[] nw = {65, 100, 85, 60, 160};
        for (int i = 0; i < nw.length; i++) {
            netmoteTable.getColumnModel().getColumn(i).setPreferredWidth(nw[i]);
        }
        JSplitPane lower = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, ds, ns);
        lower.setResizeWeight(0.5);
        lower.setBorder(null);
        JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, new JScrollPane(sessionTable), lower);
        split.setResizeWeight(0.4);
        split.setBorder(null);
        add(split, BorderLayout.CENTER);
    }

    /** The report shown, or null before one was opened (the field-test report takes its session). */
    public Report report() {
        return report;
    }

    public void show(Report r) {
        report = r;
        verdict.setText(verdict(r));
        verdict.setForeground(r.anyMissing() ? javax.swing.UIManager.getColor("Actions.Red") : null);
        inputs.setText(String.format(
                "listener %s (%s, %d of %d packets used)  ·  relay %s (%s, %d of %d packets used)",
                r.listener().file(),
                r.listener().format(),
                r.listener().used(),
                r.listener().packets(),
                r.relay().file(),
                r.relay().format(),
                r.relay().used(),
                r.relay().packets()));
        sessions.replace(r.sessions());
        if (!r.sessions().isEmpty()) {
            sessionTable.setRowSelectionInterval(0, 0);
        } else {
            showSelected();
        }
    }

    static String verdict(Report r) {
        var t = r.totals();
        return String.format(
                "%s  ·  %d downloaded, %d received  ·  %d duplicated  ·  %d mismatched  ·  %d session%s",
                t.missing() > 0 ? t.missing() + " lines missing" : "Nothing missing",
                t.downloaded(),
                t.received(),
                t.duplicates(),
                t.mismatched(),
                t.sessions(),
                t.sessions() == 1 ? "" : "s");
    }

    private void showSelected() {
        int v = sessionTable.getSelectedRow();
        if (report == null || v < 0) {
            netmotes.replace(List.of());
            details.setText(report == null ? "" : "No session in this report.");
            return;
        }
        Session s = sessions.row(sessionTable.convertRowIndexToModel(v));
        netmotes.replace(List.copyOf(s.byNetMote().entrySet()));
        details.setText(details(s));
        details.setCaretPosition(0);
    }

    /** The selected session's lines in words, as the Data view's session details read. */
    static String details(Session s) {
        StringBuilder b = new StringBuilder();
        b.append("NavMote ")
                .append(PacketSummaries.id(s.navmote()))
                .append(" session ")
                .append(s.session());
        if (!s.listenerHeard()) {
            b.append("  (only the relay side knows this session)");
        } else if (!s.relayHeard()) {
            b.append("  (nothing of it reached the PC)");
        }
        b.append('\n');
        b.append(String.format(
                "offered      %d, downloaded %d, received %d (%d copies)%n",
                s.offered(), s.downloaded(), s.received(), s.copies()));
        b.append("missing      ")
                .append(count(s.missingCount()))
                .append(ranges(s.missing(), 40))
                .append('\n');
        if (s.missingInferred() > 0) {
            b.append("             ")
                    .append(s.missingInferred())
                    .append(" of them: no ack heard, the NavMote moved on\n");
        }
        if (!s.missingUnattributed().isEmpty()) {
            b.append("unattributed ")
                    .append(ranges(s.missingUnattributed(), 40))
                    .append('\n');
        }
        b.append("duplicated   ").append(list(s.duplicates())).append('\n');
        b.append("mismatched   ").append(list(s.mismatched())).append('\n');
        s.mismatches().stream()
                .limit(20)
                .forEach(m -> b.append(String.format(
                        "  line %d sent %s%n         got  %s from %s%n",
                        m.lineSeq(), m.sent(), String.join(", ", m.received()), m.origins())));
        b.append("unverified   ")
                .append(count(s.unverifiedCount()))
                .append(ranges(s.unverified(), 40))
                .append('\n');
        b.append("unheard      ")
                .append(count(CompareReportJson.total(s.unheard())))
                .append(ranges(s.unheard(), 40))
                .append('\n');
        b.append("not acked    ")
                .append(count(CompareReportJson.total(s.notAcknowledged())))
                .append(ranges(s.notAcknowledged(), 40))
                .append('\n');
        return b.toString();
    }

    private static String count(long n) {
        return n == 0 ? "" : n + (n == 1 ? " line: " : " lines: ");
    }

    private static String ranges(List<SessionSummary.Range> r, int max) {
        return DataView.ranges(r, max);
    }

    private static String list(List<Long> v) {
        if (v.isEmpty()) {
            return "none";
        }
        return count(v.size())
                + v.stream().limit(60).map(String::valueOf).collect(Collectors.joining(", "))
                + (v.size() > 60 ? ", ..." : "");
    }

    JTable sessionTable() {
        return sessionTable;
    }

    JTable netmoteTable() {
        return netmoteTable;
    }

    String detailsText() {
        return details.getText();
    }

    String verdictText() {
        return verdict.getText();
    }

    String inputsText() {
        return inputs.getText();
    }
}
