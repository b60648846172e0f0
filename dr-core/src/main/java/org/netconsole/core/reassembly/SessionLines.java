package org.netconsole.core.reassembly;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.netconsole.core.msg.Line;

/**
 * One session's distinct lines in lineSeq order. {@code seq[i]} is the unwrapped lineSeq of
 * {@code lines.get(i)}; the array is not copied, do not modify it.
 */
public record SessionLines(SessionKey key, List<Line> lines, long[] seq, ReassemblyReport report) {
    public SessionLines {
        lines = LineColumns.copyOf(lines); // immutable, and compact: a day's session has 350,000 lines
        if (seq.length != lines.size()) {
            throw new IllegalArgumentException("seq and lines differ in length");
        }
    }

    /** The session header (line 0) if it arrived. */
    public java.util.Optional<Line.Header> header() {
        return !lines.isEmpty() && seq[0] == 0 && lines.get(0) instanceof Line.Header h
                ? java.util.Optional.of(h)
                : java.util.Optional.empty();
    }

    public int size() {
        return lines.size();
    }

    // Per-line accessors: read from the packed columns, without a Line record per read (a day's session is
    // read this way by a dozen passes).

    private LineColumns columns() {
        return (LineColumns) lines;
    }

    /** {@code lines().get(i).tick()}. */
    public int tick(int i) {
        return columns().tick(i);
    }

    /** {@code lines().get(i).kind()}: 'H', 'M', 'm', 'R' or 'E'. */
    public char kind(int i) {
        return columns().kind(i);
    }

    /** Whether line i is a sample ('M', 'm' or 'R'). */
    public boolean isSample(int i) {
        char k = kind(i);
        return k == 'M' || k == 'm' || k == 'R';
    }

    /**
     * Channel {@code c} of sample line i, in line units: 0 ax, 1 ay, 2 az (milli-g), 3 mx, 4 my, 5 mz (10 nT), as
     * {@link Line.Sample}'s components.
     */
    public int channel(int i, int c) {
        if (c < 0 || c > 5) {
            throw noChannel(c); // apart: this stays under C1's inlining limit (called per line and channel)
        }
        return columns().i16(i, c * 2 + 4); // in this order four stack slots, which C1 allows an inlinee
    }

    private static IndexOutOfBoundsException noChannel(int c) {
        return new IndexOutOfBoundsException("channel " + c);
    }

    /**
     * The first event line ('E') from line {@code from} on; -1 if none. Over {@link #CHUNK} lines a call: compiled by
     * invocation, where one loop over a day's 262,000 lines ran interpreted until its OSR compile.
     */
    public int nextEvent(int from) {
        int n = lines.size();
        for (int k = from; k < n; k += CHUNK) {
            int e = eventIn(k, Math.min(n, k + CHUNK));
            if (e >= 0) {
                return e;
            }
        }
        return -1;
    }

    private int eventIn(int from, int to) {
        for (int i = from; i < to; i++) {
            if (kind(i) == 'E') {
                return i;
            }
        }
        return -1;
    }

    /** The code of event line i ({@link Line.Event#code()}). */
    public int eventCode(int i) {
        return columns().byteAt(i, 4);
    }

    /** Whether line i is a sample the sensor can report ({@link Line.Sample#readable()}). */
    public boolean readableSample(int i) {
        return isSample(i) && Line.Sample.readable(kind(i) == 'R', channel(i, 0), channel(i, 1), channel(i, 2));
    }

    /**
     * lineSeq of the implausible sample lines: az beyond what the sensor can report
     * ({@link Line.Sample#readable()}, {@link org.netconsole.core.msg.SensorRange}), ascending.
     */
    public List<Long> implausibleSeqs() {
        List<Long> out = new ArrayList<>();
        int n = lines.size();
        for (int from = 0; from < n; from += CHUNK) {
            implausibleSeqs(from, Math.min(n, from + CHUNK), out);
        }
        return out;
    }

    /**
     * {@link #implausibleSeqs()} of lines {@code from} to {@code to} (exclusive), added to {@code out}. A method over
     * {@value #CHUNK} lines a call: compiled by invocation after a hundred calls, where one loop over a day's 262,000
     * lines ran interpreted until its OSR compile.
     */
    private void implausibleSeqs(int from, int to, List<Long> out) {
        for (int i = from; i < to; i++) {
            if (isSample(i) && !readableSample(i)) {
                out.add(seq[i]);
            }
        }
    }

    private static final int CHUNK = 64;

    /**
     * These lines as step detection and gap compensation see them: the {@link #implausibleSeqs()} lines
     * taken out and counted as missing (in {@code missing} and {@code missingRanges}), exactly as if the
     * radio had lost them, so the lost-line rules apply to them: a corrupted az is nothing a step
     * can use ({@link org.netconsole.core.msg.SensorRange}). This object itself when there are none.
     */
    public SessionLines implausibleAsLost() {
        return implausibleAsLost(implausibleSeqs());
    }

    /** {@link #implausibleAsLost()} when {@code bad} is already known: these lines' {@link #implausibleSeqs()}. */
    public SessionLines implausibleAsLost(List<Long> bad) {
        if (bad.isEmpty()) {
            return this;
        }
        int[] keptAt = new int[lines.size() - bad.size()];
        long[] keptSeq = new long[keptAt.length];
        for (int i = 0, j = 0, b = 0; i < lines.size(); i++) {
            if (b < bad.size() && bad.get(b) == seq[i]) {
                b++;
                continue;
            }
            keptAt[j] = i;
            keptSeq[j++] = seq[i];
        }
        List<Line> kept = columns().subset(keptAt);
        List<SeqRange> ranges = new ArrayList<>(report.missingRanges());
        for (SeqRange r : SeqRange.runs(bad)) {
            ranges.add(r);
        }
        ranges.sort(Comparator.comparingLong(SeqRange::first));
        List<SeqRange> merged = new ArrayList<>();
        for (SeqRange r : ranges) { // a corrupted line next to a lost one makes one longer hole
            SeqRange last = merged.isEmpty() ? null : merged.get(merged.size() - 1);
            if (last != null && r.first() <= last.last() + 1) {
                merged.set(merged.size() - 1, new SeqRange(last.first(), Math.max(last.last(), r.last())));
            } else {
                merged.add(r);
            }
        }
        ReassemblyReport r = report;
        return new SessionLines(
                key,
                kept,
                keptSeq,
                new ReassemblyReport(
                        r.key(),
                        r.copies(),
                        r.received() - bad.size(),
                        r.expected(),
                        r.missing() + bad.size(),
                        merged,
                        r.duplicates(),
                        r.conflicts()));
    }
}
