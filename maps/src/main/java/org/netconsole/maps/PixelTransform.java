package org.netconsole.maps;

/**
 * Affine map from image pixels to local metres:
 * {@code east = ex*x + ey*y + e0}, {@code north = nx*x + ny*y + n0}, with x right and y down.
 *
 * <p>Most maps are similarities (uniform scale, a rotation, no shear); {@link #similarity} builds
 * one from the quantities a surveyor states: the pixel of the local origin, metres per pixel and the
 * rotation. A general affine (non-uniform scale, shear) comes from 3 or more control points, e.g. a
 * scanned plan whose scanner stretched one axis. Pure and immutable: the GUI only draws with it.
 */
public record PixelTransform(double ex, double ey, double e0, double nx, double ny, double n0) {

    public PixelTransform {
        double[] all = {ex, ey, e0, nx, ny, n0};
        for (double v : all) {
            if (!Double.isFinite(v)) {
                throw new IllegalArgumentException("transform coefficients must be finite");
            }
        }
        double det = ex * ny - ey * nx;
        if (!(Math.abs(det) > 1e-18)) {
            throw new IllegalArgumentException("degenerate pixel transform (determinant " + det + ")");
        }
    }

    /**
     * A similarity: the image's up direction points at compass bearing {@code rotationDeg}
     * (clockwise from north; 0 = north up), one pixel is {@code metresPerPixel} metres, and
     * {@code origin} is the pixel where the local origin (0 m, 0 m) lies.
     */
    public static PixelTransform similarity(PixelPoint origin, double metresPerPixel, double rotationDeg) {
        if (!(metresPerPixel > 0) || !Double.isFinite(metresPerPixel)) {
            throw new IllegalArgumentException("metres per pixel must be positive, got " + metresPerPixel);
        }
        double t = Math.toRadians(rotationDeg);
        double c = Math.cos(t) * metresPerPixel, s = Math.sin(t) * metresPerPixel;
        // image right = (cos t, -sin t), image up (= -y) = (sin t, cos t) in east/north
        double ex = c, ey = -s, nx = -s, ny = -c;
        return new PixelTransform(
                ex, ey, -(ex * origin.x() + ey * origin.y()), nx, ny, -(nx * origin.x() + ny * origin.y()));
    }

    public LocalPoint toLocal(PixelPoint p) {
        return toLocal(p.x(), p.y());
    }

    public LocalPoint toLocal(double x, double y) {
        return new LocalPoint(ex * x + ey * y + e0, nx * x + ny * y + n0);
    }

    public PixelPoint toPixel(LocalPoint p) {
        return toPixel(p.east(), p.north());
    }

    public PixelPoint toPixel(double east, double north) {
        double det = ex * ny - ey * nx;
        double de = east - e0, dn = north - n0;
        return new PixelPoint((ny * de - ey * dn) / det, (-nx * de + ex * dn) / det);
    }

    /**
     * The same map as a Java2D transform from pixels to local metres, for drawing the image under a
     * trajectory: concatenate the view's metres-to-screen transform with this one.
     */
    public java.awt.geom.AffineTransform toAffineTransform() {
        return new java.awt.geom.AffineTransform(ex, nx, ey, ny, e0, n0);
    }

    /** The pixel where the local origin lies. */
    public PixelPoint originPixel() {
        return toPixel(0, 0);
    }

    /** Geometric-mean scale: sqrt of the area of one pixel in square metres. */
    public double metresPerPixel() {
        return Math.sqrt(Math.abs(ex * ny - ey * nx));
    }

    /** Metres per pixel along the image x axis. */
    public double metresPerPixelX() {
        return Math.hypot(ex, nx);
    }

    /** Metres per pixel along the image y axis. */
    public double metresPerPixelY() {
        return Math.hypot(ey, ny);
    }

    /** Compass bearing of the image's x axis minus 90 deg, i.e. the rotation of a similarity. */
    public double rotationDeg() {
        // image right points at bearing atan2(east, north) = 90 deg + rotation
        double deg = Math.toDegrees(Math.atan2(ex, nx)) - 90.0;
        return normalise(deg);
    }

    /**
     * True when the image shows the ground mirrored. With y down and north up a normal image has a
     * negative determinant; a positive one means the plan was scanned or drawn flipped.
     */
    public boolean isMirrored() {
        return ex * ny - ey * nx > 0;
    }

    /**
     * Largest deviation from a similarity, as a fraction: |sx/sy - 1| plus the shear angle in
     * radians. 0 for a similarity.
     */
    public double anisotropy() {
        double sx = metresPerPixelX(), sy = metresPerPixelY();
        double cos = (ex * ey + nx * ny) / (sx * sy);
        return Math.abs(sx / sy - 1) + Math.abs(Math.asin(Math.max(-1, Math.min(1, cos))));
    }

    static double normalise(double deg) {
        double d = deg % 360.0;
        if (d > 180) {
            d -= 360;
        } else if (d <= -180) {
            d += 360;
        }
        return d;
    }
}
