package org.netconsole.maps.matching;

import java.util.List;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.TrackPoint;

/**
 * How much less map matching trusts a step whose magnetic field was disturbed (dr-core's
 * {@code DisturbanceCheck}), as a factor on its share of the position error: the compass rule of
 * {@link LoopClosure} spreads a misclosure in proportion to each step's length times its factor, and the
 * control-point fit of {@link MapMatcher} weighs each point by how much of the walk before it was clean.
 *
 * <p>Why these numbers: the compass rule is the least-squares adjustment when each step's position error
 * has a variance in proportion to its length; a step's variance goes with its heading error squared, so a
 * step whose compass reads 10-20 degrees off next to steel would weigh 100 times a clean one. Measured, that
 * is far too much: a dipole's field turns the compass one way and then the other as the walk passes it, so a
 * disturbed stretch moves the positions after it much less than its heading errors suggest, and most of a
 * misclosure is the calibration's, shared by every step. On our simulator's steel (10 seeds each: a 190 m
 * rectangle walked back to its start for the closure, the building walk with three control points for the
 * fit; docs/ACCURACY.md) factors of 100 / 10 (disturbed / bridged) made the closed path RMS 1.40 m instead of
 * 1.30 m unweighted and the fitted 1.21 instead of 1.09 m; 30 / 1 1.38 and 1.16; 10 / 1 1.27 and 1.10;
 * 3 / 1 1.24 and 1.09; 3 / 3 1.25 and 1.09. So 3 for a disturbed step whose compass heading was kept, 1 for a
 * bridged one (its heading is the clean steps' around it). With no disturbed step every factor is 1 and both
 * rules are exactly the unweighted ones.
 */
public final class MatchWeights {
    /** Variance factor of a disturbed step whose compass heading was kept. */
    public static final double DISTURBED = 3;
    /** Variance factor of a disturbed step whose heading was bridged. */
    public static final double BRIDGED = 1;

    private MatchWeights() {}

    /** The factor of one step. */
    public static double of(boolean disturbed, boolean bridged) {
        return bridged ? BRIDGED : disturbed ? DISTURBED : 1;
    }

    /** Per step of {@code t}, into {@code out} (grown if needed); returns the array used. */
    static double[] of(Trajectory t, double[] out) {
        double[] w = out.length >= t.count() ? out : new double[t.count()];
        for (int i = 0; i < t.count(); i++) {
            w[i] = of(t.disturbed()[i], t.bridged()[i]);
        }
        return w;
    }

    /** Per step of a track. */
    static double[] of(List<TrackPoint> steps) {
        double[] w = new double[steps.size()];
        for (int i = 0; i < w.length; i++) {
            w[i] = of(steps.get(i).disturbed(), steps.get(i).bridged());
        }
        return w;
    }

    /**
     * The control-point weight at time {@code t}: a point's reconstructed position carries the error of every
     * step before it, so its variance is the weighted path length walked since the start; its weight is the
     * clean walk's variance over this one's, {@code L / (L_clean + DISTURBED * L_disturbed + ...)}: 1 when
     * nothing before it was disturbed, whatever the distance (the fit of a clean walk is the plain one).
     */
    static double pointWeight(List<TrackPoint> steps, org.netconsole.maps.LocalPoint start, double[] factor, double t) {
        double plain = 0;
        double weighted = 0;
        double pe = start.east();
        double pn = start.north();
        for (int i = 0; i < steps.size() && steps.get(i).timeS() <= t; i++) {
            TrackPoint p = steps.get(i);
            double d = LoopClosure.dist(p.east() - pe, p.north() - pn);
            plain += d;
            weighted += factor[i] * d;
            pe = p.east();
            pn = p.north();
        }
        return weighted > 0 ? plain / weighted : 1;
    }
}
