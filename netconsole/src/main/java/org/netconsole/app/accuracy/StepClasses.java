package org.netconsole.app.accuracy;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.sim.output.GroundTruth;

/**
 * Where in a walk the per-step heading error sits: each received step outside the calibration walk is put in one
 * class by what its body did (the first or last two steps of a walking bout, where starting and stopping accelerate
 * the walker; a turn; beside lost lines; straight walking) and its error against the true chord (as
 * {@link HeadingDecomposition}) is taken about the walk's mean (the rotation's part). A second error, against the
 * true step's own start-to-end direction, shows whether the chord between the reconstructed step times is a fair
 * truth at corners. The last column is the walk's median with the class's errors taken as zero: what fixing that
 * class alone could gain.
 */
public final class StepClasses {
    /** The classes, in the order a step is tested for them (the first that fits). */
    public enum Kind {
        BOUT_START("first two steps of a bout"),
        BOUT_END("last two steps of a bout"),
        TIGHT_TURN("turn > 30 deg/step"),
        TURN("turn 8-30 deg/step"),
        LOST("lost lines within two steps"),
        NEAR_EDGE("third to fifth step from a bout's edge"),
        STRAIGHT("straight walking");

        public final String label;

        Kind(String label) {
            this.label = label;
        }
    }

    /** A bout ends where the truth's next step starts this much after one ends (a stop). */
    static final double STOP_S = 0.3;

    /** One step: its class, chord error about the walk's mean, and error against the true step's direction. */
    public record StepError(Kind kind, double chordDeg, double ownDeg, double turnDeg) {}

    private StepClasses() {}

    /** The classified errors of one reconstruction. */
    public static List<StepError> of(Trajectory t, GroundTruth truth) {
        List<GroundTruth.StepTruth> ts = truth.steps();
        int m = ts.size();
        int[] fromStart = new int[m];
        int[] toEnd = new int[m];
        for (int j = 0; j < m; j++) {
            boolean first = j == 0 || ts.get(j).tStartS() - ts.get(j - 1).tEndS() > STOP_S;
            fromStart[j] = first ? 0 : fromStart[j - 1] + 1;
        }
        for (int j = m - 1; j >= 0; j--) {
            boolean last = j == m - 1 || ts.get(j + 1).tStartS() - ts.get(j).tEndS() > STOP_S;
            toEnd[j] = last ? 0 : toEnd[j + 1] + 1;
        }
        List<Kind> kinds = new ArrayList<>();
        List<double[]> err = new ArrayList<>();
        int j = 0;
        for (AccuracyMetrics.ChordStep c : AccuracyMetrics.chordSteps(t, truth)) {
            int i = c.index();
            while (j < m - 1 && ts.get(j).tEndS() < t.timeS()[i]) {
                j++;
            }
            double h = Math.toRadians(t.headingDeg()[i]);
            double own =
                    Math.toDegrees(Angles.shortestArc(Math.toRadians(ts.get(j).headingDeg()), h));
            kinds.add(kind(t, i, ts, j, fromStart, toEnd));
            err.add(new double[] {c.errorDeg(), own, turnPerStep(ts, j)});
        }
        double mc = 0;
        double mo = 0;
        for (double[] e : err) {
            mc += e[0] / err.size();
            mo += e[1] / err.size();
        }
        List<StepError> out = new ArrayList<>();
        for (int i = 0; i < err.size(); i++) {
            out.add(new StepError(kinds.get(i), err.get(i)[0] - mc, err.get(i)[1] - mo, err.get(i)[2]));
        }
        return out;
    }

