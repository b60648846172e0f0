package org.netconsole.core.heading;

/**
 * Static compass calibration (ALGORITHM.md section 4): {@code Hx' = Xsf*Hx + Xoff},
 * {@code Hy' = Ysf*Hy + Yoff}; offsets in microtesla. Optionally with a cross term {@code xy}
 * ({@code Hx' = Xsf*Hx + xy*Hy + Xoff}, {@code Hy' = xy*Hx + Ysf*Hy + Yoff}): soft iron stretches
 * the field along whatever axes the nearby iron has, and seen after tilt compensation that is an
 * ellipse that need not be aligned with the sensor's axes. The matrix [[Xsf, xy], [xy, Ysf]] is
 * symmetric (soft iron is) and positive definite; {@code xy = 0} is the paper's calibration.
 *
 * @param method how it was obtained: "none", "percentile", "ellipse", "manual", "file", "...+walk"
 */
public record CompassCalibration(double xsf, double ysf, double xoff, double yoff, String method, double xy) {
    public static final CompassCalibration NONE = new CompassCalibration(1, 1, 0, 0, "none");

    public CompassCalibration {
        if (!(xsf > 0)
                || !(ysf > 0)
                || !Double.isFinite(xsf)
                || !Double.isFinite(ysf)
                || !Double.isFinite(xoff)
                || !Double.isFinite(yoff)
                || !Double.isFinite(xy)) {
            throw new IllegalArgumentException("calibration needs positive finite scale factors and finite offsets");
        }
        if (!(xsf * ysf - xy * xy > 0)) {
            throw new IllegalArgumentException("calibration cross term " + xy + " too large for the scale factors "
                    + xsf + ", " + ysf + " (the matrix must be positive definite)");
        }
        method = method == null ? "manual" : method;
    }

    /** The paper's calibration, without a cross term. */
    public CompassCalibration(double xsf, double ysf, double xoff, double yoff, String method) {
        this(xsf, ysf, xoff, yoff, method, 0);
    }

    /** Calibrated Hx' of a tilt-compensated (Hx, Hy). */
    public double x(double hx, double hy) {
        return xsf * hx + xy * hy + xoff;
    }

    /** Calibrated Hy' of a tilt-compensated (Hx, Hy). */
    public double y(double hx, double hy) {
        return xy * hx + ysf * hy + yoff;
    }

    public CompassCalibration withOffsets(double newXoff, double newYoff) {
        return new CompassCalibration(xsf, ysf, newXoff, newYoff, "manual", xy);
    }
}
