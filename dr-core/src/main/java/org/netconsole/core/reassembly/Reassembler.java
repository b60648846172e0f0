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
 * <p>Copies are counted as they arrive: each distinct (lineSeq, 16 line bytes) is kept once, with
 * how many copies of it came, so memory grows with the distinct lines of a session (about 30 bytes
 * each while reading, a {@link Line} each in the result) and not with the copies received (a line
 * relayed by eight NetMotes costs what one does).
 *
 * <p>lineSeq is 16 bits and wraps in long sessions (about 4 lines per second walking, so every
 * 4.5 hours; every 36 minutes in raw mode). Copies are unwrapped in tick order: each takes the
 * 65536-alias nearest to the value predicted from the previous line and the session's line rate.
 * This stays right as long as the prediction is off by less than 32768 lines. The 24-bit tick
 * itself wraps after 6.5 days at 30 Hz, which is longer than a NavMote's battery life.
 */
public final class Reassembler {
    private static final long WRAP = 1L << 16;

    private final Map<SessionKey, Copies> copies = new HashMap<>();
    private int lastNavmote = -1;
    private int lastSession = -1;
    private Copies last;
    private int firstCapacity; // the capacity hint, for the first session only (a capture is mostly one session)
    private final byte[] scratch = new byte[Line.SIZE]; // each line's bytes while it is packed

    /**
     * The distinct copies of one session, in order of first arrival: the line bytes as two longs,
     * the 16-bit lineSeq and how many copies came; an open-addressing index finds a repeat.
     */
    private static final class Copies {
        long[] lo;
        long[] hi;
        char[] seq16;
        int[] count;
        int size;
        long total;
        int[] index; // entry + 1, 0 free

        Copies(int capacity) {
            lo = new long[capacity];
            hi = new long[capacity];
            seq16 = new char[capacity];
            count = new int[capacity];
            index = new int[Integer.highestOneBit(capacity) * 4]; // at most half full
        }

        void add(int seq, byte[] line, int off) {
            long l = LineColumns.high(line, off);
            long h = LineColumns.high(line, off + 8);
            total++;
            int e = probe(index, seq, l, h);
            if (e >= 0) {
                count[e]++;
            } else {
                append(seq, l, h, -e - 1);
            }
        }

        /**
         * The entry of the line (seq, l, h) in {@code idx}, or -(slot + 1) of the free slot it goes to. A line's
         * probe starts in its lineSeq's own run of slots (length / 65536, at least 2), the line's hash picking one:
         * lines come in lineSeq order and their copies soon after them, so the probes walk the index in order, a
         * cache line at a time, where a hash over the whole index made a cache miss of almost every line (most of
         * the reassembly of a day's 262,000; a day holds each lineSeq four times, its wraps, in a run of 16). A full
         * run goes on from a slot the hash picks anywhere (so lines that all claim one lineSeq cost no more than
         * before). With no removals a line is at the first slot of its sequence that was free: found before the
         * first free one. Which slot only decides how soon it is found: the entries and their order are the same.
         */
        private int probe(int[] idx, int seq, long l, long h) {
            int mask = idx.length - 1;
            int run = Math.max(2, idx.length >>> 16); // a power of two, as the index's length
            int x = hash(seq, l, h);
            int start = (seq * run) & mask;
            for (int k = 0; k < run; k++) {
                int slot = start + ((x + k) & (run - 1));
                int e = idx[slot] - 1;
                if (e < 0) {
                    return -slot - 1;
                }
                if (lo[e] == l && hi[e] == h && seq16[e] == seq) {
                    return e;
                }
            }
            for (int slot = (x >>> 16) & mask; ; slot = (slot + 1) & mask) {
                int e = idx[slot] - 1;
                if (e < 0) {
                    return -slot - 1;
                }
                if (lo[e] == l && hi[e] == h && seq16[e] == seq) {
                    return e;
                }
            }
        }

        private void append(int seq, long l, long h, int slot) {
            if (size == lo.length) {
                int n = 2 * size;
                lo = Arrays.copyOf(lo, n);
                hi = Arrays.copyOf(hi, n);
                seq16 = Arrays.copyOf(seq16, n);
                count = Arrays.copyOf(count, n);
            }
            lo[size] = l;
            hi[size] = h;
            seq16[size] = (char) seq;
            count[size] = 1;
            index[slot] = ++size;
            if (2 * size > index.length) {
                rehash();
            }
        }