    private static Kind kind(Trajectory t, int i, List<GroundTruth.StepTruth> ts, int j, int[] fromStart, int[] toEnd) {
        if (fromStart[j] < 2) {
            return Kind.BOUT_START;
        }
        if (toEnd[j] < 2) {
            return Kind.BOUT_END;
        }
        int lo = Math.max(0, j - 1);
        int hi = Math.min(ts.size() - 1, j + 1);
        double turn = Math.abs(Math.toDegrees(Angles.shortestArc(
                        Math.toRadians(ts.get(lo).headingDeg()),
                        Math.toRadians(ts.get(hi).headingDeg()))))
                / Math.max(1, hi - lo);
        if (turn > 30) {
            return Kind.TIGHT_TURN;
        }
        if (turn > 8) {
            return Kind.TURN;
        }
        for (int d = -2; d <= 2; d++) {
            if (i + d >= 0 && i + d < t.count() && t.interpolated()[i + d]) {
                return Kind.LOST;
            }
        }
        return Math.min(fromStart[j], toEnd[j]) < 5 ? Kind.NEAR_EDGE : Kind.STRAIGHT;
    }

    /** The truth's turn at step j, deg per step (clockwise positive): its neighbours' directions. */
    static double turnPerStep(List<GroundTruth.StepTruth> ts, int j) {
        int lo = Math.max(0, j - 1);
        int hi = Math.min(ts.size() - 1, j + 1);
        return Math.toDegrees(Angles.shortestArc(
                        Math.toRadians(ts.get(lo).headingDeg()),
                        Math.toRadians(ts.get(hi).headingDeg())))
                / Math.max(1, hi - lo);
    }

    /**
     * One markdown table over pooled steps: per class the count, median |error|, RMS error, its share of the walk's
     * sum of squared errors, and the median |error| against the true step's own direction.
     */
    public static String markdown(String walk, List<StepError> steps) {
        double total = 0;
        for (StepError s : steps) {
            total += s.chordDeg() * s.chordDeg();
        }
        StringBuilder sb = new StringBuilder(String.format(
                Locale.ROOT,
                "%n%s, per step class (true calibration, error about the walk's mean, pooled over seeds):%n%n"
                        + "| class | steps | median abs deg | RMS deg | share of squared error %% "
                        + "| median abs vs own step deg | mean error along the turn deg | mean turn deg/step "
                        + "| walk's median abs deg if this class had none |%n"
                        + "| --- | --- | --- | --- | --- | --- | --- | --- | --- |%n",
                walk));
        for (Kind k : Kind.values()) {
            List<StepError> in = steps.stream().filter(s -> s.kind() == k).toList();
            if (in.isEmpty()) {
                continue;
            }
            double[] abs = in.stream().mapToDouble(s -> Math.abs(s.chordDeg())).toArray();
            double[] own = in.stream().mapToDouble(s -> Math.abs(s.ownDeg())).toArray();
            double sq =
                    in.stream().mapToDouble(s -> s.chordDeg() * s.chordDeg()).sum();
            double along = in.stream()
                    .mapToDouble(s -> Math.signum(s.turnDeg()) * s.chordDeg())
                    .average()
                    .orElse(0);
            double turn = in.stream()
                    .mapToDouble(s -> Math.abs(s.turnDeg()))
                    .average()
                    .orElse(0);
            // what the class costs the walk's heading median: its steps as good as perfect
            double[] without = steps.stream()
                    .mapToDouble(s -> s.kind() == k ? 0 : Math.abs(s.chordDeg()))
                    .toArray();
            sb.append(String.format(
                    Locale.ROOT,
                    "| %s | %d | %.2f | %.2f | %.1f | %.2f | %+.2f | %.1f | %.2f |%n",
                    k.label,
                    in.size(),
                    Medians.ofFirst(abs, abs.length),
                    Math.sqrt(sq / in.size()),
                    100 * sq / total,
                    Medians.ofFirst(own, own.length),
                    along,
                    turn,
                    Medians.ofFirst(without, without.length)));
        }
        double[] all = steps.stream().mapToDouble(s -> Math.abs(s.chordDeg())).toArray();
        return sb.append(String.format(
                        Locale.ROOT,
                        "| all | %d | %.2f | | 100 | | | | |%n",
                        all.length,
                        Medians.ofFirst(all, all.length)))
                .toString();
    }
}
