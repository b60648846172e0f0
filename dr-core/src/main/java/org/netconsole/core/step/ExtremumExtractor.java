package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.msg.Line;

/**
 * Candidate extrema from a session's lines, in lineSeq order: 'M'/'m' lines as they are
 * (already averaged on board), and 'R' raw lines through the NavMote's own rule applied on the
 * PC (PROTOCOL.md section 5): 8-sample moving average, sign of its backward difference (zero keeps
 * the previous sign), + to - emits a maximum for the previous sample, - to + a minimum.
 * A raw sample missing from the stream restarts the average, so no mean spans lost data.
 *
 * <p>A sample line whose az the sensor cannot report ({@link Line.Sample#readable()}) was corrupted
 * after the NavMote wrote it; it is skipped, which makes it a lost line for everything downstream (the
 * lineSeq jumps, a raw average restarts). {@code SessionLines.implausibleAsLost()} is the same for gap
 * compensation.
 */
public final class ExtremumExtractor {
    static final int WINDOW = 8;

    private ExtremumExtractor() {}

    public static List<Extremum> extract(List<Line> lines, long[] seq) {
        List<Extremum> out = new ArrayList<>();
        RawState raw = new RawState();
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i) instanceof Line.Sample s && s.readable()) {
                switch (s.sampleKind()) {
                    case MAX, MIN ->
                        out.add(new Extremum(
                                s.sampleKind() == Line.SampleKind.MAX,
                                s.tick(),
                                seq[i],
                                s.ax() * Extremum.MS2_PER_MG,
                                s.ay() * Extremum.MS2_PER_MG,
                                s.az() * Extremum.MS2_PER_MG,
                                s.mx() * Extremum.UT_PER_UNIT,
                                s.my() * Extremum.UT_PER_UNIT,
                                s.mz() * Extremum.UT_PER_UNIT));
                    case RAW -> raw.add(s, seq[i], out);
                }
            }
        }
        return out;
    }

    /** The PC-side twin of the on-board FIFO; works in integer line units so sums are exact. */
    private static final class RawState {
        private final int[][] fifo = new int[WINDOW][6];
        private final long[] fifoSeq = new long[WINDOW];
        private int count;
        private int lastTick = -1;
        private final long[] sum = new long[6];
        private long prevAvgAz; // 8x the average, to stay in integers
        private final long[] prevSums = new long[6];
        private int prevTick;
        private long prevSeq;
        private int sign;
        private boolean havePrev;

        void add(Line.Sample s, long seq, List<Extremum> out) {
            if (lastTick >= 0 && s.tick() != lastTick + 1) {
                count = 0; // a lost sample: restart the average
                java.util.Arrays.fill(sum, 0);
                havePrev = false;
                sign = 0;
            }
            lastTick = s.tick();
            int slot = count % WINDOW;
            int[] v = {s.ax(), s.ay(), s.az(), s.mx(), s.my(), s.mz()};
            if (count >= WINDOW) {
                for (int c = 0; c < 6; c++) {
                    sum[c] -= fifo[slot][c];
                }
            }
            fifo[slot] = v;
            fifoSeq[slot] = seq;
            for (int c = 0; c < 6; c++) {
                sum[c] += v[c];
            }
            count++;
            if (count < WINDOW) {
                return;
            }
            long avgAz = sum[2];
            if (havePrev) {
                long d = avgAz - prevAvgAz;
                int sNew = d > 0 ? 1 : d < 0 ? -1 : sign;
                if (sign > 0 && sNew < 0) {
                    out.add(toExtremum(true));
                } else if (sign < 0 && sNew > 0) {
                    out.add(toExtremum(false));
                }
                sign = sNew;
            }
            System.arraycopy(sum, 0, prevSums, 0, 6);
            prevAvgAz = avgAz;
            prevTick = s.tick();
            prevSeq = seq;
            havePrev = true;
        }

        private Extremum toExtremum(boolean max) {
            double a = Extremum.MS2_PER_MG / WINDOW;
            double m = Extremum.UT_PER_UNIT / WINDOW;
            return new Extremum(
                    max,
                    prevTick,
                    prevSeq,
                    prevSums[0] * a,
                    prevSums[1] * a,
                    prevSums[2] * a,
                    prevSums[3] * m,
                    prevSums[4] * m,
                    prevSums[5] * m);
        }
    }
}
