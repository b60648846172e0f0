package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dialog;
import java.awt.FlowLayout;
import java.awt.Window;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTable;
import javax.swing.table.DefaultTableCellRenderer;
import org.netconsole.toolkit.ColumnTableModel.Column;
import org.netconsole.toolkit.ListTableModel;

/**
 * View > Event log: every event of the {@link EventLog} with its date and time, newest at the bottom
 * (kept in view while it grows), errors red, warnings amber; Copy puts them on the clipboard as text.
 * A modeless window, created once. EDT only.
 */
final class EventLogWindow {
    private static final DateTimeFormatter TIME =
            DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm:ss").withZone(ZoneId.systemDefault());

    private final EventLog log;
    private final Window owner;
    private final ListTableModel<EventLog.Event> model = ListTableModel.of(
            Column.text("Time", e -> TIME.format(e.time())),
            Column.text("Level", e -> e.level().name().toLowerCase()),
            Column.text("Event", EventLog.Event::text));
    private final JTable table = new JTable(model);
    private JDialog dialog;

    EventLogWindow(EventLog log, Window owner) {
        this.log = log;
        this.owner = owner;
        table.setName("eventTable");
        table.setFillsViewportHeight(true);
        table.setAutoResizeMode(JTable.AUTO_RESIZE_LAST_COLUMN);
        table.setDefaultRenderer(Object.class, new DefaultTableCellRenderer() {
            @Override
            public Component getTableCellRendererComponent(
                    JTable t, Object v, boolean sel, boolean focus, int r, int c) {
                super.getTableCellRendererComponent(t, v, sel, focus, r, c);
                EventLog.Level l = model.row(t.convertRowIndexToModel(r)).level();
                Color fg = l == EventLog.Level.ERROR
                        ? StatusBar.errorColor()
                        : l == EventLog.Level.WARNING ? StatusBar.warningColor() : null;
                if (!sel) {
                    setForeground(fg != null ? fg : t.getForeground());
                }
                setToolTipText(c == 2 ? String.valueOf(v) : null);
                return this;
            }
        });
        log.addListener(
                e -> { // EDT
                    if (dialog != null && dialog.isShowing()) {
                        refresh();
                    }
                });
    }

    /** Opens (or brings up) the window. */
    void show() {
        if (dialog == null) {
            dialog = new JDialog(owner, "Event log", Dialog.ModalityType.MODELESS);
            dialog.setName("eventLog");
            JPanel root = new JPanel(new BorderLayout());
            root.add(new JScrollPane(table), BorderLayout.CENTER);
            JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT, 6, 4));
            buttons.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
            JButton copy = new JButton("Copy");
            copy.setToolTipText("Copy the selected events (or all) as tab-separated text");
            copy.addActionListener(e -> Tables.copyRows(table));
            JButton close = new JButton("Close");
            close.addActionListener(e -> dialog.setVisible(false));
            buttons.add(copy);
            buttons.add(close);
            root.add(buttons, BorderLayout.SOUTH);
            dialog.setContentPane(root);
            var fm = table.getFontMetrics(table.getFont());
            table.getColumnModel().getColumn(0).setPreferredWidth(fm.stringWidth("2026-12-20 17:40:25") + 16);
            table.getColumnModel().getColumn(0).setMinWidth(fm.stringWidth("2026-12-20 17:40:25") + 16);
            table.getColumnModel().getColumn(1).setPreferredWidth(fm.stringWidth("warning") + 16);
            table.getColumnModel().getColumn(2).setPreferredWidth(640);
            java.awt.Rectangle screen = owner.getGraphicsConfiguration().getBounds();
            dialog.setSize(Math.min(900, screen.width - 40), Math.min(420, screen.height - 80));
            dialog.setLocationRelativeTo(owner);
        }
        refresh();
        dialog.setVisible(true);
        dialog.toFront();
    }

    private void refresh() {
        model.replace(log.events());
        int last = model.getRowCount() - 1;
        if (last >= 0) {
            table.scrollRectToVisible(table.getCellRect(last, 0, true));
        }
    }

    JTable table() {
        return table;
    }

    JDialog dialog() {
        return dialog;
    }
}
