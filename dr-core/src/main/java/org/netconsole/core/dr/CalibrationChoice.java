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
 * @param refine AUTO only: refine over the session's own walking when it goes through all headings
 *               ({@link org.netconsole.core.heading.CalibrationRefiner}); a given calibration is used as given
 */
public record CalibrationChoice(Mode mode, CompassCalibration fixed, CompassCalibrator.Method method, boolean refine) {
    public enum Mode {
        AUTO,
        NONE,
        FIXED
    }

    public static final CalibrationChoice AUTO = auto(CompassCalibrator.Method.CIRCLE);
    public static final CalibrationChoice NONE =
            new CalibrationChoice(Mode.NONE, null, CompassCalibrator.Method.PERCENTILE, false);

    public CalibrationChoice {
        if (mode == null || (mode == Mode.FIXED) != (fixed != null)) {
            throw new IllegalArgumentException("a FIXED calibration needs one, the other modes none");
        }
        if (method == null) {
            method = CompassCalibrator.Method.CIRCLE;
        }
        refine = refine && mode == Mode.AUTO;
    }

    public static CalibrationChoice of(CompassCalibration c) {
        return new CalibrationChoice(Mode.FIXED, c, CompassCalibrator.Method.PERCENTILE, false);
    }

    /** AUTO with {@code method}, refined over the walk. */
    public static CalibrationChoice auto(CompassCalibrator.Method method) {
        return new CalibrationChoice(Mode.AUTO, null, method, true);
    }

    public CalibrationChoice withRefine(boolean r) {
        return new CalibrationChoice(mode, fixed, method, r);
    }
}
