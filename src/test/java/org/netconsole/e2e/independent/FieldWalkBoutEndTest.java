package org.netconsole.e2e.independent;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The generator's bout end as real lower backs show it (docs/INDEPENDENT.md "Bout end"): at every stop with standing
 * after, a closing step (the trailing foot brought alongside) whose extremum pair swings like real ones (0.56-0.78 of
 * the walk's median pair on mobgap's straight walks), sways sideways like a step, moves the pelvis half a step in
 * truth, and the stop stays where the plan puts it.
 */
class FieldWalkBoutEndTest {
    /** One extremum line: max or min, tick, ay and az (mg). */
    private record Ext(boolean max, int tick, int ay, int az) {}

    private static List<Ext> extrema(FieldWalk w) {
        List<Ext> out = new ArrayList<>();
        for (byte[] l : w.lines(1, 0, 0, 0, false)) {
            if (l[0] == 'M' || l[0] == 'm') {
                int tick = (l[1] & 0xFF) | (l[2] & 0xFF) << 8 | (l[3] & 0xFF) << 16;
                out.add(new Ext(l[0] == 'M', tick, s16(l, 6), s16(l, 8)));
            }
        }
        return out;
    }

    private static int s16(byte[] b, int at) {
        return (short) ((b[at] & 0xFF) | (b[at + 1] & 0xFF) << 8);
    }

    /** The highest maximum inside the second half of step st, then the deepest minimum before the next maximum. */
    private static Ext[] pairOf(List<Ext> ext, FieldWalk.Step st) {
        Ext best = null;
        int at = -1;
        for (int i = 0; i < ext.size(); i++) {
            Ext e = ext.get(i);
            double t = e.tick() / FieldWalk.FS;
            double frac = (t - st.tStart()) / (st.tEnd() - st.tStart());
            if (e.max() && frac >= 0.5 && frac < 1.1 && (best == null || e.az() > best.az())) {
                best = e;
                at = i;
            }
        }
        Ext min = null;
        for (int i = at + 1; i < ext.size() && (min == null || !ext.get(i).max()); i++) {
            if (!ext.get(i).max() && (min == null || ext.get(i).az() < min.az())) {
                min = ext.get(i);
            }
        }
        return new Ext[] {best, min};
    }

    private static double median(double[] v) {
        double[] c = v.clone();
        Arrays.sort(c);
        return c[c.length / 2];
    }

    @Test
    void everyStopEndsWithAClosingStepThatSwingsAndSwaysLikeARealOne() {
        List<Double> ratios = new ArrayList<>();
        List<Double> sways = new ArrayList<>(); // a stop right after a corner carries the turn's sideways push too
        for (long seed : new long[] {3, 8, 13}) {
            FieldWalk w = Trials.stopsWalk(Subject.waistNormal(), seed, true);
            List<Ext> ext = extrema(w);
            int ends = 0;
            for (int c = w.closing.nextSetBit(0); c >= 0; c = w.closing.nextSetBit(c + 1)) {
                ends++;
                FieldWalk.Step close = w.steps.get(c);
                FieldWalk.Step last = w.steps.get(c - 1);
                assertThat(close.length()).isCloseTo(last.length() / 2, org.assertj.core.data.Offset.offset(1e-9));
                assertThat(close.tStart()).isEqualTo(last.tEnd());
                int from = c - 1;
                while (from > 0
                        && w.steps.get(from - 1).tEnd() >= w.steps.get(from).tStart() - 1e-9) {
                    from--;
                }
                double[] walking = new double[c - 2 - (from + 1)];
                double[] sway = new double[walking.length];
                for (int i = from + 1; i < c - 2; i++) {
                    Ext[] p = pairOf(ext, w.steps.get(i));
                    Ext[] q = pairOf(ext, w.steps.get(i + 1));
                    walking[i - from - 1] = p[0].az() - p[1].az();
                    sway[i - from - 1] = Math.abs(q[1].ay() - p[1].ay());
                }
                Ext[] closing = pairOf(ext, last);
                Ext[] before = pairOf(ext, w.steps.get(c - 2));
                double ratio = (closing[0].az() - closing[1].az()) / median(walking);
                double swayRatio = Math.abs(closing[1].ay() - before[1].ay()) / median(sway);
                System.out.printf(
                        "bout end seed %d step %d: closing pair %.2f of the median, last regular %.2f, sway %.2f%n",
                        seed, c, ratio, (before[0].az() - before[1].az()) / median(walking), swayRatio);
                ratios.add(ratio);
                assertThat(ratio).as("seed %d closing step %d", seed, c).isBetween(0.45, 0.85);
                sways.add(swayRatio);
                // then standing: nothing of walking size until the next bout
                double next = c + 1 < w.steps.size() ? w.steps.get(c + 1).tStart() : w.duration();
                for (int i = 0; i + 1 < ext.size(); i++) {
                    Ext a = ext.get(i);
                    if (a.max() && a.tick() > closing[1].tick() && a.tick() / FieldWalk.FS < next - 0.3) {
                        assertThat(a.az() - ext.get(i + 1).az()).isLessThan((int) (0.3 * median(walking)));
                    }
                }
            }
            // the circle's end, three stops and the walk's end
            assertThat(ends).isEqualTo(5);
        }
        // each end scatters with its steps' K, the middle one as real walks end
        assertThat(median(ratios.stream().mapToDouble(Double::doubleValue).toArray()))
                .isBetween(0.56, 0.78);
        assertThat(median(sways.stream().mapToDouble(Double::doubleValue).toArray()))
                .isGreaterThan(0.35); // standing's is a few per cent
    }

    @Test
    void theStopsStayWhereThePlanPutsThemAndEachBoutStartsWithHalfAStep() {
        FieldWalk w = Trials.stopsWalk(Subject.waistNormal(), 3, true);
        assertThat(w.distance()).isCloseTo(w.path.length(), org.assertj.core.data.Offset.offset(1e-6));
        int starts = 0;
        for (int i = 0; i + 1 < w.steps.size(); i++) {
            if (i == 0 || w.steps.get(i - 1).tEnd() < w.steps.get(i).tStart() - 1e-9) {
                starts++;
                assertThat(w.steps.get(i).length() / w.steps.get(i + 1).length())
                        .isBetween(0.4, 0.6);
            }
        }
        assertThat(starts).isEqualTo(5);
    }

    @Test
    void withoutBoutEndsTheWalkStopsDeadAsBefore() {
        FieldWalk w = Trials.stopsWalk(Subject.waistNormal(), 3, false);
        assertThat(w.closing.isEmpty()).isTrue();
        assertThat(w.steps.get(0).length() / w.steps.get(1).length()).isGreaterThan(0.9);
    }
}
