package org.netconsole.app.accuracy;

import java.util.List;
import org.netconsole.core.heading.LinearSolve;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.sim.output.GroundTruth;

/**
 * A walk's step heading errors split into what a compass calibration can cause and what it cannot. A wrong
 * calibration (offset, axis ratio, cross term) gives an error that is a function of the heading alone: one and two
 * cycles per turn, the same on every step of a corridor leg. What is left over is per step: the tilt estimate at
 * corners and stops, the gait's attitude at each extremum's phase, lost lines, steel by the path.
 *
 * <p>Errors are the step's heading against the true displacement since the previous step's time (the chord heading
 * of {@link AccuracyMetrics}), over received steps outside the calibration walk.
 *
 * @param steps       steps measured
 * @param medianDeg   median |error|: the heading median of the walk
 * @param meanDeg     mean error: a constant part (rotation, the mounting offset's error)
 * @param headingDeg  median |one- and two-cycle part about the mean|: the calibration's share
 * @param residualDeg median |error - constant - one- and two-cycle part|: the per-step share
 */
public record HeadingDecomposition(int steps, double medianDeg, double meanDeg, double headingDeg, double residualDeg) {

    /** The decomposition of a reconstruction against the simulator's truth. */
    public static HeadingDecomposition of(Trajectory t, GroundTruth truth) {
        List<AccuracyMetrics.ChordStep> steps = AccuracyMetrics.chordSteps(t, truth);
        double[] dir = new double[steps.size()];
        double[] err = new double[steps.size()];
        for (int i = 0; i < dir.length; i++) {
            dir[i] = steps.get(i).dirRad();
            err[i] = steps.get(i).errorDeg();
        }
        return of(dir, err);
    }

    /**
     * The decomposition of errors {@code errDeg} of steps walked in directions {@code dirRad}: least squares
     * {@code c0 + a1 cos + b1 sin + a2 cos 2 + b2 sin 2} of the direction. A walk in few directions leaves the
     * harmonics underdetermined; a faint ridge keeps the fit finite (a direction not walked has no error to show).
     */
    public static HeadingDecomposition of(double[] dirRad, double[] errDeg) {
        int n = dirRad.length;
        if (n == 0) {
            return new HeadingDecomposition(0, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
        }
        double[][] ata = new double[5][6]; // the normal equations, augmented with the right-hand side
        double mean = 0;
        for (int i = 0; i < n; i++) {
            double[] r = basis(dirRad[i]);
            for (int a = 0; a < 5; a++) {
                ata[a][5] += r[a] * errDeg[i];
                for (int b = 0; b < 5; b++) {
                    ata[a][b] += r[a] * r[b];
                }
            }
            mean += errDeg[i] / n;
        }
        for (int a = 1; a < 5; a++) {
            ata[a][a] += 1e-6 * n;
        }
        double[] c = LinearSolve.solve(ata);
        if (c == null) {
            c = new double[] {mean, 0, 0, 0, 0};
        }
        double[] abs = new double[n];
        double[] part = new double[n];
        double[] resid = new double[n];
        for (int i = 0; i < n; i++) {
            double[] r = basis(dirRad[i]);
            double fit = 0;
            for (int a = 0; a < 5; a++) {
                fit += c[a] * r[a];
            }
            abs[i] = Math.abs(errDeg[i]);
            part[i] = Math.abs(fit - mean);
            resid[i] = Math.abs(errDeg[i] - fit);
        }
        return new HeadingDecomposition(n, median(abs), mean, median(part), median(resid));
    }

    private static double[] basis(double d) {
        return new double[] {1, Math.cos(d), Math.sin(d), Math.cos(2 * d), Math.sin(2 * d)};
    }

    private static double median(double[] v) {
        return Medians.ofFirst(v, v.length);
    }
}
