package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dialog;
import java.awt.Dimension;
import java.awt.Font;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.ListSelectionModel;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import javax.swing.table.TableCellRenderer;
import org.netconsole.app.io.CompareReportJson;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.SessionSummary;
import org.netconsole.app.session.Format;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.toolkit.ColumnTableModel.Column;
import org.netconsole.toolkit.ListTableModel;

/**
 * Data tab: per NavMote session, lines received / expected, missing ranges, duplicates, a
 * progress bar while exfiltration runs, and Reconstruct. All methods run on the EDT.
 */
public final class DataView extends JPanel {
    /** One word for it in every view, as the Listener's compare report: lines that arrived more than once. */
    static final String DUPLICATED = "Duplicated";

    static final String DUPLICATED_TIP = "<html><b>Duplicated</b>: lines received more than once, counted once each"
            + " (as the Listener's compare report counts them).<br>In brackets, the extra copies: a line received"
            + " three times is one duplicated line and two extra copies.</html>";
    private final ListTableModel<SessionSummary> model = sessionModel();
    private final JTable table = new JTable(model);
    private final JTextArea details = new JTextArea();
    private final JButton reconstruct = new JButton("Reconstruct");
    private final JLabel hint = new JLabel(" ");
    private final CompareReportPanel compareReport = new CompareReportPanel();
    private JDialog compareWindow;
    private SessionKey selected;
    private Consumer<SessionKey> selectionListener = k -> {};
    private boolean syncing;

