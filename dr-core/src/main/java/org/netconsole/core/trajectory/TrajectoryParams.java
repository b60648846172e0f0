package org.netconsole.core.trajectory;

import org.netconsole.core.heading.CompassCalibration;

/**
 * The operator's knobs (ALGORITHM.md section 6): everything steps 3-6 depend on.
 *
 * @param k              Weinberg K (paper Table II: 0.50..0.57)
 * @param declinationDeg magnetic declination, east positive
 * @param rotationDeg    heading rotation: mounting offset plus any manual map-matching turn
 * @param startEast      start, metres east of the deployment origin; NaN: the session header's
 * @param startNorth     start, metres north; NaN: the session header's
 * @param calibration    static compass calibration
 */
public record TrajectoryParams(double k, double declinationDeg, double rotationDeg, double startEast,
                               double startNorth, CompassCalibration calibration) {
    public static final double DEFAULT_K = 0.55;

    public TrajectoryParams {
        if (!(k > 0) || !Double.isFinite(k) || !Double.isFinite(declinationDeg) || !Double.isFinite(rotationDeg)) {
            throw new IllegalArgumentException("K must be positive, angles finite");
        }
        if (calibration == null) {
            calibration = CompassCalibration.NONE;
        }
    }

    public static TrajectoryParams defaults() {
        return new TrajectoryParams(DEFAULT_K, 0, 0, Double.NaN, Double.NaN, CompassCalibration.NONE);
    }

    public TrajectoryParams withK(double newK) {
        return new TrajectoryParams(newK, declinationDeg, rotationDeg, startEast, startNorth, calibration);
    }

    public TrajectoryParams withCalibration(CompassCalibration c) {
        return new TrajectoryParams(k, declinationDeg, rotationDeg, startEast, startNorth, c);
    }

    public TrajectoryParams withStart(double east, double north) {
        return new TrajectoryParams(k, declinationDeg, rotationDeg, east, north, calibration);
    }

    public TrajectoryParams withAngles(double declination, double rotation) {
        return new TrajectoryParams(k, declination, rotation, startEast, startNorth, calibration);
    }
}
