package org.netconsole.listener.compare;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.Reassembler;
import org.netconsole.core.reassembly.SessionLines;

/**
 * {@link RelayUnwrapper} over dr-core's {@link Reassembler} (the one `process` uses): the reassembler
 * decides each distinct line's unwrapped lineSeq; every copy then takes the unwrapped value of the
 * kept line with its 16-bit lineSeq and the nearest tick (copies of one line share lineSeq and tick,
 * unless the bytes were corrupted, and then the nearest tick still names the right line).
 */
public final class ReassemblyUnwrapper implements RelayUnwrapper {

    @Override
    public Map<SessionKey, List<RelayCopy>> unwrap(List<Arrival> arrivals) {
        Reassembler r = new Reassembler();
        for (Arrival a : arrivals) {
            r.add(a.exfil());
        }
        Map<SessionKey, Map<Integer, List<long[]>>> index = new HashMap<>(); // seq16 -> {unwrapped, tick}
        for (SessionLines sl : r.finish()) {
            Map<Integer, List<long[]>> bySeq16 = new HashMap<>();
            long[] seq = sl.seq();
            for (int i = 0; i < seq.length; i++) {
                bySeq16.computeIfAbsent((int) (seq[i] & 0xFFFF), k -> new ArrayList<>(1))
                        .add(new long[] {seq[i], sl.lines().get(i).tick()});
            }
            index.put(new SessionKey(sl.key().navmote(), sl.key().session()), bySeq16);
        }
        Map<SessionKey, List<RelayCopy>> out = new LinkedHashMap<>();
        for (Arrival a : arrivals) {
            Message.Exfil e = a.exfil();
            SessionKey key = new SessionKey(e.navmote(), e.session());
            List<long[]> cands = index.get(key).get(e.lineSeq());
            long best = cands.get(0)[0];
            long bestDist = Long.MAX_VALUE;
            for (long[] c : cands) {
                long d = Math.abs(c[1] - e.line().tick());
                if (d < bestDist) {
                    bestDist = d;
                    best = c[0];
                }
            }
            out.computeIfAbsent(key, k -> new ArrayList<>())
                    .add(new RelayCopy(best, e.origin(), e.hops(), e.line().encode(), a.offset()));
        }
        return out;
    }
}
