package org.netconsole.link.compare;

import java.util.List;

/**
 * The whole compare of a listener recording with a RelayMote recording; immutable.
 *
 * @param listenerInput what the listener side was read from
 * @param relayInput    what the RelayMote side was read from
 * @param sessions      per (navmote, session), in (navmote, session) order
 */
public record CompareReport(InputSummary listenerInput, InputSummary relayInput, List<SessionComparison> sessions) {
    public CompareReport {
        sessions = List.copyOf(sessions);
    }

    /**
     * @param name    file name as given
     * @param format  "capture" or "jsonl"
     * @param packets valid packets read
     * @param used    packets the compare used (NAV_DUMP and NAV_DUMP_ACK on the listener side, EXFIL on the relay side)
     * @param rejectedLines dump lines rejected by the strict reader
     * @param gaps    holes the recorder marked in this recording (a full disk): what is missing there was
     *                received but not recorded
     */
    public record InputSummary(
            String name,
            String format,
            long packets,
            long used,
            long rejectedLines,
            List<org.netconsole.link.record.RecordingGap> gaps) {
        public InputSummary {
            gaps = List.copyOf(gaps);
        }

        public InputSummary(String name, String format, long packets, long used) {
            this(name, format, packets, used, 0, List.of());
        }
    }

    public boolean anyMissing() {
        return sessions.stream().anyMatch(s -> !s.missing().isEmpty());
    }

    public long totalMissing() {
        return sessions.stream().mapToLong(SessionComparison::missingCount).sum();
    }
}
