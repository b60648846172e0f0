package org.netconsole.listener.gui;

import java.util.List;
import java.util.TreeMap;
import java.util.stream.Collectors;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.link.heard.SessionStats;
import org.netconsole.toolkit.ColumnTableModel.Column;
import org.netconsole.toolkit.ListTableModel;

/** Per-session dump statistics as the listener hears them; set on the EDT. */
final class SessionTableModel extends ListTableModel<SessionStats> {
    SessionTableModel() {
        super(List.of(
                Column.text("NavMote", s -> PacketSummaries.id(s.key().navmote())),
                Column.of("session", Long.class, s -> (long) s.key().session()),
                Column.of("offered", Long.class, SessionStats::offered),
                Column.of("NAV_DUMPs", Long.class, SessionStats::transmissions),
                Column.of("retransmitted", Long.class, SessionStats::retransmitted),
                Column.of("acknowledged", Long.class, SessionStats::acknowledged),
                Column.of("not acked", Long.class, SessionStats::unacknowledged),
                Column.of("pending", Long.class, s -> (long) s.linesPending()),
                Column.text(
                        "lines acknowledged by NetMote",
                        s -> new TreeMap<>(s.ackedByNetMote())
                                .entrySet().stream()
                                        .map(e -> e.getKey() + ": " + e.getValue())
                                        .collect(Collectors.joining(",  ")))));
    }

    void set(List<SessionStats> s) {
        replace(s);
    }
}
