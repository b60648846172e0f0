package org.netconsole.app.cli;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.netconsole.app.accuracy.AccuracyMetrics;

/** The accuracy tables of the walks that do not go round the compass ({@code accuracy --walks}). */
final class WalkTables {
    private WalkTables() {}

    /** Per trial the operator's and the reference calibration's figures, then worst and median per walk. */
    static String markdown(List<AccuracyCommand.Trial[]> trials) {
        if (trials.isEmpty()) {
            return "";
        }
        StringBuilder sb = new StringBuilder("\n| walk | seed | K | rotation deg | lines lost % | distance err % "
                + "| heading median deg | path RMS % | reference: distance err % | heading median deg | path RMS % |\n"
                + "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
        for (AccuracyCommand.Trial[] t : trials) {
            AccuracyMetrics m = t[0].m();
            AccuracyMetrics r = t[1].m();
            sb.append(String.format(
                    Locale.ROOT,
                    "| %s | %d | %.4f | %.2f | %.1f | %+.2f | %.2f | %.2f | %+.2f | %.2f " + "| %.2f |%n",
                    t[0].scenario(),
                    t[0].seed(),
                    t[0].k(),
                    t[0].rotationDeg(),
                    m.lossPct(),
                    m.distanceErrPct(),
                    m.chordHeadingMedianDeg(),
                    m.pathRmsPct(),
                    r.distanceErrPct(),
                    r.chordHeadingMedianDeg(),
                    r.pathRmsPct()));
        }
        sb.append("\n| walk | trials | worst / median abs distance err % | worst / median heading median deg "
                + "| worst / median path RMS % | reference: worst / median heading median deg | worst / median path "
                + "RMS % |\n| --- | --- | --- | --- | --- | --- | --- |\n");
        for (String walk : trials.stream().map(t -> t[0].scenario()).distinct().toList()) {
            List<AccuracyCommand.Trial[]> w =
                    trials.stream().filter(t -> t[0].scenario().equals(walk)).toList();
            sb.append(String.format(
                    Locale.ROOT,
                    "| %s | %d | %s | %s | %s | %s | %s |%n",
                    walk,
                    w.size(),
                    worstMedian(w.stream()
                            .mapToDouble(t -> Math.abs(t[0].m().distanceErrPct()))
                            .toArray()),
                    worstMedian(w.stream()
                            .mapToDouble(t -> t[0].m().chordHeadingMedianDeg())
                            .toArray()),
                    worstMedian(
                            w.stream().mapToDouble(t -> t[0].m().pathRmsPct()).toArray()),
                    worstMedian(w.stream()
                            .mapToDouble(t -> t[1].m().chordHeadingMedianDeg())
                            .toArray()),
                    worstMedian(
                            w.stream().mapToDouble(t -> t[1].m().pathRmsPct()).toArray())));
        }
        sb.append(
                "\n(heading: the step's direction against the true displacement since the previous step's time,"
                        + " outside the calibration circle; reference: the same NavMote's calibration from a clean stadium lap)\n");
        return sb.toString();
    }

    /** The {@code --circles} table: rows {r, v, CircleMetrics' ten figures}. */
    static String circles(List<double[]> rows) {
        StringBuilder sb = new StringBuilder(
                "\n| r m | v m/s | axis ratio before / after / lap | centre off the lap's, "
                        + "% of R: before / re-fitted | heading median on the lap deg: percentile / re-fitted / lap's own "
                        + "| one-cycle amplitude deg: percentile / re-fitted |\n| --- | --- | --- | --- | --- | --- |\n");
        for (double[] r : rows) {
            sb.append(String.format(
                    Locale.ROOT,
                    "| %.1f | %.1f | %.3f / %.3f / %.3f | %.1f / %.1f | %.2f / %.2f / %.2f " + "| %.2f / %.2f |%n",
                    r[0],
                    r[1],
                    r[2],
                    r[3],
                    r[4],
                    r[5],
                    r[6],
                    r[7],
                    r[8],
                    r[9],
                    r[10],
                    r[11]));
        }
        return sb.toString();
    }

    private static String worstMedian(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return String.format(Locale.ROOT, "%.2f / %.2f", s[s.length - 1], s[s.length / 2]);
    }
}
