package org.netconsole.maps.matching;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/**
 * A map-matching result in the operator's knobs (ALGORITHM.md section 6): the new start point
 * (absolute, local metres), a multiplier for the Weinberg K, and a rotation in degrees added to
 * every step heading (compass sense: clockwise positive), the rotation being about the start.
 *
 * <p>Why this is exact: the reconstruction is {@code p(t) = S + sum(L_i * u(h_i))} with
 * {@code L_i} proportional to K. Setting K to {@code k*K}, the headings to {@code h_i + theta} and
 * the start to {@code S'} yields {@code p'(t) = S' + k * R(theta) * (p(t) - S)}: a similarity about
 * the old start. Any similarity {@code q = s*R(phi)*p + T} fitted to control points is of that form
 * with {@code k = s}, {@code theta = -phi} (phi is counter-clockwise in east/north) and
 * {@code S' = s*R(phi)*S + T}, the image of the old start.
 */
public record KnobCorrection(double startEast, double startNorth, double kMultiplier, double rotationDeg) {

    public static KnobCorrection none(LocalPoint start) {
        return new KnobCorrection(start.east(), start.north(), 1.0, 0.0);
    }

    public LocalPoint start() {
        return new LocalPoint(startEast, startNorth);
    }

    /** The new K for the current one. */
    public double applyToK(double k) {
        return k * kMultiplier;
    }

    /** The new rotation knob for the current one, in (-180, 180]. */
    public double applyToRotation(double rotationDeg) {
        double d = (rotationDeg + this.rotationDeg) % 360;
        return d > 180 ? d - 360 : d <= -180 ? d + 360 : d;
    }

    /**
     * The dead-reckoning knobs after the fit: K multiplied, the rotation knob turned, the start
     * set; declination and compass calibration unchanged. Keep {@code p} for Undo.
     */
    public TrajectoryParams applyTo(TrajectoryParams p) {
        return p.withK(applyToK(p.k()))
                .withStart(startEast, startNorth)
                .withAngles(p.declinationDeg(), applyToRotation(p.rotationDeg()));
    }

    /** Position a point of the old reconstruction takes after the correction. */
    public LocalPoint apply(LocalPoint p, LocalPoint oldStart) {
        double phi = Math.toRadians(-rotationDeg);
        double c = Math.cos(phi) * kMultiplier, s = Math.sin(phi) * kMultiplier;
        double de = p.east() - oldStart.east(), dn = p.north() - oldStart.north();
        return new LocalPoint(startEast + c * de - s * dn, startNorth + s * de + c * dn);
    }

    /**
     * The old reconstruction corrected, as a re-run of dead reckoning with the new knobs would give
     * it (useful for a preview before the knobs are set).
     */
    public List<TrackPoint> apply(List<TrackPoint> steps, LocalPoint oldStart) {
        List<TrackPoint> out = new ArrayList<>(steps.size());
        for (TrackPoint p : steps) {
            LocalPoint q = apply(p.position(), oldStart);
            out.add(new TrackPoint(p.timeS(), q.east(), q.north(), p.interpolated()));
        }
        return out;
    }
}
