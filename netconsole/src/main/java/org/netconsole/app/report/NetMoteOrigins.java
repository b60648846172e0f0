package org.netconsole.app.report;

import java.util.ArrayList;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.reassembly.SessionLines;

/**
 * Which NetMote's EEPROM each line that reached the PC came from (the EXFIL {@code origin}), per
 * session: fed every EXFIL copy as it is read, then asked for a session's rows once reassembly has
 * numbered its lines. A copy is 8 bytes here (origin, hops, 16-bit lineSeq, tick), so a 24-hour
 * capture costs a few MB. One thread at a time.
 */
public final class NetMoteOrigins {
    private final Map<SessionKey, long[]> copies = new HashMap<>();
    private final Map<SessionKey, Integer> counts = new HashMap<>();

    /**
     * One NetMote's part in a session.
     *
     * @param netMote  the NetMote (EXFIL origin)
     * @param copies   EXFIL copies of the session's lines that came from it
     * @param lines    distinct lines among them
     * @param repeats  copies beyond the first of a line from this NetMote (sent twice over the backbone): copies - lines
     * @param shared   of its lines, those another NetMote delivered too (the NavMote dumped them twice)
     * @param hopsMin  fewest hops a copy took to the RelayMote
     * @param hopsMax  most hops
     * @param ranges   its lines as unwrapped lineSeq runs
     */
    public record Row(
            int netMote,
            long copies,
            long lines,
            long repeats,
            long shared,
            int hopsMin,
            int hopsMax,
            List<SeqRange> ranges) {
        public Row {
            ranges = List.copyOf(ranges);
        }
    }

    public void add(Message.Exfil e) {
        SessionKey key = new SessionKey(e.navmote(), e.session());
        long packed = (long) e.origin() << 48
                | (long) e.hops() << 40
                | (long) e.lineSeq() << 24
                | e.line().tick();
        int n = counts.getOrDefault(key, 0);
        long[] a = copies.get(key);
        if (a == null || n == a.length) {
            a = a == null ? new long[64] : java.util.Arrays.copyOf(a, a.length * 2);
            copies.put(key, a);
        }
        a[n] = packed;
        counts.put(key, n + 1);
    }

    /**
     * The NetMotes of session {@code s}, by id. Each copy takes the unwrapped lineSeq of the kept line with its
     * 16-bit lineSeq and the nearest tick (copies of a line share both unless its bytes were corrupted).
     */
    public List<Row> rows(SessionLines s) {
        long[] a = copies.get(s.key());
        int n = counts.getOrDefault(s.key(), 0);
        if (a == null) {
            return List.of();
        }
        Map<Integer, List<long[]>> bySeq16 = new HashMap<>();
        for (int i = 0; i < s.size(); i++) {
            bySeq16.computeIfAbsent((int) (s.seq()[i] & 0xFFFF), k -> new ArrayList<>(1))
                    .add(new long[] {s.seq()[i], s.lines().get(i).tick()});
        }
        Map<Integer, BitSet> linesOf = new TreeMap<>();
        Map<Integer, long[]> stats = new HashMap<>(); // copies, hopsMin, hopsMax
        BitSet seen = new BitSet();
        BitSet twice = new BitSet(); // delivered by two or more NetMotes
        for (int i = 0; i < n; i++) {
            int origin = (int) (a[i] >>> 48);
            int hops = (int) (a[i] >>> 40 & 0xFF);
            int seq16 = (int) (a[i] >>> 24 & 0xFFFF);
            long tick = a[i] & 0xFFFFFF;
            long seq = unwrapped(bySeq16.get(seq16), tick);
            if (seq < 0 || seq > Integer.MAX_VALUE) {
                continue; // a line reassembly did not keep (none of its copies numbered)
            }
            BitSet mine = linesOf.computeIfAbsent(origin, k -> new BitSet());
            if (!mine.get((int) seq)) {
                if (seen.get((int) seq)) {
                    twice.set((int) seq);
                }
                seen.set((int) seq);
                mine.set((int) seq);
            }
            long[] st = stats.computeIfAbsent(origin, k -> new long[] {0, Long.MAX_VALUE, Long.MIN_VALUE});
            st[0]++;
            st[1] = Math.min(st[1], hops);
            st[2] = Math.max(st[2], hops);
        }
        List<Row> out = new ArrayList<>();
        for (Map.Entry<Integer, BitSet> e : linesOf.entrySet()) {
            BitSet mine = e.getValue();
            long[] st = stats.get(e.getKey());
            BitSet shared = (BitSet) mine.clone();
            shared.and(twice);
            out.add(new Row(
                    e.getKey(),
                    st[0],
                    mine.cardinality(),
                    st[0] - mine.cardinality(),
                    shared.cardinality(),
                    (int) st[1],
                    (int) st[2],
                    runs(mine)));
        }
        return out;
    }

    private static long unwrapped(List<long[]> candidates, long tick) {
        if (candidates == null) {
            return -1;
        }
        long best = -1;
        long bestDist = Long.MAX_VALUE;
        for (long[] c : candidates) {
            long d = Math.abs(c[1] - tick);
            if (d < bestDist) {
                bestDist = d;
                best = c[0];
            }
        }
        return best;
    }

    static List<SeqRange> runs(BitSet b) {
        List<SeqRange> out = new ArrayList<>();
        for (int i = b.nextSetBit(0); i >= 0; ) {
            int end = b.nextClearBit(i);
            out.add(new SeqRange(i, end - 1L));
            i = b.nextSetBit(end);
        }
        return out;
    }
}
