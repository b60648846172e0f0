package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.ListSelectionModel;
import javax.swing.table.AbstractTableModel;
import javax.swing.table.TableCellRenderer;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.app.model.SessionSummary;

/**
 * Data tab: per NavMote session, lines received / expected, missing ranges, duplicates, a
 * progress bar while exfiltration runs, and Reconstruct. All methods run on the EDT.
 */
public final class DataView extends JPanel {
    private final SessionTableModel model = new SessionTableModel();
    private final JTable table = new JTable(model);
    private final JTextArea details = new JTextArea();
    private final JButton reconstruct = new JButton("Reconstruct");
    private final JLabel hint = new JLabel(" ");
    private SessionKey selected;
    private Consumer<SessionKey> selectionListener = k -> { };
    private boolean syncing;

    public DataView() {
        super(new BorderLayout());
        table.setName("sessionTable");
        table.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        table.setFillsViewportHeight(true);
        table.setRowHeight(Math.max(table.getRowHeight(), 24));
        table.getColumnModel().getColumn(1).setCellRenderer(new ProgressRenderer());
        table.getColumnModel().getColumn(1).setPreferredWidth(160);
        table.getColumnModel().getColumn(6).setPreferredWidth(260);
        table.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting() && !syncing && table.getSelectedRow() >= 0) {
                selected = model.rows.get(table.getSelectedRow()).key();
                showDetails();
                selectionListener.accept(selected);
            }
        });
        details.setEditable(false);
        details.setLineWrap(true);
        details.setWrapStyleWord(true);
        details.setFont(new Font(Font.MONOSPACED, Font.PLAIN, details.getFont().getSize()));
        details.setBorder(BorderFactory.createEmptyBorder(8, 10, 8, 10));
        details.setName("sessionDetails");
        JPanel bottom = new JPanel(new BorderLayout());
        JPanel buttons = new JPanel(new BorderLayout(8, 0));
        buttons.setBorder(BorderFactory.createEmptyBorder(4, 6, 4, 6));
        reconstruct.setName("reconstruct");
        reconstruct.setEnabled(false);
        buttons.add(reconstruct, BorderLayout.WEST);
        hint.setName("reconstructHint");
        buttons.add(hint, BorderLayout.CENTER);
        bottom.add(buttons, BorderLayout.NORTH);
        bottom.add(new JScrollPane(details), BorderLayout.CENTER);
        JScrollPane ts = new JScrollPane(table);
        ts.setPreferredSize(new Dimension(600, 220));
        JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, ts, bottom);
        split.setResizeWeight(0.5);
        split.setBorder(null);
        add(split, BorderLayout.CENTER);
        showDetails();
    }

    /** Called on the EDT when the user picks a session here. */
    public void setSelectionListener(Consumer<SessionKey> l) {
        selectionListener = l;
    }

    /** {@code action} runs on the EDT when Reconstruct is pressed, with the selected session. */
    public void setReconstructAction(Consumer<SessionKey> action) {
        reconstruct.addActionListener(e -> {
            if (selected != null) {
                action.accept(selected);
            }
        });
        reconstruct.setEnabled(true);
    }

    public void setHint(String s) {
        hint.setText(s);
    }

    public void update(ModelSnapshot s) {
        syncing = true;
        try {
            model.set(s.sessions());
            select(selected, false);
        } finally {
            syncing = false;
        }
        if (selected == null && !s.sessions().isEmpty()) {
            selected = s.sessions().get(0).key();
            select(selected, false);
        }
        showDetails();
    }

    public void select(SessionKey key, boolean notify) {
        selected = key;
        for (int i = 0; i < model.rows.size(); i++) {
            if (model.rows.get(i).key().equals(key) && table.getSelectedRow() != i) {
                table.setRowSelectionInterval(i, i);
            }
        }
        showDetails();
        if (notify && key != null) {
            selectionListener.accept(key);
        }
    }

    private void showDetails() {
        SessionSummary s = model.rows.stream().filter(r -> r.key().equals(selected)).findFirst().orElse(null);
        if (s == null) {
            details.setText("No NavMote session yet. Lines arrive in EXFIL packets once a NavMote has dumped "
                    + "to a NetMote.");
            return;
        }
        StringBuilder b = new StringBuilder();
        b.append("NavMote ").append(Format.session(s.key())).append('\n');
        if (s.header() != null) {
            b.append(String.format("header       %.2f Hz, start %.1f m E, %.1f m N%n", s.header().sampleRateHz(),
                    s.header().startXDm() / 10.0, s.header().startYDm() / 10.0));
        } else {
            b.append("header       not received (line 0 missing)\n");
        }
        b.append(String.format("lines        %d of %d received, %d missing (%s lost)%n", s.received(), s.expected(),
                s.missingCount(), Format.percent(1 - s.completeness())));
        b.append(String.format("duplicates   %d (of which %d differed; first copy kept)%n", s.duplicates(),
                s.conflicts()));
        b.append("exfiltration ").append(s.exfiltrating() ? "running" : "idle").append('\n');
        b.append("missing      ").append(ranges(s.missing(), Integer.MAX_VALUE)).append('\n');
        details.setText(b.toString());
        details.setCaretPosition(0);
    }

    static String ranges(List<SessionSummary.Range> r, int max) {
        if (r.isEmpty()) {
            return "none";
        }
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < r.size() && i < max; i++) {
            b.append(i > 0 ? ", " : "").append(r.get(i));
        }
        if (r.size() > max) {
            b.append(", ... (").append(r.size() - max).append(" more)");
        }
        return b.toString();
    }

    private static final class SessionTableModel extends AbstractTableModel {
        private static final String[] COLS = {"Session", "Received", "Lines", "Lost", "Duplicates", "Exfiltration",
            "Missing lineSeq"};
        private List<SessionSummary> rows = List.of();

        void set(List<SessionSummary> s) {
            boolean same = s.size() == rows.size();
            rows = s;
            if (same && !rows.isEmpty()) {
                fireTableRowsUpdated(0, rows.size() - 1);
            } else if (!same) {
                fireTableDataChanged();
            }
        }

        @Override
        public int getRowCount() {
            return rows.size();
        }

        @Override
        public int getColumnCount() {
            return COLS.length;
        }

        @Override
        public String getColumnName(int c) {
            return COLS[c];
        }

        @Override
        public Object getValueAt(int r, int c) {
            SessionSummary s = rows.get(r);
            return switch (c) {
                case 0 -> Format.session(s.key());
                case 1 -> s;
                case 2 -> s.received() + " / " + s.expected();
                case 3 -> Format.percent(1 - s.completeness());
                case 4 -> s.duplicates() + (s.conflicts() > 0 ? " (" + s.conflicts() + " differ)" : "");
                case 5 -> s.exfiltrating() ? "running" : "idle";
                default -> ranges(s.missing(), 6);
            };
        }
    }

    /** Completeness as a bar; indeterminate-looking stripes are avoided: the bar only moves when lines arrive. */
    private static final class ProgressRenderer implements TableCellRenderer {
        private final JProgressBar bar = new JProgressBar(0, 1000);

        ProgressRenderer() {
            bar.setStringPainted(true);
        }

        @Override
        public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int r, int c) {
            SessionSummary s = (SessionSummary) v;
            bar.setValue((int) Math.round(1000 * s.completeness()));
            bar.setString(Format.percent(s.completeness()) + (s.exfiltrating() ? " · receiving" : ""));
            return bar;
        }
    }

    JTable table() {
        return table;
    }
}
