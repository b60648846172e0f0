package org.netconsole.core.reassembly;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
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
    private long arrivals;

    private record Copy(int seq16, Line line, long arrival) {
    }

    public void add(Message.Exfil exfil) {
        add(exfil.navmote(), exfil.session(), exfil.lineSeq(), exfil.line());
    }

    public void add(int navmote, int session, int lineSeq16, Line line) {
        if (lineSeq16 < 0 || lineSeq16 > 0xFFFF) {
            throw new IllegalArgumentException("lineSeq " + lineSeq16 + " is not 16-bit");
        }
        copies.computeIfAbsent(new SessionKey(navmote, session), k -> new ArrayList<>())
                .add(new Copy(lineSeq16, line, arrivals++));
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
        Copy[] byTick = arrived.toArray(new Copy[0]);
        // Same tick (header and an event at tick 0, retransmissions): keep lineSeq order modulo wrap
        // by sorting on arrival as a tie-break; unwrapping below orders them properly.
        Arrays.sort(byTick, Comparator.comparingInt((Copy c) -> c.line.tick()).thenComparingLong(c -> c.arrival));
        long[] unwrapped = new long[byTick.length];
        long prevSeq = -1;
        int prevTick = 0;
        long firstSeq = -1;
        int firstTick = 0;
        for (int i = 0; i < byTick.length; i++) {
            Copy c = byTick[i];
            long u;
            if (prevSeq < 0) {
                u = c.seq16; // the first copy in tick order: assume no wrap before it
                firstSeq = u;
                firstTick = c.line.tick();
            } else {
                // lines per tick so far: at most one per sample, events aside
                double rate = c.line.tick() > firstTick && prevSeq > firstSeq
                        ? Math.min(1.0, (double) (prevSeq - firstSeq) / (prevTick - firstTick == 0 ? 1 : prevTick - firstTick))
                        : 0.0;
                double predicted = prevSeq + rate * (c.line.tick() - prevTick);
                long base = Math.floorDiv((long) Math.floor(predicted), WRAP) * WRAP + c.seq16;
                u = base;
                for (long cand = base - WRAP; cand <= base + WRAP; cand += WRAP) {
                    if (cand >= 0 && Math.abs(cand - predicted) < Math.abs(u - predicted)) {
                        u = cand;
                    }
                }
                if (u < 0) {
                    u += WRAP;
                }
            }
            unwrapped[i] = u;
            if (u >= prevSeq) {
                prevSeq = u;
                prevTick = c.line.tick();
            }
        }
        // group copies of one unwrapped lineSeq
        Integer[] order = new Integer[byTick.length];
        for (int i = 0; i < order.length; i++) {
            order[i] = i;
        }
        Arrays.sort(order, Comparator.comparingLong((Integer i) -> unwrapped[i]).thenComparingLong(i -> byTick[i].arrival));
        List<Line> lines = new ArrayList<>();
        long[] seqs = new long[order.length];
        List<Conflict> conflicts = new ArrayList<>();
        List<SeqRange> gaps = new ArrayList<>();
        long expectedNext = 0;
        int i = 0;
        while (i < order.length) {
            long s = unwrapped[order[i]];
            int j = i;
            while (j < order.length && unwrapped[order[j]] == s) {
                j++;
            }
            Line kept = byTick[order[i]].line;
            if (j - i > 1) {
                kept = vote(s, byTick, order, i, j, conflicts);
            }
            if (s > expectedNext) {
                gaps.add(new SeqRange(expectedNext, s - 1));
            }
            seqs[lines.size()] = s;
            lines.add(kept);
            expectedNext = s + 1;
            i = j;
        }
        long received = lines.size();
        long expected = expectedNext;
        ReassemblyReport report = new ReassemblyReport(key, byTick.length, received, expected, expected - received,
                gaps, byTick.length - received, conflicts);
        return new SessionLines(key, lines, Arrays.copyOf(seqs, lines.size()), report);
    }

    /** Majority of the copies in order[i..j) (sorted by arrival); the first-arrived content wins a tie. */
    private static Line vote(long seq, Copy[] byTick, Integer[] order, int i, int j, List<Conflict> conflicts) {
        Map<Line, int[]> votes = new java.util.LinkedHashMap<>(); // records compare by content; insertion = arrival
        for (int k = i; k < j; k++) {
            votes.computeIfAbsent(byTick[order[k]].line, l -> new int[1])[0]++;
        }
        if (votes.size() == 1) {
            return byTick[order[i]].line;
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
