package org.netconsole.core.trajectory;

import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.step.Weinberg;

/**
 * The operator's knobs (ALGORITHM.md section 6): everything steps 3-6 depend on.
 *
 * @param k              Weinberg K (paper Table II: 0.50..0.57)
 * @param declinationDeg magnetic declination, east positive
 * @param rotationDeg    heading rotation: mounting offset plus any manual map-matching turn
 * @param startEast      start, metres east of the deployment origin; NaN: the session header's
 * @param startNorth     start, metres north; NaN: the session header's
 * @param calibration    static compass calibration
 * @param bridge         bridge short magnetically disturbed stretches walked straight with the heading
 *                       around them ({@link org.netconsole.core.disturbance.DisturbanceCheck}); default on
 */
public record TrajectoryParams(
        double k,
        double declinationDeg,
        double rotationDeg,
        double startEast,
        double startNorth,
        CompassCalibration calibration,
        boolean bridge) {
    /** Bridging of disturbed stretches unless asked otherwise ({@code --no-bridge}). */
    public static final boolean DEFAULT_BRIDGE = true;

    public TrajectoryParams {
        if (!(k > 0) || !Double.isFinite(k) || !Double.isFinite(declinationDeg) || !Double.isFinite(rotationDeg)) {
            throw new IllegalArgumentException("K must be positive, angles finite");
        }
        if (calibration == null) {
            calibration = CompassCalibration.NONE;
        }
    }

    /** With the default bridging. */
    public TrajectoryParams(
            double k,
            double declinationDeg,
            double rotationDeg,
            double startEast,
            double startNorth,
            CompassCalibration calibration) {
        this(k, declinationDeg, rotationDeg, startEast, startNorth, calibration, DEFAULT_BRIDGE);
    }

    public static TrajectoryParams defaults() {
        return new TrajectoryParams(Weinberg.DEFAULT_K, 0, 0, Double.NaN, Double.NaN, CompassCalibration.NONE);
    }

    public TrajectoryParams withK(double newK) {
        return new TrajectoryParams(newK, declinationDeg, rotationDeg, startEast, startNorth, calibration, bridge);
    }

    public TrajectoryParams withCalibration(CompassCalibration c) {
        return new TrajectoryParams(k, declinationDeg, rotationDeg, startEast, startNorth, c, bridge);
    }

    public TrajectoryParams withStart(double east, double north) {
        return new TrajectoryParams(k, declinationDeg, rotationDeg, east, north, calibration, bridge);
    }

    public TrajectoryParams withAngles(double declination, double rotation) {
        return new TrajectoryParams(k, declination, rotation, startEast, startNorth, calibration, bridge);
    }

    public TrajectoryParams withBridge(boolean b) {
        return new TrajectoryParams(k, declinationDeg, rotationDeg, startEast, startNorth, calibration, b);
    }
}
