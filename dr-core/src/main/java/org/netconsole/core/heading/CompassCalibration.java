package org.netconsole.core.heading;

/**
 * Static compass calibration (ALGORITHM.md section 4): {@code Hx' = Xsf*Hx + Xoff},
 * {@code Hy' = Ysf*Hy + Yoff}; offsets in microtesla.
 *
 * @param method how it was obtained: "none", "percentile", "ellipse", "manual", "file"
 */
public record CompassCalibration(double xsf, double ysf, double xoff, double yoff, String method) {
    public static final CompassCalibration NONE = new CompassCalibration(1, 1, 0, 0, "none");

    public CompassCalibration {
        if (!(xsf > 0) || !(ysf > 0) || !Double.isFinite(xsf) || !Double.isFinite(ysf) || !Double.isFinite(xoff)
                || !Double.isFinite(yoff)) {
            throw new IllegalArgumentException("calibration needs positive finite scale factors and finite offsets");
        }
        method = method == null ? "manual" : method;
    }

    public CompassCalibration withOffsets(double newXoff, double newYoff) {
        return new CompassCalibration(xsf, ysf, newXoff, newYoff, "manual");
    }
}
