package org.netconsole.core.dr;

import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;

/**
 * Where the static compass calibration comes from.
 *
 * @param mode   AUTO: from the session's calibration walk ('E' lines code 1/2), none if it has no
 *               usable one; NONE: uncalibrated; FIXED: the given one
 * @param fixed  the calibration for FIXED, else null
 * @param method the calibration method for AUTO
 */
public record CalibrationChoice(Mode mode, CompassCalibration fixed, CompassCalibrator.Method method) {
    public enum Mode { AUTO, NONE, FIXED }

    public static final CalibrationChoice AUTO = new CalibrationChoice(Mode.AUTO, null, CompassCalibrator.Method.PERCENTILE);
    public static final CalibrationChoice NONE = new CalibrationChoice(Mode.NONE, null, CompassCalibrator.Method.PERCENTILE);

    public CalibrationChoice {
        if (mode == null || (mode == Mode.FIXED) != (fixed != null)) {
            throw new IllegalArgumentException("a FIXED calibration needs one, the other modes none");
        }
        if (method == null) {
            method = CompassCalibrator.Method.PERCENTILE;
        }
    }

    public static CalibrationChoice of(CompassCalibration c) {
        return new CalibrationChoice(Mode.FIXED, c, CompassCalibrator.Method.PERCENTILE);
    }

    public static CalibrationChoice auto(CompassCalibrator.Method method) {
        return new CalibrationChoice(Mode.AUTO, null, method);
    }
}
