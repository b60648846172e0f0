package org.netconsole.app.model;

import java.util.List;
import org.netconsole.core.msg.Line;
import org.netconsole.core.reassembly.SessionKey;

/**
 * How complete one session's line collection is; immutable.
 *
 * @param key          NavMote and session
 * @param header       the session header line (lineSeq 0), or null until it arrives
 * @param received     distinct lines received
 * @param expected     lines the session has at least: the highest lineSeq seen + 1 (lines lost after the
 *                     last one received cannot be seen until the NavMote announces more)
 * @param missing      gaps in lineSeq, as unwrapped sequence ranges
 * @param duplicated   lines received more than once (the Listener's compare counts the same: "duplicated")
 * @param duplicates   extra copies of lines already held (retransmissions, two NetMotes holding one line):
 *                     a line received three times is one duplicated line and two extra copies
 * @param conflicts    copies that differed byte-wise from the first copy (the first is kept)
 * @param firstMicros  data time of the first line received
 * @param lastMicros   data time of the latest line received
 * @param exfiltrating a node currently reports it is exfiltrating and this session's lines are arriving
 */
public record SessionSummary(
        SessionKey key,
        Line.Header header,
        long received,
        long expected,
        List<Range> missing,
        long duplicated,
        long duplicates,
        long conflicts,
        long firstMicros,
        long lastMicros,
        boolean exfiltrating) {

    public SessionSummary {
        missing = List.copyOf(missing);
    }

    /** Missing lines {@code first..last} inclusive. */
    public record Range(long first, long last) {
        public long count() {
            return last - first + 1;
        }

        @Override
        public String toString() {
            return first == last ? Long.toString(first) : first + "-" + last;
        }
    }

    public long missingCount() {
        return expected - received;
    }

    /** Share of the expected lines received, 0..1 (1 for an empty session). */
    public double completeness() {
        return expected == 0 ? 1.0 : (double) received / expected;
    }
}
