package org.netconsole.app.gui;

import java.awt.Toolkit;
import java.awt.datatransfer.StringSelection;
import java.util.stream.IntStream;
import javax.swing.JTable;
import javax.swing.table.TableModel;

/** Table helpers shared by the views (and the Listener's window). EDT only. */
public final class Tables {
    private Tables() {}

    /** The header and the given model rows as tab-separated text, one line a row. */
    public static String tsv(TableModel m, int[] modelRows) {
        StringBuilder b = new StringBuilder();
        for (int c = 0; c < m.getColumnCount(); c++) {
            b.append(c > 0 ? "\t" : "").append(m.getColumnName(c));
        }
        b.append('\n');
        for (int r : modelRows) {
            for (int c = 0; c < m.getColumnCount(); c++) {
                b.append(c > 0 ? "\t" : "").append(m.getValueAt(r, c));
            }
            b.append('\n');
        }
        return b.toString();
    }

    /** The selected rows (all shown when none is selected) of {@code t}, in view order, as TSV. */
    public static String selectedOrAll(JTable t) {
        int[] view = t.getSelectedRows();
        if (view.length == 0) {
            view = IntStream.range(0, t.getRowCount()).toArray();
        }
        return tsv(
                t.getModel(), IntStream.of(view).map(t::convertRowIndexToModel).toArray());
    }

    /** A tooltip on the header of column {@code column} (model index) that says what it counts. */
    public static void headerTooltip(JTable t, int column, String tip) {
        t.getTableHeader().addMouseMotionListener(new java.awt.event.MouseMotionAdapter() {
            /** Called on the EDT. */
            @Override
            public void mouseMoved(java.awt.event.MouseEvent e) {
                int view = t.getTableHeader().columnAtPoint(e.getPoint());
                boolean on = view >= 0 && t.convertColumnIndexToModel(view) == column;
                t.getTableHeader().setToolTipText(on ? tip : null);
            }
        });
    }

    /** Puts {@link #selectedOrAll} on the system clipboard. */
    public static void copyRows(JTable t) {
        Toolkit.getDefaultToolkit().getSystemClipboard().setContents(new StringSelection(selectedOrAll(t)), null);
    }
}
