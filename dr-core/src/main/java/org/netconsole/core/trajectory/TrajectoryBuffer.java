package org.netconsole.core.trajectory;

import org.netconsole.core.disturbance.DisturbanceCheck;

/**
 * Reusable arrays for {@link StepTable#computeInto}: the GUI keeps one per view and re-runs
 * steps 3-6 into it on every knob move without allocating. Not thread-safe: one buffer per
 * thread (the EDT, typically); a {@link Trajectory} computed into it is overwritten by the next run.
 */
public final class TrajectoryBuffer {
    double[] east = new double[0];
    double[] north = new double[0];
    double[] headingDeg = new double[0];
    double[] lengthM = new double[0];
    double[] cos = new double[0];
    double[] sin = new double[0];
    double[] ux = new double[0];
    double[] uy = new double[0];
    double[] vx = new double[0];
    double[] vy = new double[0];
    double[] hMax = new double[0]; // calibrated horizontal field magnitudes, for the disturbance check
    double[] hMin = new double[0];
    final DisturbanceCheck.Workspace field = new DisturbanceCheck.Workspace();

    void ensure(int n) {
        if (east.length < n) {
            east = new double[n];
            north = new double[n];
            headingDeg = new double[n];
            lengthM = new double[n];
            cos = new double[n];
            sin = new double[n];
            ux = new double[n];
            uy = new double[n];
            vx = new double[n];
            vy = new double[n];
            hMax = new double[n];
            hMin = new double[n];
        }
    }

    /** The disturbance check's per-step departures and flags of the last run into this buffer. */
    public DisturbanceCheck.Workspace disturbance() {
        return field;
    }
}
