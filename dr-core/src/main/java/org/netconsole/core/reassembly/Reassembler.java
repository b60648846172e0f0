package org.netconsole.core.reassembly;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;

/**
 * Turns EXFIL lines, as they arrive from any number of NetMotes, into one ordered line stream
 * per (navmote, session) (ALGORITHM.md section 1). Feed with {@link #add}, then {@link #finish()};
 * {@code finish} does not consume the state, so a live view may call it repeatedly while lines
 * keep arriving. Not thread-safe: feed and finish from one thread.
 *
 * <p>lineSeq is 16 bits and wraps in long sessions (about 4 lines per second walking, so every
 * 4.5 hours; every 36 minutes in raw mode). Copies are unwrapped in tick order: each takes the
 * 65536-alias nearest to the value predicted from the previous line and the session's line rate.
 * This stays right as long as the prediction is off by less than 32768 lines. The 24-bit tick
 * itself wraps after 6.5 days at 30 Hz, which is longer than a NavMote's battery life.
 */
public final class Reassembler {
    private static final long WRAP = 1L << 16;

    private final Map<SessionKey, List<Copy>> copies = new HashMap<>();
    private int lastNavmote = -1;
    private int lastSession = -1;
    private List<Copy> lastList;

    private record Copy(int seq16, Line line) {
    }

    public void add(Message.Exfil exfil) {
        add(exfil.navmote(), exfil.session(), exfil.lineSeq(), exfil.line());
    }

    public void add(int navmote, int session, int lineSeq16, Line line) {
        if (lineSeq16 < 0 || lineSeq16 > 0xFFFF) {
            throw new IllegalArgumentException("lineSeq " + lineSeq16 + " is not 16-bit");
        }
        if (navmote != lastNavmote || session != lastSession) { // lines come in runs of one session
            lastList = copies.computeIfAbsent(new SessionKey(navmote, session), k -> new ArrayList<>());
            lastNavmote = navmote;
            lastSession = session;
        }
        lastList.add(new Copy(lineSeq16, line));
    }

    /** The sessions seen so far, in (navmote, session) order. */
    public List<SessionLines> finish() {
        List<SessionLines> out = new ArrayList<>();
        for (Map.Entry<SessionKey, List<Copy>> e : new TreeMap<>(copies).entrySet()) {
            out.add(reassemble(e.getKey(), e.getValue()));
        }
        return out;
    }

    /** Reassembles one session from its copies, in arrival order. */
    static SessionLines reassemble(SessionKey key, List<Copy> arrived) {
        int n = arrived.size();
        if (n >= 1L << 24) {
            throw new IllegalArgumentException("session " + key.label() + " has too many copies to reassemble");
        }
        // Primitive sorts (a 24-hour session has 350,000 copies): tick (24 bits) above the arrival index.
        long[] keys = new long[n];
        for (int i = 0; i < n; i++) {
            keys[i] = (long) arrived.get(i).line.tick() << 24 | i;
        }
        Arrays.sort(keys);
        long[] unwrapped = new long[n];
        long prevSeq = -1;
        int prevTick = 0;
        long firstSeq = -1;
        int firstTick = 0;
        for (int r = 0; r < n; r++) {
            int i = (int) (keys[r] & 0xFFFFFF);
            Copy c = arrived.get(i);
            int tick = c.line.tick();
            long u;
            if (prevSeq < 0) {
                u = c.seq16; // the first copy in tick order: assume no wrap before it
                firstSeq = u;
                firstTick = tick;
            } else {
                // lines per tick so far: at most one per sample, events aside
                double rate = prevTick > firstTick ? Math.min(1.0, (double) (prevSeq - firstSeq) / (prevTick - firstTick)) : 0.0;
                double predicted = prevSeq + rate * (tick - prevTick);
                long base = Math.floorDiv((long) Math.floor(predicted), WRAP) * WRAP + c.seq16;
                u = base;
                for (long cand = base - WRAP; cand <= base + WRAP; cand += WRAP) {
                    if (cand >= 0 && Math.abs(cand - predicted) < Math.abs(u - predicted)) {
                        u = cand;
                    }
                }
            }
            unwrapped[i] = u;
            if (u >= prevSeq) {
                prevSeq = u;
                prevTick = tick;
            }
        }
        // group copies of one unwrapped lineSeq, in arrival order within the group
        for (int i = 0; i < n; i++) {
            keys[i] = unwrapped[i] << 24 | i;
        }
        Arrays.sort(keys);
        List<Line> lines = new ArrayList<>();
        long[] seqs = new long[n];
        List<Conflict> conflicts = new ArrayList<>();
        List<SeqRange> gaps = new ArrayList<>();
        long expectedNext = 0;
        int r = 0;
        while (r < n) {
            long s = keys[r] >>> 24;
            int j = r;
            while (j < n && keys[j] >>> 24 == s) {
                j++;
            }
            Line kept = arrived.get((int) (keys[r] & 0xFFFFFF)).line;
            if (j - r > 1) {
                kept = vote(s, arrived, keys, r, j, conflicts);
            }
            if (s > expectedNext) {
                gaps.add(new SeqRange(expectedNext, s - 1));
            }
            seqs[lines.size()] = s;
            lines.add(kept);
            expectedNext = s + 1;
            r = j;
        }
        long received = lines.size();
        ReassemblyReport report = new ReassemblyReport(key, n, received, expectedNext, expectedNext - received,
                gaps, n - received, conflicts);
        return new SessionLines(key, lines, Arrays.copyOf(seqs, lines.size()), report);
    }

    /** Majority of the copies keys[i..j) (sorted by arrival); the first-arrived content wins a tie. */
    private static Line vote(long seq, List<Copy> arrived, long[] keys, int i, int j, List<Conflict> conflicts) {
        Line first = arrived.get((int) (keys[i] & 0xFFFFFF)).line;
        boolean same = true;
        for (int k = i + 1; k < j && same; k++) {
            same = first.equals(arrived.get((int) (keys[k] & 0xFFFFFF)).line);
        }
        if (same) {
            return first; // plain duplicates, the common case
        }
        Map<Line, int[]> votes = new java.util.LinkedHashMap<>(); // records compare by content; insertion = arrival
        for (int k = i; k < j; k++) {
            votes.computeIfAbsent(arrived.get((int) (keys[k] & 0xFFFFFF)).line, l -> new int[1])[0]++;
        }
        Line best = null;
        int bestVotes = -1;
        boolean tie = false;
        for (Map.Entry<Line, int[]> v : votes.entrySet()) {
            if (v.getValue()[0] > bestVotes) {
                best = v.getKey();
                bestVotes = v.getValue()[0];
                tie = false;
            } else if (v.getValue()[0] == bestVotes) {
                tie = true;
            }
        }
        // a tie with a later variant does not change the winner; say whether it was decided by majority
        conflicts.add(new Conflict(seq, j - i, votes.size(), bestVotes, !tie));
        return best;
    }
}
