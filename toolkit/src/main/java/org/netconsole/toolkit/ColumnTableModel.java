package org.netconsole.toolkit;

import java.util.List;
import java.util.function.Function;
import javax.swing.table.AbstractTableModel;

/**
 * A read-only table model whose columns are declared once (name, value class for sorting, value of
 * a row), so each view only says what its rows are and how they change. Subclasses give the rows;
 * {@link ListTableModel} holds them as a list. Used by the NetConsole views and the Listener's
 * tables. Swing calls it on the EDT; change the rows on the EDT only.
 *
 * @param <R> one row
 */
public abstract class ColumnTableModel<R> extends AbstractTableModel {
    /** One column: its header, the class JTable sorts by, and how a row gives its value. */
    public record Column<R>(String name, Class<?> type, Function<? super R, ?> value) {
        public static <R> Column<R> of(String name, Class<?> type, Function<? super R, ?> value) {
            return new Column<>(name, type, value);
        }

        /** A text column. */
        public static <R> Column<R> text(String name, Function<? super R, ?> value) {
            return new Column<>(name, String.class, value);
        }
    }

    private final List<Column<R>> columns;

    protected ColumnTableModel(List<Column<R>> columns) {
        this.columns = List.copyOf(columns);
    }

    /** The row shown at model index {@code r}. */
    public abstract R row(int r);

    @Override
    public int getColumnCount() {
        return columns.size();
    }

    @Override
    public String getColumnName(int c) {
        return columns.get(c).name();
    }

    @Override
    public Class<?> getColumnClass(int c) {
        return columns.get(c).type();
    }

    @Override
    public Object getValueAt(int r, int c) {
        return columns.get(c).value().apply(row(r));
    }
}
