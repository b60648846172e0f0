package org.netconsole.sim.network;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.Rng;

/**
 * NetMote EEPROM failures after the dump: lost blocks (a failed page write or an erased region
 * loses a run of consecutive lines: a contiguous gap in the session, since the NavMote had its acks)
 * and corrupted lines (a flipped bit in the channel data; the NetMote exfiltrates the bad bytes in a
 * packet with a valid CRC, so only a duplicate from elsewhere can reveal it).
 */
public final class EepromFaults {

    /** Stores after the faults, which line indices vanished and which copies were corrupted. */
    public record Outcome(Map<Integer, List<StoredLine>> stores, Set<Integer> lostIndices, List<int[]> corrupted) {}

    private EepromFaults() {}

    public static Outcome apply(
            Map<Integer, List<StoredLine>> stores, List<List<Integer>> storedBy, LossProfile profile, Rng rng) {
        Map<Integer, List<StoredLine>> out = new TreeMap<>();
        stores.forEach((k, v) -> out.put(k, new ArrayList<>(v)));
        Set<Integer> lost = new HashSet<>();
        for (int g = 0; g < profile.eepromGaps(); g++) {
            int len = profile.eepromGapLines();
            // Candidates: runs of len consecutive stored entries holding consecutive line indices
            // that no other NetMote holds, away from the session's first lines (the header).
            List<int[]> candidates = new ArrayList<>();
            for (Map.Entry<Integer, List<StoredLine>> e : out.entrySet()) {
                List<StoredLine> s = e.getValue();
                for (int i = 0; i + len <= s.size(); i += 1) {
                    if (runOk(s, i, len, e.getKey(), storedBy)) {
                        candidates.add(new int[] {e.getKey(), i});
                    }
                }
            }
            if (candidates.isEmpty()) {
                break;
            }
            int[] pick = candidates.get(rng.nextInt(candidates.size()));
            List<StoredLine> s = out.get(pick[0]);
            for (int i = 0; i < len; i++) {
                lost.add(s.get(pick[1]).index());
                s.remove(pick[1]);
            }
        }
        List<int[]> corrupted = new ArrayList<>();
        int total = out.values().stream().mapToInt(List::size).sum();
        int count = (int) Math.round(total * profile.eepromCorruptPerMille() / 1000.0);
        List<int[]> all = new ArrayList<>();
        out.forEach((k, v) -> {
            for (int i = 0; i < v.size(); i++) {
                byte kind = v.get(i).bytes()[0];
                if (kind == 'M' || kind == 'm' || kind == 'R') {
                    all.add(new int[] {k, i});
                }
            }
        });
        for (int c = 0; c < count && !all.isEmpty(); c++) {
            int[] pick = all.remove(rng.nextInt(all.size()));
            StoredLine old = out.get(pick[0]).get(pick[1]);
            byte[] b = old.bytes();
            int bit = rng.nextInt(4 * 8, 16 * 8); // channel bytes 4..15: the line stays decodable
            b[bit / 8] ^= (byte) (1 << (bit % 8));
            out.get(pick[0]).set(pick[1], new StoredLine(old.index(), b, old.storedT()));
            corrupted.add(new int[] {old.index(), pick[0]});
        }
        return new Outcome(out, lost, corrupted);
    }

    private static boolean runOk(List<StoredLine> s, int i, int len, int netmote, List<List<Integer>> storedBy) {
        int first = s.get(i).index();
        if (first < 10) {
            return false;
        }
        Set<Integer> seen = new HashSet<>();
        for (int j = 0; j < len; j++) {
            StoredLine l = s.get(i + j);
            if (l.index() != first + j || !seen.add(l.index())) {
                return false;
            }
            for (int holder : storedBy.get(l.index())) {
                if (holder != netmote) {
                    return false;
                }
            }
            if (storedBy.get(l.index()).size() != 1) {
                return false;
            }
        }
        return true;
    }
}
