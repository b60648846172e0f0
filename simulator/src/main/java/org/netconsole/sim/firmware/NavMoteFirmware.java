package org.netconsole.sim.firmware;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.msg.Line;
import org.netconsole.sim.sensor.RawSamples;

/**
 * The NavMote's on-board processing (paper section III-B.1, PROTOCOL.md section 5): an 8-sample FIFO
 * of all six channels, the moving average of az (paper eq. 7) and the sign-change extremum rule.
 * The FIFO keeps integer sums, so the sign of {@code abar(t) - abar(t-1)} is exact (the sign of the
 * sum difference); reported means are the sums divided by 8, rounded half up. In raw mode every
 * sample becomes an 'R' line and no extremum lines are written (the PC applies the rule).
 */
public final class NavMoteFirmware {
    public static final int FIFO = 8;

    /** An 'E' line to write when the session reaches {@code tick}. */
    public record EventMark(int tick, int code) {}

    /** Session parameters for the header line. */
    public record Session(
            int navmote, int rateCentiHz, int startXDm, int startYDm, long sessionStartGlobalMs, boolean rawMode) {}

    private NavMoteFirmware() {}

    public static List<NavLine> run(RawSamples samples, Session session, List<EventMark> events) {
        double rate = session.rateCentiHz() / 100.0;
        List<NavLine> out = new ArrayList<>();
        out.add(new NavLine(
                0,
                new Line.Header(
                        0,
                        session.navmote(),
                        session.rateCentiHz(),
                        session.startXDm(),
                        session.startYDm(),
                        session.sessionStartGlobalMs()),
                0));
        int n = samples.size();
        long[] sum = new long[6];
        long prevSumZ = 0;
        int sign = 0;
        int[] prevMeans = new int[6];
        int ev = 0;
        List<EventMark> marks = events.stream()
                .sorted((a, b) -> Integer.compare(a.tick(), b.tick()))
                .toList();
        for (int k = 0; k < n; k++) {
            while (ev < marks.size() && marks.get(ev).tick() <= k) {
                out.add(new NavLine(out.size(), new Line.Event(k, marks.get(ev).code()), k / rate));
                ev++;
            }
            for (int c = 0; c < 6; c++) {
                sum[c] += samples.get(c, k);
                if (k >= FIFO) {
                    sum[c] -= samples.get(c, k - FIFO);
                }
            }
            if (session.rawMode()) {
                int[] r = samples.row(k);
                out.add(new NavLine(
                        out.size(),
                        new Line.Sample(Line.SampleKind.RAW, k, r[0], r[1], r[2], r[3], r[4], r[5]),
                        k / rate));
                continue;
            }
            if (k < FIFO - 1) {
                continue;
            }
            if (k >= FIFO) {
                long d = sum[2] - prevSumZ;
                int s = d > 0 ? 1 : d < 0 ? -1 : sign;
                if (sign == 1 && s == -1) {
                    out.add(extremum(out.size(), Line.SampleKind.MAX, k - 1, prevMeans, k / rate));
                } else if (sign == -1 && s == 1) {
                    out.add(extremum(out.size(), Line.SampleKind.MIN, k - 1, prevMeans, k / rate));
                }
                sign = s;
            }
            prevSumZ = sum[2];
            for (int c = 0; c < 6; c++) {
                prevMeans[c] = mean(sum[c]);
            }
        }
        while (ev < marks.size()) { // marks after the last sample still close the session's record
            out.add(new NavLine(
                    out.size(), new Line.Event(Math.max(0, n - 1), marks.get(ev).code()), n / rate));
            ev++;
        }
        return out;
    }

    /** The 8-sample mean the firmware reports: sum / 8 rounded half up. */
    public static int mean(long sum) {
        return (int) Math.floorDiv(sum + FIFO / 2, FIFO);
    }

    private static NavLine extremum(int index, Line.SampleKind kind, int tick, int[] m, double created) {
        return new NavLine(index, new Line.Sample(kind, tick, m[0], m[1], m[2], m[3], m[4], m[5]), created);
    }
}
