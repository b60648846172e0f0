package org.netconsole.core.reassembly;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;

/** An inclusive range of unwrapped lineSeq values. */
public record SeqRange(long first, long last) {
    public SeqRange {
        if (last < first) {
            throw new IllegalArgumentException("empty range " + first + ".." + last);
        }
    }

    public long count() {
        return last - first + 1;
    }

    /** Consecutive runs of {@code sortedSeqs} (ascending, distinct). */
    public static List<SeqRange> runs(Collection<Long> sortedSeqs) {
        List<SeqRange> out = new ArrayList<>();
        long start = -1;
        long prev = -1;
        for (long s : sortedSeqs) {
            if (start < 0) {
                start = s;
            } else if (s != prev + 1) {
                out.add(new SeqRange(start, prev));
                start = s;
            }
            prev = s;
        }
        if (start >= 0) {
            out.add(new SeqRange(start, prev));
        }
        return out;
    }

    /** Number of lines in all of {@code ranges}. */
    public static long total(List<SeqRange> ranges) {
        return ranges.stream().mapToLong(SeqRange::count).sum();
    }

    /** Short form used in reports: "7" or "7-12". */
    @Override
    public String toString() {
        return first == last ? Long.toString(first) : first + "-" + last;
    }
}