        private void rehash() {
            int[] bigger = new int[2 * index.length];
            for (int e = 0; e < size; e++) { // distinct lines: each probe ends at a free slot
                bigger[-probe(bigger, seq16[e], lo[e], hi[e]) - 1] = e + 1;
            }
            index = bigger;
        }

        private static int hash(int seq, long l, long h) {
            long x = l * 0x9E3779B97F4A7C15L ^ Long.rotateLeft(h * 0xC2B2AE3D27D4EB4FL, 31) ^ seq;
            x ^= x >>> 29;
            return (int) (x ^ x >>> 32);
        }

        /** Entry {@code e}'s tick: line bytes 1..3, little-endian (PROTOCOL.md section 5). */
        int tick(int e) {
            return LineColumns.tickOf(lo[e]);
        }
    }

    /** A reassembler whose columns grow as lines come. */
    public Reassembler() {
        this(0);
    }

    /**
     * A reassembler whose first session is sized for {@code lineCapacityHint} distinct lines, so that it does
     * not grow by copying (a 24-hour session has 300,000): an upper bound such as a capture's bytes over
     * an EXFIL payload's. Capped at {@link #MAX_HINT} lines and at a sixteenth of the heap (a capture of many copies
     * must still fit where its distinct lines do); beyond the hint the columns grow.
     */
    public Reassembler(long lineCapacityHint) {
        long heapLines = Runtime.getRuntime().maxMemory() / 16 / BYTES_PER_LINE;
        firstCapacity = (int) Math.max(INITIAL_CAPACITY, Math.min(Math.min(MAX_HINT, heapLines), lineCapacityHint));
    }

    /** What a line's entry costs sized in advance: the columns (22 bytes) and up to four index slots. */
    private static final int BYTES_PER_LINE = 22 + 16;

    /** A session's columns without a hint, in lines; they double as lines come. */
    private static final int INITIAL_CAPACITY = 64;

    /** The largest capacity hint taken (524,288 lines: 11.5 MB of columns, 8 MB index). */
    public static final int MAX_HINT = 1 << 19;

    public void add(Message.Exfil exfil) {
        add(exfil.navmote(), exfil.session(), exfil.lineSeq(), exfil.line());
    }

    public void add(int navmote, int session, int lineSeq16, Line line) {
        line.encodeInto(scratch);
        add(navmote, session, lineSeq16, scratch, 0);
    }

    /**
     * A line as its 16 bytes at {@code line[off]}, as received (a valid line: one {@link Line} decodes from and
     * encodes back to), so that a capture's reader makes no record per line.
     */
    public void add(int navmote, int session, int lineSeq16, byte[] line, int off) {
        if (lineSeq16 < 0 || lineSeq16 > 0xFFFF) {
            throw new IllegalArgumentException("lineSeq " + lineSeq16 + " is not 16-bit");
        }
        if (navmote != lastNavmote || session != lastSession) { // lines come in runs of one session
            SessionKey key = new SessionKey(navmote, session);
            last = copies.get(key);
            if (last == null) {
                last = new Copies(firstCapacity);
                firstCapacity = INITIAL_CAPACITY;
                copies.put(key, last);
            }
            lastNavmote = navmote;
            lastSession = session;
        }
        last.add(lineSeq16, line, off);
    }

    /** The sessions seen so far, in (navmote, session) order. */
    public List<SessionLines> finish() {
        List<SessionLines> out = new ArrayList<>();
        for (Map.Entry<SessionKey, Copies> e : new TreeMap<>(copies).entrySet()) {
            out.add(reassemble(e.getKey(), e.getValue()));
        }
        return out;
    }

    /**
     * {@code Arrays.sort(keys)}, for non-negative keys (here a value above the arrival index) a radix sort over the
     * bits that differ, 11 at a time. A day's session, 262,000 lines arriving out of tick order through several
     * NetMotes, sorts in a few passes where the comparison sort took 20 ms on the critical path; longs have one sorted
     * order, so the result is the same array.
     */
    static void sortKeys(long[] keys) {
        int n = keys.length;
        long or = 0;
        long and = -1;
        for (long k : keys) {
            or |= k;
            and &= k;
        }
        if (n < RADIX_FROM || or < 0) {
            Arrays.sort(keys);
            return;
        }
        long varying = or ^ and;
        long[] from = keys;
        long[] to = new long[n];
        int[] count = new int[1 << RADIX_BITS];
        int top = 64 - Long.numberOfLeadingZeros(varying);
        for (int shift = 0; shift < top; shift += RADIX_BITS) {
            if (((varying >>> shift) & RADIX_MASK) == 0) {
                continue; // every key has the same digit here
            }
            Arrays.fill(count, 0);
            for (int i = 0; i < n; i++) {
                count[(int) (from[i] >>> shift) & RADIX_MASK]++;
            }
            int sum = 0;
            for (int d = 0; d < count.length; d++) {
                int c = count[d];
                count[d] = sum;
                sum += c;
            }
            for (int i = 0; i < n; i++) {
                long k = from[i];
                to[count[(int) (k >>> shift) & RADIX_MASK]++] = k;
            }
            long[] t = from;
            from = to;
            to = t;
        }
        if (from != keys) {
            System.arraycopy(from, 0, keys, 0, n);
        }
    }

