package org.netconsole.listener.dump;

/**
 * Unwraps one session's 16-bit lineSeq in the order the listener hears it. The NavMote dumps its
 * lines in order and only goes back to retransmit recent ones, so a lineSeq takes the 65536-alias
 * nearest to where the stream should be now: the latest line heard, moved on by the ticks elapsed
 * times the session's line rate when the packet carries a tick (NAV_DUMP). The tick matters only
 * after a long silence of the listener (32768 lines or more, half an hour of raw mode); a
 * NAV_DUMP_ACK carries no tick and follows its NAV_DUMP closely, so for it the latest line heard
 * is the prediction. Not thread-safe.
 */
public final class SeqUnwrapper {
    private static final long WRAP = 1L << 16;
    private long first = -1;
    private int firstTick = -1;
    private long last = -1;
    private int lastTick = -1;

    /** For a packet without a tick (NAV_DUMP_ACK). */
    public long unwrap(int seq16) {
        return unwrap(seq16, -1);
    }

    /** @param tick the line's tick, or -1 when the packet carries none */
    public long unwrap(int seq16, int tick) {
        if (last < 0) {
            last = seq16; // the first line heard: no wrap before it
            first = last;
            if (tick >= 0) {
                firstTick = tick;
                lastTick = tick;
            }
            return last;
        }
        double predicted = last;
        if (tick >= 0 && lastTick >= 0 && tick > lastTick && lastTick > firstTick && last > first) {
            // lines per tick so far: at most one per sample (raw mode), about 1/8 with extrema
            double rate = Math.min(1.0, (double) (last - first) / (lastTick - firstTick));
            predicted = last + rate * (tick - lastTick);
        }
        long base = Math.floorDiv((long) Math.floor(predicted), WRAP) * WRAP + seq16;
        long best = base;
        for (long cand = base - WRAP; cand <= base + WRAP; cand += WRAP) {
            if (cand >= 0 && Math.abs(cand - predicted) < Math.abs(best - predicted)) {
                best = cand;
            }
        }
        if (best > last) {
            last = best;
            if (tick >= 0) {
                lastTick = tick;
            }
        }
        if (tick >= 0 && firstTick < 0) {
            firstTick = tick;
            first = best;
            lastTick = Math.max(lastTick, tick);
        }
        return best;
    }
}
