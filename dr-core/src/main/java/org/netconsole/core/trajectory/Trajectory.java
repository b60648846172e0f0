package org.netconsole.core.trajectory;

/**
 * A reconstructed walk, one entry per step (received and interpolated), in time order.
 * Arrays for speed (the GUI redraws from them on every knob move): index i is step i; treat
 * them as read-only. Position i is where the subject is after step i.
 *
 * @param count       number of steps; arrays may be longer (a reused buffer)
 * @param timeS       step time, s since the session started (tick of the step's minimum / sample rate)
 * @param east        metres east of the deployment origin
 * @param north       metres north of the deployment origin
 * @param headingDeg  direction of the step, degrees clockwise from true north, [0, 360)
 * @param lengthM     step length, metres
 * @param interpolated true for steps inferred over a gap of lost lines
 * @param startEast   where the walk starts
 * @param startNorth  where the walk starts
 * @param distanceM   sum of the step lengths
 * @param disturbed   true for steps whose magnetic field departs from the session's calibrated field
 *                    ({@link org.netconsole.core.disturbance.DisturbanceCheck}): their compass heading is not
 *                    to be trusted
 * @param bridged     true for disturbed steps whose heading was bridged from the undisturbed steps around
 *                    them (walked straight through the disturbance), not measured
 */
public record Trajectory(
        int count,
        double[] timeS,
        double[] east,
        double[] north,
        double[] headingDeg,
        double[] lengthM,
        boolean[] interpolated,
        double startEast,
        double startNorth,
        double distanceM,
        boolean[] disturbed,
        boolean[] bridged) {

    /** A walk with no disturbance check (no step flagged). */
    public Trajectory(
            int count,
            double[] timeS,
            double[] east,
            double[] north,
            double[] headingDeg,
            double[] lengthM,
            boolean[] interpolated,
            double startEast,
            double startNorth,
            double distanceM) {
        this(
                count,
                timeS,
                east,
                north,
                headingDeg,
                lengthM,
                interpolated,
                startEast,
                startNorth,
                distanceM,
                new boolean[count],
                new boolean[count]);
    }

    public double endEast() {
        return count == 0 ? startEast : east[count - 1];
    }

    public double endNorth() {
        return count == 0 ? startNorth : north[count - 1];
    }

    public int interpolatedCount() {
        return countSet(interpolated, count);
    }

    /**
     * How many of the first n flags are set, over {@link #CHUNK} a call: compiled by invocation, where one loop over a
     * day's 135,000 steps ran interpreted at the end of {@code process} (the summary, the GeoJSON).
     */
    private static int countSet(boolean[] flags, int n) {
        int c = 0;
        for (int i = 0; i < n; i += CHUNK) {
            c += countSet(flags, i, Math.min(n, i + CHUNK));
        }
        return c;
    }

    private static int countSet(boolean[] flags, int from, int to) {
        int c = 0;
        for (int i = from; i < to; i++) {
            if (flags[i]) {
                c++;
            }
        }
        return c;
    }

    private static final int CHUNK = 64;

    public int disturbedCount() {
        return countSet(disturbed, count);
    }

    public int bridgedCount() {
        int c = 0;
        for (int i = 0; i < count; i++) {
            if (bridged[i]) {
                c++;
            }
        }
        return c;
    }
}
