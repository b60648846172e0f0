package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.msg.Line;
import org.netconsole.core.reassembly.SessionLines;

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

    /** {@link #extract(SessionLines)} of lines that belong to no session (tests, one-off lines). */
    public static List<Extremum> extract(List<Line> lines, long[] seq) {
        return extract(new SessionLines(null, lines, seq, null));
    }

    /** The candidates of a session, read from its line columns (no {@link Line} record per line). */
    public static List<Extremum> extract(SessionLines lines) {
        long[] seq = lines.seq();
        List<Extremum> out = new ArrayList<>(lines.size()); // at most one candidate per line
        RawState raw = new RawState();
        for (int i = 0; i < lines.size(); i++) {
            char kind = lines.kind(i);
            if (kind == 'M' || kind == 'm') {
                if (lines.readableSample(i)) {
                    out.add(new Extremum(
                            kind == 'M',
                            lines.tick(i),
                            seq[i],
                            lines.channel(i, 0) * Extremum.MS2_PER_MG,
                            lines.channel(i, 1) * Extremum.MS2_PER_MG,
                            lines.channel(i, 2) * Extremum.MS2_PER_MG,
                            lines.channel(i, 3) * Extremum.UT_PER_UNIT,
                            lines.channel(i, 4) * Extremum.UT_PER_UNIT,
                            lines.channel(i, 5) * Extremum.UT_PER_UNIT));
                }
            } else if (kind == 'R' && lines.readableSample(i)) {
                raw.add(lines, i, out);
            }
        }
        return out;
    }

    /**
     * {@link #extract(SessionLines)} as columns, with no {@link Extremum} record per candidate (a day's session has
     * 262,000, which live through all of step detection): equal entries in the same order.
     */
    public static ExtremumColumns extractColumns(SessionLines lines) {
        long[] seq = lines.seq();
        ExtremumColumns.Builder out = new ExtremumColumns.Builder(lines.size()); // at most one candidate per line
        RawState raw = new RawState();
        List<Extremum> fromRaw = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            addLine(lines, seq, i, raw, fromRaw, out);
        }
        return out.build();
    }

    /**
     * Line {@code i}'s candidates into {@code out}. A method of its own, called once a line: a loop inside a method
     * called once runs interpreted for its first 60,000 or more iterations (until the JIT's on-stack replacement),
     * a day's session has 262,000 lines.
     */
    private static void addLine(
            SessionLines lines, long[] seq, int i, RawState raw, List<Extremum> fromRaw, ExtremumColumns.Builder out) {
        char kind = lines.kind(i);
        if (kind == 'M' || kind == 'm') {
            if (lines.readableSample(i)) {
                out.addLine(
                        kind == 'M',
                        lines.tick(i),
                        seq[i],
                        lines.channel(i, 0),
                        lines.channel(i, 1),
                        lines.channel(i, 2),
                        lines.channel(i, 3),
                        lines.channel(i, 4),
                        lines.channel(i, 5));
            }
        } else if (kind == 'R' && lines.readableSample(i)) {
            raw.add(lines, i, fromRaw);
            for (Extremum e : fromRaw) {
                out.add(e);
            }
            fromRaw.clear();
        }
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

        void add(SessionLines lines, int i, List<Extremum> out) {
            int tick = lines.tick(i);
            long seq = lines.seq()[i];
            if (lastTick >= 0 && tick != lastTick + 1) {
                count = 0; // a lost sample: restart the average
                java.util.Arrays.fill(sum, 0);
                havePrev = false;
                sign = 0;
            }
            lastTick = tick;
            int slot = count % WINDOW;
            int[] v = fifo[slot];
            if (count >= WINDOW) {
                for (int c = 0; c < 6; c++) {
                    sum[c] -= fifo[slot][c];
                }
            }
            for (int c = 0; c < 6; c++) {
                v[c] = lines.channel(i, c);
            }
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
            prevTick = tick;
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
