package org.netconsole.core.reassembly;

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
}
