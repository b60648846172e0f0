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
        int c = 0;
        for (int i = 0; i < count; i++) {
            if (interpolated[i]) {
                c++;
            }
        }
        return c;
    }

    public int disturbedCount() {
        int c = 0;
        for (int i = 0; i < count; i++) {
            if (disturbed[i]) {
                c++;
            }
        }
        return c;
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
