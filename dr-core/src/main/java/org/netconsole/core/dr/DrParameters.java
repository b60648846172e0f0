package org.netconsole.core.dr;

import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.trajectory.TrajectoryParams;

/**
 * Everything a reconstruction depends on.
 *
 * @param k              Weinberg K
 * @param declinationDeg magnetic declination, east positive
 * @param rotationDeg    heading rotation (mounting offset, map matching)
 * @param startEast      metres east of the deployment origin; NaN: the session header's start
 * @param startNorth     metres north; NaN: the session header's start
 * @param calibration    static compass calibration choice
 * @param detector       step detection settings
 * @param bridge         bridge short magnetically disturbed stretches walked straight
 *                       ({@link TrajectoryParams#bridge()}; default {@value TrajectoryParams#DEFAULT_BRIDGE})
 */
public record DrParameters(
        double k,
        double declinationDeg,
        double rotationDeg,
        double startEast,
        double startNorth,
        CalibrationChoice calibration,
        DetectorSettings detector,
        boolean bridge) {
    public DrParameters {
        if (calibration == null) {
            calibration = CalibrationChoice.AUTO;
        }
        if (detector == null) {
            detector = DetectorSettings.DEFAULTS;
        }
    }

    /** With the default bridging. */
    public DrParameters(
            double k,
            double declinationDeg,
            double rotationDeg,
            double startEast,
            double startNorth,
            CalibrationChoice calibration,
            DetectorSettings detector) {
        this(
                k,
                declinationDeg,
                rotationDeg,
                startEast,
                startNorth,
                calibration,
                detector,
                TrajectoryParams.DEFAULT_BRIDGE);
    }

    public static DrParameters defaults() {
        return new DrParameters(
                Weinberg.DEFAULT_K, 0, 0, Double.NaN, Double.NaN, CalibrationChoice.AUTO, DetectorSettings.DEFAULTS);
    }

    public DrParameters withK(double newK) {
        return new DrParameters(
                newK, declinationDeg, rotationDeg, startEast, startNorth, calibration, detector, bridge);
    }

    public DrParameters withCalibration(CalibrationChoice c) {
        return new DrParameters(k, declinationDeg, rotationDeg, startEast, startNorth, c, detector, bridge);
    }

    public DrParameters withBridge(boolean b) {
        return new DrParameters(k, declinationDeg, rotationDeg, startEast, startNorth, calibration, detector, b);
    }
}
