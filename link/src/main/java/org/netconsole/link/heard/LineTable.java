package org.netconsole.link.heard;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * What the listener heard of each line of one session, in pages of {@value #PAGE} lineSeqs held in
 * columns (about 40 bytes a line, whatever the number of transmissions; a page is made when one of
 * its lines is heard): a line sent again to the same NetMote adds to a count, not to a list. The
 * first two destination runs (101 x2, then 102 x1) and the first two NetMotes heard acknowledging
 * are kept in the page, more in small side maps, so the order heard stays exact. Not thread-safe:
 * {@link DumpTracker} locks it.
 */
final class LineTable {
    static final int PAGE = 1024;
    private static final byte PRESENT = 1;
    private static final byte HAS_BYTES = 2;
    private static final byte BYTES_DIFFER = 4;
    private static final byte HAS_DEST = 8;
    private static final byte HAS_DEST2 = 16;
    private static final byte HAS_ACK = 32;
    private static final byte HAS_ACK2 = 64;
    private static final int MAX_COUNT = 0xFFFF;

    /** One page of lines, column by column. */
    private static final class Page {
        final long[] lo = new long[PAGE];
        final long[] hi = new long[PAGE];
        final int[] transmissions = new int[PAGE];
        final byte[] flags = new byte[PAGE];
        final char[] dest = new char[PAGE];
        final char[] dest2 = new char[PAGE];
        final int[] dest2Count = new int[PAGE];
        final char[] acker = new char[PAGE];
        final char[] ackCount = new char[PAGE];
        final char[] acker2 = new char[PAGE];
        final char[] ack2Count = new char[PAGE];
        int present;
    }

    private final TreeMap<Long, Page> pages = new TreeMap<>();
    private final Map<Long, int[]> moreDestRuns = new HashMap<>(); // seq -> {dest, count, ...} after the 2nd run
    private final Map<Long, LinkedHashMap<Integer, Integer>> moreAckers = new HashMap<>(); // seq -> 3rd NetMote on
    private long size;
    private long maxSeq = -1;
    private long minSeq = -1;
    private long lastPage = Long.MIN_VALUE;
    private Page last;

    private Page page(long seq, boolean make) {
        long p = Math.floorDiv(seq, PAGE);
        if (p == lastPage) {
            return last;
        }
        Page pg = pages.get(p);
        if (pg == null) {
            if (!make) {
                return null;
            }
            pg = new Page();
            pages.put(p, pg);
        }
        lastPage = p;
        last = pg;
        return pg;
    }

    /** Marks {@code seq} heard and returns its page. */
    private Page heard(long seq) {
        if (seq < 0) {
            throw new IllegalArgumentException("lineSeq " + seq);
        }
        Page pg = page(seq, true);
        int i = (int) (seq % PAGE);
        if ((pg.flags[i] & PRESENT) == 0) {
            pg.flags[i] |= PRESENT;
            pg.present++;
            size++;
            maxSeq = Math.max(maxSeq, seq);
            minSeq = minSeq < 0 ? seq : Math.min(minSeq, seq);
        }
        return pg;
    }

    /** A NAV_DUMP of line {@code seq} (16 bytes {@code bytes}) addressed to {@code to}. */
    void dump(long seq, byte[] bytes, int to) {
        Page pg = heard(seq);
        int i = (int) (seq % PAGE);
        long l = 0;
        long h = 0;
        for (int k = 0; k < 8; k++) {
            l = l << 8 | (bytes[k] & 0xFF);
            h = h << 8 | (bytes[8 + k] & 0xFF);
        }
        if ((pg.flags[i] & HAS_BYTES) == 0) {
            pg.flags[i] |= HAS_BYTES;
            pg.lo[i] = l;
            pg.hi[i] = h;
        } else if (pg.lo[i] != l || pg.hi[i] != h) {
            pg.flags[i] |= BYTES_DIFFER;
        }
        pg.transmissions[i]++;
        char d = (char) to;
        int[] runs = moreDestRuns.get(seq);
        if ((pg.flags[i] & HAS_DEST) == 0) {
            pg.flags[i] |= HAS_DEST;
            pg.dest[i] = d;
        } else if ((pg.flags[i] & HAS_DEST2) == 0) {
            if (pg.dest[i] != d) {
                pg.flags[i] |= HAS_DEST2;
                pg.dest2[i] = d;
                pg.dest2Count[i] = 1;
            }
        } else if (runs == null && pg.dest2[i] == d) {
            pg.dest2Count[i]++;
        } else if (runs != null && runs[runs.length - 2] == to) {
            runs[runs.length - 1]++;
        } else {
            int[] more = runs == null ? new int[2] : Arrays.copyOf(runs, runs.length + 2);
            more[more.length - 2] = to;
            more[more.length - 1] = 1;
            moreDestRuns.put(seq, more);
        }
    }

    /** A NAV_DUMP_ACK of line {@code seq} by {@code netmote}; returns how many of its acks were heard before. */
    int ack(long seq, int netmote) {
        Page pg = heard(seq);
        int i = (int) (seq % PAGE);
        char n = (char) netmote;
        if ((pg.flags[i] & HAS_ACK) == 0) {
            pg.flags[i] |= HAS_ACK;
            pg.acker[i] = n;
            pg.ackCount[i] = 1;
            return 0;
        }
        if (pg.acker[i] == n) {
            return bump(pg.ackCount, i);
        }
        if ((pg.flags[i] & HAS_ACK2) == 0) {
            pg.flags[i] |= HAS_ACK2;
            pg.acker2[i] = n;
            pg.ack2Count[i] = 1;
            return 0;
        }
        if (pg.acker2[i] == n) {
            return bump(pg.ack2Count, i);
        }
        return moreAckers.computeIfAbsent(seq, x -> new LinkedHashMap<>(2)).merge(netmote, 1, Integer::sum) - 1;
    }

    private static int bump(char[] counts, int i) {
        int before = counts[i];
        if (before < MAX_COUNT) {
            counts[i]++;
        }
        return before;
    }

    boolean isEmpty() {
        return size == 0;
    }

    long size() {
        return size;
    }

    long maxSeq() {
        return maxSeq;
    }

    long minSeq() {
        return minSeq;
    }

    boolean present(long seq) {
        Page pg = seq < 0 ? null : page(seq, false);
        return pg != null && (pg.flags[(int) (seq % PAGE)] & PRESENT) != 0;
    }

    int transmissions(long seq) {
        return page(seq, false).transmissions[(int) (seq % PAGE)];
    }

    boolean acked(long seq) {
        return (page(seq, false).flags[(int) (seq % PAGE)] & HAS_ACK) != 0;
    }

    /** The NetMotes heard acknowledging line {@code seq} (present), in the order first heard. */
    List<Integer> ackers(long seq) {
        return new ArrayList<>(ackedBy(seq).keySet());
    }

    private Map<Integer, Integer> ackedBy(long seq) {
        Page pg = page(seq, false);
        int i = (int) (seq % PAGE);
        Map<Integer, Integer> by = new LinkedHashMap<>(2);
        if ((pg.flags[i] & HAS_ACK) != 0) {
            by.put((int) pg.acker[i], (int) pg.ackCount[i]);
        }
        if ((pg.flags[i] & HAS_ACK2) != 0) {
            by.put((int) pg.acker2[i], (int) pg.ack2Count[i]);
        }
        LinkedHashMap<Integer, Integer> more = moreAckers.get(seq);
        if (more != null) {
            by.putAll(more);
        }
        return by;
    }

    /** Line {@code seq} (present) as the immutable record, {@code settled} decided by the caller. */
    HeardLine line(long seq, boolean settled) {
        Page pg = page(seq, false);
        int i = (int) (seq % PAGE);
        int tx = pg.transmissions[i];
        List<Integer> to = new ArrayList<>(Math.max(1, tx));
        if ((pg.flags[i] & HAS_DEST) != 0) {
            int[] runs = moreDestRuns.get(seq);
            int later = (pg.flags[i] & HAS_DEST2) != 0 ? pg.dest2Count[i] : 0;
            for (int r = 0; runs != null && r < runs.length; r += 2) {
                later += runs[r + 1];
            }
            repeat(to, pg.dest[i], tx - later); // the first run has what the later ones do not
            if ((pg.flags[i] & HAS_DEST2) != 0) {
                repeat(to, pg.dest2[i], pg.dest2Count[i]);
            }
            for (int r = 0; runs != null && r < runs.length; r += 2) {
                repeat(to, runs[r], runs[r + 1]);
            }
        }
        byte[] bytes = null;
        int tick = -1;
        if ((pg.flags[i] & HAS_BYTES) != 0) {
            bytes = new byte[16];
            for (int k = 0; k < 8; k++) {
                bytes[k] = (byte) (pg.lo[i] >>> (56 - 8 * k));
                bytes[8 + k] = (byte) (pg.hi[i] >>> (56 - 8 * k));
            }
            tick = (bytes[1] & 0xFF) | (bytes[2] & 0xFF) << 8 | (bytes[3] & 0xFF) << 16; // PROTOCOL.md section 5
        }
        return new HeardLine(seq, tick, bytes, tx, to, ackedBy(seq), (pg.flags[i] & BYTES_DIFFER) != 0, settled);
    }

    private static void repeat(List<Integer> to, int d, int n) {
        for (int k = 0; k < n; k++) {
            to.add(d);
        }
    }

    /** The highest heard lineSeq below {@code seq}, or -1. */
    long before(long seq) {
        for (Map.Entry<Long, Page> e = pages.floorEntry(Math.floorDiv(seq - 1, PAGE));
                e != null;
                e = pages.lowerEntry(e.getKey())) {
            long base = e.getKey() * PAGE;
            for (int i = (int) Math.min(PAGE - 1, seq - 1 - base); i >= 0; i--) {
                if ((e.getValue().flags[i] & PRESENT) != 0) {
                    return base + i;
                }
            }
        }
        return -1;
    }

    /** The lowest heard lineSeq above {@code seq}, or -1. */
    long after(long seq) {
        for (Map.Entry<Long, Page> e = pages.ceilingEntry(Math.floorDiv(seq + 1, PAGE));
                e != null;
                e = pages.higherEntry(e.getKey())) {
            long base = e.getKey() * PAGE;
            for (int i = (int) Math.max(0, seq + 1 - base); i < PAGE; i++) {
                if ((e.getValue().flags[i] & PRESENT) != 0) {
                    return base + i;
                }
            }
        }
        return -1;
    }

    /** Every heard lineSeq, ascending. */
    void forEachSeq(java.util.function.LongConsumer each) {
        for (Map.Entry<Long, Page> e : pages.entrySet()) {
            long base = e.getKey() * PAGE;
            byte[] f = e.getValue().flags;
            for (int i = 0; i < PAGE; i++) {
                if ((f[i] & PRESENT) != 0) {
                    each.accept(base + i);
                }
            }
        }
    }
}
