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
        ticks = new int[2 * m + orphans.length];
        ExtremumColumns maxima = ExtremumColumns.copyOf(steps.maxima()); // read in place, no record per step
        ExtremumColumns minima = ExtremumColumns.copyOf(steps.minima());
        for (int i = 0; i < m; i++) {
            ticks[2 * i] = maxima.tick(i);
            ticks[2 * i + 1] = minima.tick(i);
        }
        System.arraycopy(orphans, 0, ticks, 2 * m, orphans.length);
        Arrays.sort(ticks);
        Arrays.sort(orphans);
        this.reach = reach;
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

    /** Orphan extrema with a < tick < b. */
    int orphansBetween(double a, double b) {
        return firstAbove(b - 0.5) - firstAbove(a + 0.5);
    }

    private int firstAbove(double t) {
        int lo = 0;
        int hi = orphans.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (orphans[mid] > t) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }
}