    public DataView() {
        super(new BorderLayout());
        table.setName("sessionTable");
        table.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        table.setFillsViewportHeight(true);
        table.setRowHeight(Math.max(table.getRowHeight(), 24));
        table.getColumnModel().getColumn(1).setCellRenderer(new ProgressRenderer());
        Tables.headerTooltip(table, 4, DUPLICATED_TIP);
        // widths for "0x8001 session 1", the bar and the counts; the missing ranges take the rest
        int[] widths = {150, 160, 110, 60, 110, 90, 420};
        for (int i = 0; i < widths.length; i++) {
            table.getColumnModel().getColumn(i).setPreferredWidth(widths[i]);
        }
        table.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting() && !syncing && table.getSelectedRow() >= 0) {
                selected = model.row(table.getSelectedRow()).key();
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
        // the hint gets a row of its own: it names the steps, extrema and the compass calibration
        hint.setBorder(BorderFactory.createEmptyBorder(4, 2, 0, 0));
        buttons.add(hint, BorderLayout.SOUTH);
        JButton compare = new JButton("Open compare report...");
        compare.setName("openCompareReport");
        compare.setToolTipText("The Listener's 'compare --json' report: what the NavMote downloaded against what "
                + "reached the PC (docs/LISTENER.md)");
        compare.addActionListener(e -> chooseCompareReport());
        buttons.add(compare, BorderLayout.EAST);
        bottom.add(buttons, BorderLayout.NORTH);
        bottom.add(new JScrollPane(details), BorderLayout.CENTER);
        JScrollPane ts = new JScrollPane(table);
        ts.setPreferredSize(new Dimension(600, 160));
        JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, ts, bottom);
        split.setResizeWeight(0.3); // a few sessions; the details below are the long part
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
        hint.setToolTipText(s);
    }

    public void update(ModelSnapshot s) {
        syncing = true;
        try {
            model.update(s.sessions());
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
        for (int i = 0; i < model.getRowCount(); i++) {
            if (model.row(i).key().equals(key) && table.getSelectedRow() != i) {
                table.setRowSelectionInterval(i, i);
            }
        }
        showDetails();
        if (notify && key != null) {
            selectionListener.accept(key);
        }
    }

    private void showDetails() {
        SessionSummary s = model.rows().stream()
                .filter(r -> r.key().equals(selected))
                .findFirst()
                .orElse(null);
        if (s == null) {
            details.setText("No NavMote session yet. Lines arrive in EXFIL packets once a NavMote has dumped "
                    + "to a NetMote.");
            return;
        }
        StringBuilder b = new StringBuilder();
        b.append("NavMote ").append(Format.session(s.key())).append('\n');
        if (s.header() != null) {
            b.append(String.format(
                    "header       %.2f Hz, start %.1f m E, %.1f m N%n",
                    s.header().sampleRateHz(),
                    s.header().startXDm() / 10.0,
                    s.header().startYDm() / 10.0));
        } else {
            b.append("header       not received (line 0 missing)\n");
        }
        b.append(String.format(
                "lines        %d of %d received, %d missing (%s lost)%n",
                s.received(), s.expected(), s.missingCount(), Format.percent(1 - s.completeness())));
        b.append(String.format(
                "duplicated   %s received more than once, %s in all%s%n",
                Plural.of(s.duplicated(), "line"),
                Plural.of(s.duplicates(), "extra copy", "extra copies"),
                s.conflicts() == 0
                        ? ""
                        : "; " + Plural.of(s.conflicts(), "copy", "copies")
                                + " differed from the first (the first is kept)"));
        b.append("exfiltration ").append(s.exfiltrating() ? "running" : "idle").append('\n');
        b.append("missing      ").append(ranges(s.missing(), Integer.MAX_VALUE)).append('\n');
        if (!b.toString().equals(details.getText())) { // unchanged text keeps the operator's selection
            details.setText(b.toString());
            details.setCaretPosition(0);
        }
    }

    private void chooseCompareReport() {
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle("Open the Listener's compare report (compare --json)");
        fc.setFileFilter(new javax.swing.filechooser.FileNameExtensionFilter("JSON", "json"));
        if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            openCompareReport(fc.getSelectedFile().toPath());
        }
    }

    /** Reads the report off the EDT, then shows it in its own window (or the error under the table). */
    public void openCompareReport(Path file) {
        setHint("reading " + file.getFileName() + "...");
        new SwingWorker<CompareReportJson.Report, Void>() {
            @Override
            protected CompareReportJson.Report doInBackground() throws Exception {
                return CompareReportJson.read(file);
            }

            @Override
            protected void done() {
                try {
                    showCompareReport(file, get());
                    setHint("compare report: " + file);
                } catch (ExecutionException e) {
                    setHint("cannot open the compare report: " + e.getCause().getMessage());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    private void showCompareReport(Path file, CompareReportJson.Report r) {
        compareReport.show(r);
        if (compareWindow == null) {
            compareWindow =
                    new JDialog(SwingUtilities.getWindowAncestor(this), "Compare report", Dialog.ModalityType.MODELESS);
            compareWindow.setContentPane(compareReport);
            compareWindow.setSize(1100, 640);
            compareWindow.setLocationRelativeTo(this);
        }
        compareWindow.setTitle("Compare report - " + file.getFileName());
        compareWindow.setVisible(true);
    }

    /** The compare report panel (shown in its own window once a report is opened). */
    CompareReportPanel compareReport() {
        return compareReport;
    }

    /** The compare report's window, once one was opened. */
    JDialog compareWindow() {
        return compareWindow;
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

    private static ListTableModel<SessionSummary> sessionModel() {
        return ListTableModel.of(
                Column.text("Session", s -> Format.session(s.key())),
                Column.of("Received", Object.class, s -> s),
                Column.text("Lines", s -> s.received() + " / " + s.expected()),
                Column.text("Lost", s -> Format.percent(1 - s.completeness())),
                Column.text(
                        DUPLICATED,
                        s -> s.duplicated()
                                + (s.duplicates() != s.duplicated()
                                        ? " (" + Plural.of(s.duplicates(), "copy", "copies") + ")"
                                        : "")
                                + (s.conflicts() > 0 ? ", " + s.conflicts() + " differ" : "")),
                Column.text("Exfiltration", s -> s.exfiltrating() ? "running" : "idle"),
                Column.text("Missing lineSeq", s -> ranges(s.missing(), 6)));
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
