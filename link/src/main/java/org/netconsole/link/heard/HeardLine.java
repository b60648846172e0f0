package org.netconsole.link.heard;

import java.util.Arrays;
import java.util.List;
import java.util.Map;

/**
 * What the listener heard of one line of a NavMote session; immutable.
 *
 * @param seq           unwrapped lineSeq
 * @param tick          the line's tick from the first NAV_DUMP heard, or -1 if only acks were heard
 * @param bytes         the 16 line bytes the NavMote sent (first NAV_DUMP heard), or null if no NAV_DUMP was heard
 * @param transmissions NAV_DUMP packets heard for this line (more than one: the NavMote retransmitted)
 * @param destinations  NetMotes the NAV_DUMP copies were addressed to, in the order heard
 * @param ackedBy       NetMote to number of NAV_DUMP_ACKs heard from it for this line, in the order first heard
 * @param bytesDiffer   two NAV_DUMP copies heard with different bytes (the listener's own reception is suspect)
 * @param settled       no ack was heard, but the NavMote behaved as if it got one: a later NAV_PING said no
 *                      line is pending, or this is the last line heard, sent once, and nothing of the session
 *                      was heard after it (a NavMote that misses an ack sends the line again at once)
 */
public record HeardLine(
        long seq,
        int tick,
        byte[] bytes,
        int transmissions,
        List<Integer> destinations,
        Map<Integer, Integer> ackedBy,
        boolean bytesDiffer,
        boolean settled) {
    public HeardLine {
        bytes = bytes == null ? null : bytes.clone();
        destinations = List.copyOf(destinations);
        ackedBy = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(ackedBy));
    }

    @Override
    public byte[] bytes() {
        return bytes == null ? null : bytes.clone();
    }

    public boolean offered() {
        return transmissions > 0;
    }

    public boolean acked() {
        return !ackedBy.isEmpty();
    }

    public boolean sameBytes(byte[] other) {
        return bytes != null && Arrays.equals(bytes, other);
    }
}
