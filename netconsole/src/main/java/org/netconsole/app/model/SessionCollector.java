package org.netconsole.app.model;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.netconsole.core.msg.Line;
import org.netconsole.core.reassembly.SessionKey;

/**
 * Collects one session's lines as EXFIL packets bring them: unwraps the 16-bit lineSeq by
 * tick order (PROTOCOL.md section 5), keeps the first copy of each line, counts duplicates and
 * conflicting copies. Confined to the model's feeding thread.
 */
final class SessionCollector {
    private static final long WRAP = 1 << 16;

    private final SessionKey key;
    private final Map<Long, Line> lines = new HashMap<>();
    private final TreeMap<Integer, Long> seqByTick = new TreeMap<>();
    private final BitSet received = new BitSet();
    private final BitSet duplicated = new BitSet();
    private Line.Header header;
    private long highest = -1;
    private long duplicates;
    private long conflicts;
    private long firstMicros = -1;
    private long lastMicros = -1;

    SessionCollector(SessionKey key) {
        this.key = key;
    }

    void add(int lineSeq, Line line, long timeMicros) {
        long seq = unwrap(lineSeq, line.tick());
        if (seq > Integer.MAX_VALUE) {
            return; // beyond any real session (> 2^31 lines); cannot index it
        }
        Line old = lines.get(seq);
        if (old != null) {
            duplicates++;
            duplicated.set((int) seq);
            if (!Arrays.equals(old.encode(), line.encode())) {
                conflicts++;
            }
            return;
        }
        lines.put(seq, line);
        seqByTick.put(line.tick(), seq);
        received.set((int) seq);
        highest = Math.max(highest, seq);
        if (line instanceof Line.Header h && seq == 0) {
            header = h;
        }
        if (firstMicros < 0) {
            firstMicros = timeMicros;
        }
        lastMicros = Math.max(lastMicros, timeMicros);
    }

    /**
     * The unwrapped sequence number: lines are numbered in tick order, so the line must fall between
     * its tick-order neighbours; of the candidates {@code lineSeq + k * 65536} take the first at or
     * after the preceding line's number.
     */
    long unwrap(int lineSeq, int tick) {
        Map.Entry<Integer, Long> before = seqByTick.floorEntry(tick);
        if (before != null) {
            long base = before.getValue();
            long k = Math.floorDiv(base - lineSeq, WRAP);
            long c = lineSeq + k * WRAP;
            return c < base ? c + WRAP : c;
        }
        Map.Entry<Integer, Long> after = seqByTick.ceilingEntry(tick);
        if (after != null) {
            long base = after.getValue();
            long c = lineSeq + Math.floorDiv(base - lineSeq, WRAP) * WRAP;
            return Math.max(c, 0);
        }
        return lineSeq;
    }

    SessionKey key() {
        return key;
    }

    long lastMicros() {
        return lastMicros;
    }

    /** The lines held, in lineSeq order. */
    List<Line> lines() {
        List<Line> out = new ArrayList<>(lines.size());
        for (int i = received.nextSetBit(0); i >= 0; i = received.nextSetBit(i + 1)) {
            out.add(lines.get((long) i));
        }
        return out;
    }

    SessionSummary summary(boolean exfiltrating) {
        long expected = highest + 1;
        List<SessionSummary.Range> gaps = new ArrayList<>();
        int i = received.nextClearBit(0);
        while (i < expected) {
            int next = received.nextSetBit(i);
            long last = next < 0 ? expected - 1 : next - 1;
            gaps.add(new SessionSummary.Range(i, last));
            if (next < 0) {
                break;
            }
            i = received.nextClearBit(next);
        }
        return new SessionSummary(
                key,
                header,
                received.cardinality(),
                expected,
                gaps,
                duplicated.cardinality(),
                duplicates,
                conflicts,
                firstMicros,
                lastMicros,
                exfiltrating);
    }
}