    private static final int RADIX_BITS = 11;
    private static final int RADIX_MASK = (1 << RADIX_BITS) - 1;
    /** Fewer keys sort as quickly by comparison. */
    static final int RADIX_FROM = 4096;

    /** Reassembles one session from its distinct copies, in order of first arrival. */
    private static SessionLines reassemble(SessionKey key, Copies c) {
        int n = c.size;
        if (n >= 1L << 24) {
            throw new IllegalArgumentException("session " + key.label() + " has too many distinct lines to reassemble");
        }
        // Primitive sorts (a 24-hour session has 350,000 lines): tick (24 bits) above the arrival index.
        long[] keys = new long[n];
        for (int i = 0; i < n; i++) {
            keys[i] = (long) c.tick(i) << 24 | i;
        }
        sortKeys(keys);
        long[] unwrapped = new long[n];
        long prevSeq = -1;
        int prevTick = 0;
        long firstSeq = -1;
        int firstTick = 0;
        for (int r = 0; r < n; r++) {
            int i = (int) (keys[r] & 0xFFFFFF);
            int tick = c.tick(i);
            long u;
            if (prevSeq < 0) {
                u = c.seq16[i]; // the first copy in tick order: assume no wrap before it
                firstSeq = u;
                firstTick = tick;
            } else {
                // lines per tick so far: at most one per sample, events aside
                double rate = prevTick > firstTick
                        ? Math.min(1.0, (double) (prevSeq - firstSeq) / (prevTick - firstTick))
                        : 0.0;
                double predicted = prevSeq + rate * (tick - prevTick);
                long base = Math.floorDiv(floor(predicted), WRAP) * WRAP + c.seq16[i];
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
        // group the variants of one unwrapped lineSeq, in arrival order within the group
        for (int i = 0; i < n; i++) {
            keys[i] = unwrapped[i] << 24 | i;
        }
        sortKeys(keys);
        LineColumns.Builder lines = new LineColumns.Builder(n); // a line that was decoded once decodes again
        long[] seqs = unwrapped; // read no more: the keys hold it
        int kept = 0;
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
            int best = (int) (keys[r] & 0xFFFFFF);
            if (j - r > 1) {
                best = vote(s, c, keys, r, j, conflicts);
            }
            if (s > expectedNext) {
                gaps.add(new SeqRange(expectedNext, s - 1));
            }
            seqs[kept++] = s;
            lines.add(c.lo[best], c.hi[best]);
            expectedNext = s + 1;
            r = j;
        }
        ReassemblyReport report = new ReassemblyReport(
                key, c.total, kept, expectedNext, expectedNext - kept, gaps, c.total - kept, conflicts);
        return new SessionLines(key, lines.build(), kept == n ? seqs : Arrays.copyOf(seqs, kept), report);
    }

    /**
     * {@code (long) Math.floor(x)} for a finite x within the range of long: process's JIT (C1) has no intrinsic for
     * Math.floor and calls StrictMath's, once a line (30 ms a day's session).
     */
    static long floor(double x) {
        long f = (long) x;
        return f > x ? f - 1 : f;
    }

    /**
     * The variant of keys[i..j) (distinct contents, sorted by first arrival) with the most copies;
     * the first-arrived one wins a tie.
     */
    private static int vote(long seq, Copies c, long[] keys, int i, int j, List<Conflict> conflicts) {
        int best = -1;
        int bestVotes = -1;
        boolean tie = false;
        int copies = 0;
        for (int k = i; k < j; k++) {
            int e = (int) (keys[k] & 0xFFFFFF);
            copies += c.count[e];
            if (c.count[e] > bestVotes) {
                best = e;
                bestVotes = c.count[e];
                tie = false;
            } else if (c.count[e] == bestVotes) {
                tie = true;
            }
        }
        // a tie with a later variant does not change the winner; say whether it was decided by majority
        conflicts.add(new Conflict(seq, copies, j - i, bestVotes, !tie));
        return best;
    }
}
