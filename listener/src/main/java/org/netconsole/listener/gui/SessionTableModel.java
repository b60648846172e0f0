package org.netconsole.listener.gui;

import java.util.List;
import java.util.TreeMap;
import java.util.stream.Collectors;
import javax.swing.table.AbstractTableModel;
import org.netconsole.app.model.PacketSummaries;
import org.netconsole.listener.dump.SessionStats;

/** Per-session dump statistics as the listener hears them; set on the EDT. */
final class SessionTableModel extends AbstractTableModel {
    private static final String[] COLUMNS = {"NavMote", "session", "offered", "NAV_DUMPs", "retransmitted",
            "acknowledged", "not acked", "pending", "lines acknowledged by NetMote"};
    private List<SessionStats> rows = List.of();

    void set(List<SessionStats> s) {
        rows = s;
        fireTableDataChanged();
    }

    @Override
    public int getRowCount() {
        return rows.size();
    }

    @Override
    public int getColumnCount() {
        return COLUMNS.length;
    }

    @Override
    public String getColumnName(int c) {
        return COLUMNS[c];
    }

    @Override
    public Class<?> getColumnClass(int c) {
        return c == 0 || c == 8 ? String.class : Long.class;
    }

    @Override
    public Object getValueAt(int r, int c) {
        SessionStats s = rows.get(r);
        return switch (c) {
            case 0 -> PacketSummaries.id(s.key().navmote());
            case 1 -> (long) s.key().session();
            case 2 -> s.offered();
            case 3 -> s.transmissions();
            case 4 -> s.retransmitted();
            case 5 -> s.acknowledged();
            case 6 -> s.unacknowledged();
            case 7 -> (long) s.linesPending();
            default -> new TreeMap<>(s.ackedByNetMote()).entrySet().stream()
                    .map(e -> e.getKey() + ": " + e.getValue()).collect(Collectors.joining(",  "));
        };
    }
}
