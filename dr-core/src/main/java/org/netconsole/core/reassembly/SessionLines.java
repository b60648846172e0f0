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

    /**
     * lineSeq of the implausible sample lines: az beyond what the sensor can report
     * ({@link Line.Sample#readable()}, {@link org.netconsole.core.msg.SensorRange}), ascending.
     */
    public List<Long> implausibleSeqs() {
        List<Long> out = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i) instanceof Line.Sample s && !s.readable()) {
                out.add(seq[i]);
            }
        }
        return out;
    }

    /**
     * These lines as step detection and gap compensation see them: the {@link #implausibleSeqs()} lines
     * taken out and counted as missing (in {@code missing} and {@code missingRanges}), exactly as if the
     * radio had lost them, so the lost-line rules apply to them: a corrupted az is nothing a step
     * can use ({@link org.netconsole.core.msg.SensorRange}). This object itself when there are none.
     */
    public SessionLines implausibleAsLost() {
        List<Long> bad = implausibleSeqs();
        if (bad.isEmpty()) {
            return this;
        }
        List<Line> kept = new ArrayList<>(lines.size() - bad.size());
        long[] keptSeq = new long[lines.size() - bad.size()];
        for (int i = 0, j = 0, b = 0; i < lines.size(); i++) {
            if (b < bad.size() && bad.get(b) == seq[i]) {
                b++;
                continue;
            }
            kept.add(lines.get(i));
            keptSeq[j++] = seq[i];
        }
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
