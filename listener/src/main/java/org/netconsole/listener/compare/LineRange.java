package org.netconsole.listener.compare;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;

/** An inclusive range of unwrapped lineSeq values. */
public record LineRange(long from, long to) {
    public LineRange {
        if (to < from) {
            throw new IllegalArgumentException("empty range " + from + ".." + to);
        }
    }

    public long count() {
        return to - from + 1;
    }

    /** Consecutive runs of {@code sortedSeqs} (ascending, distinct). */
    public static List<LineRange> runs(Collection<Long> sortedSeqs) {
        List<LineRange> out = new ArrayList<>();
        long start = -1;
        long prev = -1;
        for (long s : sortedSeqs) {
            if (start < 0) {
                start = s;
            } else if (s != prev + 1) {
                out.add(new LineRange(start, prev));
                start = s;
            }
            prev = s;
        }
        if (start >= 0) {
            out.add(new LineRange(start, prev));
        }
        return out;
    }

    public static long total(List<LineRange> ranges) {
        return ranges.stream().mapToLong(LineRange::count).sum();
    }

    @Override
    public String toString() {
        return from == to ? Long.toString(from) : from + "-" + to;
    }
}
