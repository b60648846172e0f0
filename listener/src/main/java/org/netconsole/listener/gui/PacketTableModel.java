package org.netconsole.listener.gui;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedQueue;
import javax.swing.table.AbstractTableModel;
import org.netconsole.app.model.PacketSummaries;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.ReceivedPacket;

/**
 * The live packet list: the reader thread {@link #offer}s packets, the EDT {@link #drain}s them in
 * batches (so a burst costs one table event); the newest {@link #CAPACITY} rows are kept.
 */
final class PacketTableModel extends AbstractTableModel {
    static final int CAPACITY = 5000;
    private static final String[] COLUMNS = {"#", "offset", "type", "to", "what"};

    record Row(long n, long offset, String type, String dest, String summary) {
    }

    private final ConcurrentLinkedQueue<ReceivedPacket> incoming = new ConcurrentLinkedQueue<>();
    private final ArrayDeque<Row> rows = new ArrayDeque<>();
    private List<Row> view = new ArrayList<>();
    private long count;

    /** Any thread. */
    void offer(ReceivedPacket p) {
        incoming.add(p);
    }

    /** EDT: moves what arrived into the table; returns whether anything did. */
    boolean drain() {
        ReceivedPacket p;
        boolean any = false;
        while ((p = incoming.poll()) != null) {
            Message m = p.message();
            String type = m.typeName() != null ? m.typeName()
                    : m instanceof Message.Malformed ? "malformed" : String.format("AM 0x%02X", p.packet().am());
            rows.addLast(new Row(++count, p.offset(), type, PacketSummaries.id(p.packet().dest()),
                    PacketSummaries.summary(m)));
            if (rows.size() > CAPACITY) {
                rows.removeFirst();
            }
            any = true;
        }
        if (any) {
            view = new ArrayList<>(rows);
            fireTableDataChanged();
        }
        return any;
    }

    void clear() {
        incoming.clear();
        rows.clear();
        view = new ArrayList<>();
        count = 0;
        fireTableDataChanged();
    }

    @Override
    public int getRowCount() {
        return view.size();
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
        return c <= 1 ? Long.class : String.class;
    }

    @Override
    public Object getValueAt(int r, int c) {
        Row row = view.get(r);
        return switch (c) {
            case 0 -> row.n();
            case 1 -> row.offset();
            case 2 -> row.type();
            case 3 -> row.dest();
            default -> row.summary();
        };
    }
}
