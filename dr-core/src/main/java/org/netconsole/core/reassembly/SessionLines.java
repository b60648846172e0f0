package org.netconsole.core.reassembly;

import java.util.List;
import org.netconsole.core.msg.Line;

/**
 * One session's distinct lines in lineSeq order. {@code seq[i]} is the unwrapped lineSeq of
 * {@code lines.get(i)}; the array is not copied, do not modify it.
 */
public record SessionLines(SessionKey key, List<Line> lines, long[] seq, ReassemblyReport report) {
    public SessionLines {
        lines = List.copyOf(lines);
        if (seq.length != lines.size()) {
            throw new IllegalArgumentException("seq and lines differ in length");
        }
    }

    /** The session header (line 0) if it arrived. */
    public java.util.Optional<Line.Header> header() {
        return !lines.isEmpty() && seq[0] == 0 && lines.get(0) instanceof Line.Header h
                ? java.util.Optional.of(h) : java.util.Optional.empty();
    }

    public int size() {
        return lines.size();
    }
}
