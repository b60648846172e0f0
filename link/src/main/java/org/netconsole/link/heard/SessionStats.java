package org.netconsole.link.heard;

import java.util.Map;
import org.netconsole.core.reassembly.SessionKey;

/**
 * Dump statistics of one NavMote session as the listener heard it; immutable.
 *
 * @param key             the session
 * @param offered         distinct lines heard in a NAV_DUMP
 * @param transmissions   NAV_DUMP packets heard
 * @param retransmitted   lines heard sent more than once (an ack the NavMote missed, or a new NetMote)
 * @param acknowledged    distinct lines heard acknowledged by some NetMote (NAV_DUMP_ACK)
 * @param unacknowledged  lines heard offered but never heard acknowledged
 * @param ackedByNetMote  NetMote to distinct lines it was heard acknowledging
 * @param firstSeq        lowest unwrapped lineSeq heard, or -1
 * @param lastSeq         highest unwrapped lineSeq heard, or -1
 * @param linesPending    lines the NavMote still held at its last NAV_PING heard, or -1
 * @param batteryDeciVolt its battery at that NAV_PING, or -1
 */
public record SessionStats(
        SessionKey key,
        long offered,
        long transmissions,
        long retransmitted,
        long acknowledged,
        long unacknowledged,
        Map<Integer, Long> ackedByNetMote,
        long firstSeq,
        long lastSeq,
        int linesPending,
        int batteryDeciVolt) {
    public SessionStats {
        ackedByNetMote = Map.copyOf(ackedByNetMote);
    }
}
