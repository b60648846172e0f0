package org.netconsole.listener.gui;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedQueue;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.toolkit.ColumnTableModel;

/**
 * The live packet list: the reader thread {@link #offer}s packets, the EDT {@link #drain}s them in
 * batches (so a burst costs one table event); the newest {@link #CAPACITY} rows are kept.
 */
final class PacketTableModel extends ColumnTableModel<PacketTableModel.Row> {
    static final int CAPACITY = 5000;

    record Row(long n, long offset, String type, String dest, String summary) {}

    /** A row as the reader thread formats it, before the EDT numbers it. */
    private record Pending(long offset, String type, String dest, String summary) {}

    private final ConcurrentLinkedQueue<Pending> incoming = new ConcurrentLinkedQueue<>();
    private final ArrayDeque<Row> rows = new ArrayDeque<>();
    private List<Row> view = new ArrayList<>();
    private long count;

    PacketTableModel() {
        super(List.of(
                Column.of("#", Long.class, Row::n),
                Column.of("offset", Long.class, Row::offset),
                Column.text("type", Row::type),
                Column.text("to", Row::dest),
                Column.text("what", Row::summary)));
    }

    /**
     * Any thread (the reader's): the row is formatted here, so a full-speed replay's thousands of packets
     * per refresh do not cost the EDT their summaries (the GUI tests' EDT watchdog saw 111 ms of CPU).
     */
    void offer(ReceivedPacket p) {
        Message m = p.message();
        String type = m.typeName() != null
                ? m.typeName()
                : m instanceof Message.Malformed
                        ? "malformed"
                        : String.format("AM 0x%02X", p.packet().am());
        incoming.add(new Pending(p.offset(), type, PacketSummaries.id(p.packet().dest()), PacketSummaries.summary(m)));
    }

    /** EDT: moves what arrived into the table; returns whether anything did. */
    boolean drain() {
        Pending p;
        boolean any = false;
        while ((p = incoming.poll()) != null) {
            rows.addLast(new Row(++count, p.offset(), p.type(), p.dest(), p.summary()));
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

    /** Whether every offered packet is in the table. */
    boolean drained() {
        return incoming.isEmpty();
    }

    void clear() {
        incoming.clear();
        rows.clear();
        view = new ArrayList<>();
        count = 0;
        fireTableDataChanged();
    }

    @Override
    public Row row(int r) {
        return view.get(r);
    }

    @Override
    public int getRowCount() {
        return view.size();
    }
}
