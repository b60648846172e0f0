package org.netconsole.sim.network;

import java.util.List;
import java.util.Map;

/**
 * What the dump service did.
 *
 * @param air          every NAV_PING, NAV_PING_REPLY, NAV_DUMP, NAV_DUMP_ACK sent, in time order
 * @param stores       per NetMote, its EEPROM contents in write order (duplicates included)
 * @param storedBy     per line index, the NetMotes that stored it (one entry per copy)
 * @param ackedBy      per line index, the NetMote whose ack the NavMote received (0 if never acked)
 * @param heard        per NetMote, times at which it heard the NavMote and the link quality (0..1)
 * @param dumpTimes    per NetMote, times of NAV_DUMP receptions (the coordinator keeps exfil quiet then)
 * @param endT         when the NavMote stopped (all lines acked, or it gave up)
 */
public record DumpResult(
        List<AirPacket> air,
        Map<Integer, List<StoredLine>> stores,
        List<List<Integer>> storedBy,
        int[] ackedBy,
        Map<Integer, List<double[]>> heard,
        Map<Integer, List<Double>> dumpTimes,
        double endT) {}
