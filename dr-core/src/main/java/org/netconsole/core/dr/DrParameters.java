package org.netconsole.core.dr;

import org.netconsole.core.step.DetectorSettings;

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
 */
public record DrParameters(double k, double declinationDeg, double rotationDeg, double startEast, double startNorth,
                           CalibrationChoice calibration, DetectorSettings detector) {
    public DrParameters {
        if (calibration == null) {
            calibration = CalibrationChoice.AUTO;
        }
        if (detector == null) {
            detector = DetectorSettings.DEFAULTS;
        }
    }

    public static DrParameters defaults() {
        return new DrParameters(org.netconsole.core.trajectory.TrajectoryParams.DEFAULT_K, 0, 0, Double.NaN, Double.NaN,
                CalibrationChoice.AUTO, DetectorSettings.DEFAULTS);
    }

    public DrParameters withK(double newK) {
        return new DrParameters(newK, declinationDeg, rotationDeg, startEast, startNorth, calibration, detector);
    }

    public DrParameters withCalibration(CalibrationChoice c) {
        return new DrParameters(k, declinationDeg, rotationDeg, startEast, startNorth, c, detector);
    }
}
