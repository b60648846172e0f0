package org.netconsole.toolkit;

import java.util.List;

/**
 * A {@link ColumnTableModel} over an immutable list of rows, replaced as a whole on the EDT.
 *
 * @param <R> one row
 */
public class ListTableModel<R> extends ColumnTableModel<R> {
    private List<R> rows = List.of();

    public ListTableModel(List<Column<R>> columns) {
        super(columns);
    }

    @SafeVarargs
    public static <R> ListTableModel<R> of(Column<R>... columns) {
        return new ListTableModel<>(List.of(columns));
    }

    /**
     * New rows for a live table: when the count is unchanged the rows are reported as updated, so
     * the selection and scroll position survive the refresh.
     */
    public void update(List<R> next) {
        boolean same = next.size() == rows.size();
        rows = List.copyOf(next);
        if (!same) {
            fireTableDataChanged();
        } else if (!rows.isEmpty()) {
            fireTableRowsUpdated(0, rows.size() - 1);
        }
    }

    /** New rows, a new table: the selection is cleared. */
    public void replace(List<R> next) {
        rows = List.copyOf(next);
        fireTableDataChanged();
    }

    public List<R> rows() {
        return rows;
    }

    @Override
    public R row(int r) {
        return rows.get(r);
    }

    @Override
    public int getRowCount() {
        return rows.size();
    }
}
