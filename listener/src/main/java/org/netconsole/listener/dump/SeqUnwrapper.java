package org.netconsole.listener.dump;

/**
 * Unwraps one session's 16-bit lineSeq in the order the listener hears it. The NavMote dumps its
 * lines in order and only goes back to retransmit recent ones, so the unwrapped value of each heard
 * lineSeq is the 65536-alias nearest to the latest one heard (right while the stream never jumps
 * by 32768 lines or more between two packets the listener hears). Not thread-safe.
 */
public final class SeqUnwrapper {
    private static final long WRAP = 1L << 16;
    private long last = -1;

    public long unwrap(int seq16) {
        if (last < 0) {
            last = seq16; // the first line heard: no wrap before it
            return last;
        }
        long base = Math.floorDiv(last, WRAP) * WRAP + seq16;
        long best = base;
        for (long cand = base - WRAP; cand <= base + WRAP; cand += WRAP) {
            if (cand >= 0 && Math.abs(cand - last) < Math.abs(best - last)) {
                best = cand;
            }
        }
        if (best > last) {
            last = best;
        }
        return best;
    }
}
