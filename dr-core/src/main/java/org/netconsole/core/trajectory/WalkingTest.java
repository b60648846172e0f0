package org.netconsole.core.trajectory;

import java.util.Arrays;
import org.netconsole.core.step.DetectedSteps;
import org.netconsole.core.step.ExtremumColumns;

/**
 * Whether a tick lies within half a step of a walking extremum: one of a step, or an orphan
 * (see {@link DetectedSteps#orphans()}: mostly one whose partner line was lost). Without the
 * orphans, a single line surviving between two holes would make both holes look like standing.
 */
final class WalkingTest {
    private final int[] ticks;
    private final int[] orphans;
    private final double reach;

    WalkingTest(DetectedSteps steps, double reach) {
        int m = steps.count();
        orphans = new int[steps.orphans().size()];
        for (int i = 0; i < orphans.length; i++) {
            orphans[i] = steps.orphans().get(i).tick();
        }
        Arrays.sort(orphans);
        ExtremumColumns maxima = ExtremumColumns.copyOf(steps.maxima()); // read in place, no record per step
        ExtremumColumns minima = ExtremumColumns.copyOf(steps.minima());
        int[] walk = new int[2 * m];
        boolean sorted = true;
        for (int i = 0; i < m; i += CHUNK) {
            sorted &= fill(maxima, minima, walk, i, Math.min(m, i + CHUNK));
        }
        // the steps come in time order, a maximum before its minimum: merged with the orphans, the sorted array
        // the sort of the whole would make (a day's 270,000 ticks sorted again took 10 ms on the critical path)
        ticks = sorted ? merge(walk, orphans) : sortedConcat(walk, orphans);
        this.reach = reach;
    }

    /** Extrema a method takes at a time: compiled by invocation, not interpreted until the loop's OSR compile. */
    private static final int CHUNK = 64;

    /** Steps from..to-1's ticks into {@code walk}; whether they are in order, with the step before from too. */
    private static boolean fill(ExtremumColumns maxima, ExtremumColumns minima, int[] walk, int from, int to) {
        boolean sorted = true;
        for (int i = from; i < to; i++) {
            walk[2 * i] = maxima.tick(i);
            walk[2 * i + 1] = minima.tick(i);
            sorted &= (i == 0 || walk[2 * i - 1] <= walk[2 * i]) && walk[2 * i] <= walk[2 * i + 1];
        }
        return sorted;
    }

    /** Two ascending arrays as one. */
    static int[] merge(int[] a, int[] b) {
        int[] out = new int[a.length + b.length];
        int i = 0;
        int j = 0;
        int k = 0;
        while (i < a.length && j < b.length) {
            out[k++] = a[i] <= b[j] ? a[i++] : b[j++];
        }
        System.arraycopy(a, i, out, k, a.length - i);
        System.arraycopy(b, j, out, k + a.length - i, b.length - j);
        return out;
    }

    private static int[] sortedConcat(int[] a, int[] b) {
        int[] out = Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, out, a.length, b.length);
        Arrays.sort(out);
        return out;
    }

    /** Whether a walking extremum lies within {@code factor} times the reach of the tick. */
    boolean near(double tick, double factor) {
        int k = Arrays.binarySearch(ticks, (int) Math.round(tick));
        if (k >= 0) {
            return true;
        }
        int ins = -k - 1;
        double r = factor * reach;
        return (ins < ticks.length && ticks[ins] - tick <= r) || (ins > 0 && tick - ticks[ins - 1] <= r);
    }

    boolean near(double tick) {
        return near(tick, 1.0);
    }

    /** Whether a walking extremum lies exactly at this tick. */
    boolean at(int tick) {
        return Arrays.binarySearch(ticks, tick) >= 0;
    }

    /** The walking extremum nearest the tick in direction dir (-1 at or before it, +1 at or after it); NaN if none. */
    double nearest(double tick, int dir) {
        int k = Arrays.binarySearch(ticks, (int) Math.round(tick));
        if (k >= 0) {
            return ticks[k];
        }
        int ins = -k - 1;
        int j = dir > 0 ? ins : ins - 1;
        return j >= 0 && j < ticks.length ? ticks[j] : Double.NaN;
    }

    /** Whether an orphan (a walking extremum that is no half of a received step) lies exactly at this tick. */
    boolean orphanAt(int tick) {
        return Arrays.binarySearch(orphans, tick) >= 0;
    }

    /** Walking extrema in tick order (steps' and orphans'); the caller must not change them. */
    int[] ticks() {
        return ticks;
    }
}
