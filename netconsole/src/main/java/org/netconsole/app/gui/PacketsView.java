package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.Rectangle;
import java.util.Arrays;
import java.util.List;
import java.util.TreeSet;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.JTextField;
import javax.swing.JToggleButton;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.PacketRecord;
import org.netconsole.app.session.Format;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.toolkit.ColumnTableModel;
import org.netconsole.toolkit.ColumnTableModel.Column;

/**
 * Packets tab: the live packet table (time, dialect, AM type, source, destination, summary) with
 * a type and node filter, pause, copy, and counters. Filtering is incremental: each snapshot only
 * the new packets are tested. All methods run on the EDT.
 */
public final class PacketsView extends JPanel {
    private static final String ALL = "all types";

    private final PacketModel model = new PacketModel();
    private final JTable table = new JTable(model);
    private final JComboBox<String> type = new JComboBox<>(new String[] {ALL});
    private final JTextField node = new JTextField(7);
    private final JToggleButton pause = new JToggleButton("Pause");
    private final JCheckBox follow = new JCheckBox("Follow", true);
    private final JLabel counters = new JLabel(" ");
    private final TreeSet<String> typesSeen = new TreeSet<>();
    private ModelSnapshot snapshot = ModelSnapshot.EMPTY;
    private PacketFilter filter = PacketFilter.ALL;

    public PacketsView() {
        super(new BorderLayout());
        JPanel bar = new JPanel(new WrapLayout(FlowLayout.LEFT, 6, 4)); // the counters wrap below on a narrow window
        bar.add(new JLabel("Type"));
        type.setName("packetType");
        bar.add(type);
        bar.add(new JLabel("Node"));
        node.setName("packetNode");
        node.setToolTipText("SerialID (101) or address (0x8001); empty for all");
        bar.add(node);
        pause.setName("packetPause");
        pause.setToolTipText("Freeze the table; packets are still received, counted and recorded");
        bar.add(pause);
        bar.add(follow);
        JButton copy = new JButton("Copy rows");
        copy.setToolTipText("Copy the selected rows (or all shown) as tab-separated text");
        copy.addActionListener(e -> Tables.copyRows(table));
        bar.add(copy);
        counters.setName("packetCounters");
        bar.add(counters);
        add(bar, BorderLayout.NORTH);
        table.setName("packetTable");
        table.setFillsViewportHeight(true);
        table.setAutoResizeMode(JTable.AUTO_RESIZE_LAST_COLUMN);
        int[] widths = {120, 60, 130, 70, 80, 700};
        for (int i = 0; i < widths.length; i++) {
            table.getColumnModel().getColumn(i).setPreferredWidth(widths[i]);
        }
        table.setFont(new Font(Font.MONOSPACED, Font.PLAIN, table.getFont().getSize()));
        add(new JScrollPane(table), BorderLayout.CENTER);
        type.addActionListener(e -> refilter());
        node.getDocument().addDocumentListener(new DocumentListener() {
            @Override
            public void insertUpdate(DocumentEvent e) {
                refilter();
            }

            @Override
            public void removeUpdate(DocumentEvent e) {
                refilter();
            }

            @Override
            public void changedUpdate(DocumentEvent e) {
                refilter();
            }
        });
        pause.addActionListener(e -> {
            if (!pause.isSelected()) {
                show(snapshot);
            }
            showCounters();
        });
    }

    public void update(ModelSnapshot s) {
        snapshot = s;
        for (int i = s.packets().size() - 1, n = 0; i >= 0 && n < 256; i--, n++) {
            if (typesSeen.add(s.packets().get(i).typeName())) {
                String sel = (String) type.getSelectedItem();
                DefaultComboBoxModel<String> m = new DefaultComboBoxModel<>();
                m.addElement(ALL);
                typesSeen.forEach(m::addElement);
                m.setSelectedItem(sel);
                type.setModel(m);
            }
        }
        if (!pause.isSelected()) {
            show(s);
        }
        showCounters();
    }

    /** The counters line: after each snapshot and after each change of the filter (a replay that ended sends none). */
    private void showCounters() {
        ModelSnapshot s = snapshot;
        counters.setText(String.format(
                "%s · %d shown%s · %s · %s · %.1f pkt/s",
                Plural.of(s.packets().size(), "packet"),
                model.count,
                pause.isSelected() ? " (paused)" : "",
                Plural.of(s.counters().crcErrors(), "CRC error"),
                Plural.of(s.counters().malformed(), "malformed packet"),
                s.packetsPerSecond()));
    }

    /** The counters line as shown. */
    String counters() {
        return counters.getText();
    }

    private void show(ModelSnapshot s) {
        if (s.packets().size() < model.scanned) {
            model.reset(); // a rewind or a new source
        }
        model.extend(s.packets());
        if (follow.isSelected() && model.count > 0) {
            Rectangle r = table.getCellRect(model.count - 1, 0, true);
            table.scrollRectToVisible(r);
        }
    }

    private void refilter() {
        String t = (String) type.getSelectedItem();
        int n;
        try {
            n = PacketFilter.parseNode(node.getText());
            node.putClientProperty("JComponent.outline", null);
        } catch (NumberFormatException e) {
            node.putClientProperty("JComponent.outline", "error");
            return;
        }
        filter = new PacketFilter(ALL.equals(t) ? null : t, n);
        model.reset();
        model.extend(snapshot.packets());
        showCounters();
    }

    /** Rows are indexes into the snapshot's packet log that pass the filter. */
    private final class PacketModel extends ColumnTableModel<PacketRecord> {
        private List<PacketRecord> log = List.of();
        private int[] rows = new int[1024];
        private int count;
        private int scanned;

        PacketModel() {
            super(List.of(
                    Column.text("Time", p -> Format.clock(p.timeMicros())),
                    Column.text(
                            "Dialect",
                            p -> p.packet().dialect() == org.netconsole.core.wire.Dialect.TINYOS1 ? "1.x" : "2.x"),
                    Column.text("Type", PacketRecord::typeName),
                    Column.text(
                            "Source",
                            p -> p.packet().hasSrc()
                                    ? PacketSummaries.id(p.packet().src())
                                    : p.node() >= 0 ? PacketSummaries.id(p.node()) : "-"),
                    Column.text("Dest", p -> PacketSummaries.id(p.packet().dest())),
                    Column.text("Summary", PacketRecord::summary)));
        }

        void reset() {
            count = 0;
            scanned = 0;
            fireTableDataChanged();
        }

        void extend(List<PacketRecord> packets) {
            log = packets;
            int before = count;
            for (int i = scanned; i < packets.size(); i++) {
                if (filter.test(packets.get(i))) {
                    if (count == rows.length) {
                        rows = Arrays.copyOf(rows, rows.length * 2);
                    }
                    rows[count++] = i;
                }
            }
            scanned = packets.size();
            if (count > before) {
                fireTableRowsInserted(before, count - 1);
            }
        }

        @Override
        public PacketRecord row(int r) {
            return log.get(rows[r]);
        }

        @Override
        public int getRowCount() {
            return count;
        }
    }

    JTable table() {
        return table;
    }
}
