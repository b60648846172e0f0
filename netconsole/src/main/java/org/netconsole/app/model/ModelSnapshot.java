package org.netconsole.app.model;

import java.util.List;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.DecoderCounters;

/**
 * Everything the window shows, as of one moment; immutable, so the EDT reads it without locks.
 *
 * @param generation      increases with every published snapshot; restarts after a reset
 * @param epoch           counts the model's fresh starts (another capture, a new connection, a seek back):
 *                        a snapshot of another epoch shows other data, whichever snapshots the EDT skipped
 * @param nowMicros       the model's clock: the latest data time (or the live wall clock when later)
 * @param counters        frame decoder counters
 * @param foreignDialect  packets dropped because their dialect is not the one chosen
 * @param network         nodes and NavMotes
 * @param packets         the packet log so far (an O(1) view; later packets do not show in it)
 * @param sessions        NavMote sessions, in key order
 * @param status          the byte source's latest status, or null before it reported any
 * @param bytesPerSecond  bytes per second over the last {@link LiveModel#RATE_WINDOW_MICROS} of data time
 * @param packetsPerSecond packets per second over the same window
 */
public record ModelSnapshot(
        long generation,
        long epoch,
        long nowMicros,
        DecoderCounters counters,
        long foreignDialect,
        NetworkSnapshot network,
        List<PacketRecord> packets,
        List<SessionSummary> sessions,
        SourceStatus status,
        double bytesPerSecond,
        double packetsPerSecond) {

    public static final ModelSnapshot EMPTY = new ModelSnapshot(
            0, 0, 0, DecoderCounters.ZERO, 0, NetworkSnapshot.EMPTY, List.of(), List.of(), null, 0, 0);

    public ModelSnapshot {
        sessions = List.copyOf(sessions);
    }

    public SessionSummary session(SessionKey key) {
        for (SessionSummary s : sessions) {
            if (s.key().equals(key)) {
                return s;
            }
        }
        return null;
    }

    /** Lines received and expected over all sessions. */
    public long linesReceived() {
        return sessions.stream().mapToLong(SessionSummary::received).sum();
    }

    public long linesExpected() {
        return sessions.stream().mapToLong(SessionSummary::expected).sum();
    }
}
