package org.netconsole.link.compare;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.Reassembler;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.reassembly.SessionLines;

/**
 * {@link RelayUnwrapper} over dr-core's {@link Reassembler} (the one `process` uses): the reassembler
 * decides each distinct line's unwrapped lineSeq; every copy then takes the unwrapped value of the
 * kept line with its 16-bit lineSeq and the nearest tick (copies of one line share lineSeq and tick,
 * unless the bytes were corrupted, and then the nearest tick still names the right line).
 */
public final class ReassemblyUnwrapper implements RelayUnwrapper {
    private final Reassembler reassembler = new Reassembler();
    private final Map<SessionKey, Map<Key, Arrived>> sessions = new HashMap<>();
    private long copies;

    /** Identical copies: same lineSeq, bytes and origin NetMote. */
    private record Key(int seq16, long lo, long hi, int origin) {}

    /** The first of a set of identical copies, and how many came. */
    private static final class Arrived {
        final int tick;
        final int hops;
        final long offset;
        final byte[] bytes;
        int count = 1;

        Arrived(int tick, int hops, long offset, byte[] bytes) {
            this.tick = tick;
            this.hops = hops;
            this.offset = offset;
            this.bytes = bytes;
        }
    }

    @Override
    public void add(Message.Exfil e, long offset) {
        reassembler.add(e);
        copies++;
        byte[] b = e.line().encode();
        long lo = 0;
        long hi = 0;
        for (int i = 0; i < 8; i++) {
            lo = lo << 8 | (b[i] & 0xFF);
            hi = hi << 8 | (b[8 + i] & 0xFF);
        }
        Map<Key, Arrived> s =
                sessions.computeIfAbsent(new SessionKey(e.navmote(), e.session()), k -> new LinkedHashMap<>());
        Arrived a = s.get(new Key(e.lineSeq(), lo, hi, e.origin()));
        if (a == null) {
            s.put(new Key(e.lineSeq(), lo, hi, e.origin()), new Arrived(e.line().tick(), e.hops(), offset, b));
        } else {
            a.count++;
        }
    }

    @Override
    public long copies() {
        return copies;
    }

    @Override
    public Map<SessionKey, List<RelayCopy>> finish() {
        Map<SessionKey, List<RelayCopy>> out = new LinkedHashMap<>();
        for (SessionLines sl : reassembler.finish()) {
            // the kept lines sorted by 16-bit lineSeq: (seq16 << 40 | index)
            long[] seq = sl.seq();
            long[] by16 = new long[seq.length];
            int[] ticks = new int[seq.length];
            for (int i = 0; i < seq.length; i++) {
                by16[i] = (seq[i] & 0xFFFF) << 40 | i;
                ticks[i] = sl.lines().get(i).tick();
            }
            Arrays.sort(by16);
            List<RelayCopy> list = new ArrayList<>();
            for (Map.Entry<Key, Arrived> e : sessions.get(sl.key()).entrySet()) {
                Arrived a = e.getValue();
                long best = -1;
                long bestDist = Long.MAX_VALUE;
                for (int r = lowerBound(by16, (long) e.getKey().seq16() << 40);
                        r < by16.length && by16[r] >>> 40 == e.getKey().seq16();
                        r++) {
                    int i = (int) (by16[r] & 0xFFFFFFFFFFL);
                    long d = Math.abs((long) ticks[i] - a.tick);
                    if (d < bestDist) {
                        bestDist = d;
                        best = seq[i];
                    }
                }
                list.add(new RelayCopy(best, e.getKey().origin(), a.hops, a.bytes, a.offset, a.count));
            }
            out.put(sl.key(), list);
        }
        return out;
    }

    private static int lowerBound(long[] a, long key) {
        int lo = 0;
        int hi = a.length;
        while (lo < hi) {
            int m = (lo + hi) >>> 1;
            if (a[m] < key) {
                lo = m + 1;
            } else {
                hi = m;
            }
        }
        return lo;
    }
}
