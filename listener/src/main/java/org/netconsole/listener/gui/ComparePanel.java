package org.netconsole.listener.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.stream.Collectors;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.JTextField;
import javax.swing.ListSelectionModel;
import javax.swing.SwingWorker;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.link.compare.Compare;
import org.netconsole.link.compare.CompareReport;
import org.netconsole.link.compare.SessionComparison;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.toolkit.ColumnTableModel.Column;
import org.netconsole.toolkit.ListTableModel;

/**
 * The compare report (the paper's diagnostic) as a panel: pick the listener's and the RelayMote's
 * recordings, compare off the EDT, then one row per session and the details of the selected one.
 */
final class ComparePanel extends JPanel {
    private final JTextField listenerFile = new JTextField(40);
    private final JTextField relayFile = new JTextField(40);
    private final JLabel verdict = new JLabel(" ");
    private final ListTableModel<SessionComparison> sessions = sessionsModel();
    private final JTable table = new JTable(sessions);
    private final ListTableModel<Map.Entry<Integer, SessionComparison.NetMoteBreakdown>> netmotes = netMotesModel();
    private final JTextArea details = new JTextArea();
    private final JButton run = new JButton("Compare");

    ComparePanel() {
        super(new BorderLayout(0, 8));
        setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
        JPanel files = new JPanel(new GridBagLayout());
        GridBagConstraints c = new GridBagConstraints();
        c.insets = new Insets(3, 3, 3, 3);
        c.fill = GridBagConstraints.HORIZONTAL;
        row(files, c, 0, "Listener recording (what the NavMote sent)", listenerFile);
        row(files, c, 1, "RelayMote recording (what reached the PC)", relayFile);
        JPanel actions = new JPanel(new FlowLayout(FlowLayout.LEFT, 0, 0));
        actions.add(run);
        actions.add(javax.swing.Box.createHorizontalStrut(12));
        verdict.setFont(verdict.getFont().deriveFont(java.awt.Font.BOLD));
        actions.add(verdict);
        c.gridx = 1;
        c.gridy = 2;
        c.gridwidth = 2;
        files.add(actions, c);
        add(files, BorderLayout.NORTH);
        run.addActionListener(e -> compare(
                Path.of(listenerFile.getText().strip()),
                Path.of(relayFile.getText().strip())));

        table.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        table.setAutoCreateRowSorter(true);
        table.getSelectionModel().addListSelectionListener(e -> showSelected());
        JTable nm = new JTable(netmotes);
        details.setEditable(false);
        details.setLineWrap(true);
        details.setWrapStyleWord(true);
        JScrollPane nmScroll = new JScrollPane(nm);
        nmScroll.setBorder(BorderFactory.createTitledBorder("Where the lines were stored (per NetMote)"));
        JScrollPane detailScroll = new JScrollPane(details);
        detailScroll.setBorder(BorderFactory.createTitledBorder("Lines"));
        JSplitPane bottom = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, nmScroll, detailScroll);
        bottom.setResizeWeight(0.45);
        JScrollPane top = new JScrollPane(table);
        top.setBorder(BorderFactory.createTitledBorder("Sessions"));
        JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, top, bottom);
        split.setResizeWeight(0.3);
        nm.getColumnModel().getColumn(4).setPreferredWidth(180);
        add(split, BorderLayout.CENTER);
    }

    private void row(JPanel p, GridBagConstraints c, int y, String label, JTextField field) {
        c.gridy = y;
        c.gridx = 0;
        c.weightx = 0;
        p.add(new JLabel(label), c);
        c.gridx = 1;
        c.weightx = 1;
        p.add(field, c);
        c.gridx = 2;
        c.weightx = 0;
        JButton browse = new JButton("Browse\u2026");
        browse.addActionListener(e -> {
            JFileChooser fc = new JFileChooser(
                    field.getText().isBlank() ? null : Path.of(field.getText()).toFile());
            if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
                field.setText(fc.getSelectedFile().getPath());
            }
        });
        p.add(browse, c);
    }

    /** Runs the compare off the EDT; the result lands in the tables. */
    void compare(Path listener, Path relay) {
        listenerFile.setText(listener.toString());
        relayFile.setText(relay.toString());
        run.setEnabled(false);
        verdict.setText("comparing\u2026");
        new SwingWorker<CompareReport, Void>() {
            @Override
            protected CompareReport doInBackground() throws Exception {
                return Compare.standard().run(listener, relay);
            }

            @Override
            protected void done() {
                run.setEnabled(true);
                try {
                    show(get());
                } catch (ExecutionException e) {
                    verdict.setForeground(new java.awt.Color(0xC0392B));
                    verdict.setText(e.getCause().getMessage());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    void show(CompareReport r) {
        sessions.replace(r.sessions());
        verdict.setForeground(r.anyMissing() ? new java.awt.Color(0xC0392B) : new java.awt.Color(0x1E8449));
        long dups = r.sessions().stream().mapToLong(s -> s.duplicates().size()).sum();
        long mism = r.sessions().stream().mapToLong(s -> s.mismatched().size()).sum();
        verdict.setText((r.anyMissing() ? r.totalMissing() + " lines missing" : "Nothing missing")
                + String.format(
                        "  \u00b7  %d duplicated  \u00b7  %d mismatched  \u00b7  %d session%s",
                        dups, mism, r.sessions().size(), r.sessions().size() == 1 ? "" : "s"));
        if (!r.sessions().isEmpty()) {
            table.setRowSelectionInterval(0, 0);
        }
    }

    private void showSelected() {
        int v = table.getSelectedRow();
        if (v < 0) {
            return;
        }
        SessionComparison s = sessions.row(table.convertRowIndexToModel(v));
        netmotes.replace(List.copyOf(s.byNetMote().entrySet()));
        StringBuilder b = new StringBuilder();
        b.append("Missing: ").append(ranges(s.missing())).append('\n');
        if (s.missingInferred() > 0) {
            b.append("  (")
                    .append(s.missingInferred())
                    .append(" with no ack heard: the NavMote was heard moving on past them)\n");
        }
        b.append("Duplicated: ").append(list(s.duplicates())).append('\n');
        b.append("Mismatched: ").append(list(s.mismatched())).append('\n');
        s.mismatches().stream()
                .limit(20)
                .forEach(m -> b.append(String.format(
                        "  line %d sent %s%n       got  %s from %s%n",
                        m.seq(), m.sent(), String.join(", ", m.received()), m.origins())));
        b.append("Not heard by the listener: ").append(ranges(s.unheard())).append('\n');
        b.append("Offered, no ack heard, not received: ")
                .append(ranges(s.notAcknowledged()))
                .append('\n');
        b.append("Unverified (NAV_DUMP not heard): ")
                .append(ranges(s.unverified()))
                .append("\n");
        details.setText(b.toString());
        details.setCaretPosition(0);
    }

    private static String ranges(List<SeqRange> rs) {
        if (rs.isEmpty()) {
            return "none";
        }
        return SeqRange.total(rs) + " lines: "
                + rs.stream().limit(40).map(SeqRange::toString).collect(Collectors.joining(", "))
                + (rs.size() > 40 ? ", \u2026" : "");
    }

    private static String list(List<Long> v) {
        if (v.isEmpty()) {
            return "none";
        }
        return v.size() + " lines: " + v.stream().limit(60).map(String::valueOf).collect(Collectors.joining(", "))
                + (v.size() > 60 ? ", \u2026" : "");
    }

    private static ListTableModel<SessionComparison> sessionsModel() {
        return ListTableModel.of(
                Column.text("NavMote", s -> PacketSummaries.id(s.key().navmote())),
                Column.of("session", Long.class, s -> (long) s.key().session()),
                Column.of("downloaded", Long.class, SessionComparison::downloaded),
                Column.of("received", Long.class, SessionComparison::received),
                Column.of("missing", Long.class, SessionComparison::missingCount),
                Column.of("duplicated", Long.class, s -> (long) s.duplicates().size()),
                Column.of("mismatched", Long.class, s -> (long) s.mismatched().size()),
                Column.of("not heard by listener", Long.class, s -> SeqRange.total(s.unheard())));
    }

    private static ListTableModel<Map.Entry<Integer, SessionComparison.NetMoteBreakdown>> netMotesModel() {
        return ListTableModel.of(
                Column.of("NetMote", Long.class, e -> (long) e.getKey()),
                Column.of("acked", Long.class, e -> e.getValue().acknowledged()),
                Column.of("exfiltrated", Long.class, e -> e.getValue().exfiltrated()),
                Column.of("missing", Long.class, e -> e.getValue().missing()),
                Column.text(
                        "missing lines",
                        e -> e.getValue().missingRanges().stream()
                                .map(SeqRange::toString)
                                .collect(Collectors.joining(", "))));
    }
}
