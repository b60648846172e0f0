package org.netconsole.maps;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * Fits a {@link PixelTransform} to control points: a similarity from 2 points (exact) and a
 * least-squares affine from 3 or more (exact with 3, so residuals only mean something from 4 on).
 * A similarity can also be asked for explicitly with any number of points >= 2, which is the better
 * model for a plan known to be undistorted.
 */
public final class Georeferencer {

    /** Transform model of a fit. */
    public enum Model {
        SIMILARITY,
        AFFINE
    }

    /** One control point's misfit: where the transform puts its pixel vs where the operator said. */
    public record Residual(String label, PixelPoint pixel, LocalPoint stated, LocalPoint fitted) {
        public double errorM() {
            return stated.distanceTo(fitted);
        }
    }

    /**
     * Result of a fit. {@code anchor} is the tangent plane used to turn lat/lon points into metres
     * (the given one, or the first lat/lon point when none was given), null when no point was lat/lon
     * and no anchor was given. {@code redundancy} is points minus the minimum needed: with 0 the
     * residuals are zero by construction and prove nothing.
     */
    public record Fit(
            PixelTransform transform,
            Model model,
            LocalTangentPlane anchor,
            List<Residual> residuals,
            double rmsM,
            int redundancy) {
        public Fit {
            residuals = List.copyOf(residuals);
        }

        public double maxErrorM() {
            return residuals.stream().mapToDouble(Residual::errorM).max().orElse(0);
        }
    }

    private Georeferencer() {}

    /** Similarity for 2 points, affine for 3 or more. */
    public static Fit fit(List<PixelControlPoint> points, LocalTangentPlane anchor) {
        return fit(points, anchor, points.size() >= 3 ? Model.AFFINE : Model.SIMILARITY);
    }

    /**
     * @param anchor the map's geodetic anchor, or null
     * @throws IllegalArgumentException too few points, coincident/collinear points, or lat/lon points
     *         mixed with metre points and no anchor to relate them
     */
    public static Fit fit(List<PixelControlPoint> points, LocalTangentPlane anchor, Model model) {
        int min = model == Model.SIMILARITY ? 2 : 3;
        if (points.size() < min) {
            throw new IllegalArgumentException(model.name().toLowerCase() + " georeferencing needs at least " + min
                    + " control points, got " + points.size());
        }
        LocalTangentPlane plane = anchor;
        boolean anyGeo = points.stream().anyMatch(p -> p.geodetic() != null);
        boolean anyLocal = points.stream().anyMatch(p -> p.local() != null);
        if (anyGeo && plane == null) {
            if (anyLocal) {
                throw new IllegalArgumentException("control points mix metres and lat/lon but the map has no "
                        + "geodetic anchor: set the anchor (lat/lon of the local origin) first");
            }
            GeodeticPoint first = points.stream()
                    .filter(p -> p.geodetic() != null)
                    .findFirst()
                    .orElseThrow()
                    .geodetic();
            plane = new LocalTangentPlane(new GeodeticPoint(first.latDeg(), first.lonDeg(), 0));
        }
        List<LocalPoint> targets = new ArrayList<>();
        for (PixelControlPoint p : points) {
            targets.add(p.local() != null ? p.local() : plane.toLocal(p.geodetic()));
        }
        PixelTransform t = model == Model.SIMILARITY ? similarity(points, targets) : affine(points, targets);
        List<Residual> res = new ArrayList<>();
        double ss = 0;
        for (int i = 0; i < points.size(); i++) {
            LocalPoint fitted = t.toLocal(points.get(i).pixel());
            Residual r = new Residual(points.get(i).label(), points.get(i).pixel(), targets.get(i), fitted);
            ss += r.errorM() * r.errorM();
            res.add(r);
        }
        return new Fit(t, model, anyGeo ? plane : anchor, res, Math.sqrt(ss / points.size()), points.size() - min);
    }

    private static PixelTransform similarity(List<PixelControlPoint> points, List<LocalPoint> targets) {
        // flip y so the pixel frame is right-handed like east/north, then fit a proper similarity
        List<LocalPoint> from = new ArrayList<>();
        for (PixelControlPoint p : points) {
            from.add(new LocalPoint(p.pixel().x(), -p.pixel().y()));
        }
        Similarity2D s;
        try {
            s = Similarity2D.fit(from, targets);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("control points are at the same pixel: click distinct points");
        }
        double c = s.scale() * Math.cos(s.angleRad()), sn = s.scale() * Math.sin(s.angleRad());
        return new PixelTransform(c, sn, s.tx(), sn, -c, s.ty());
    }

    private static PixelTransform affine(List<PixelControlPoint> points, List<LocalPoint> targets) {
        // normal equations of [x y 1] * coeffs = target, centred for conditioning
        int n = points.size();
        double mx = 0, my = 0;
        for (PixelControlPoint p : points) {
            mx += p.pixel().x();
            my += p.pixel().y();
        }
        mx /= n;
        my /= n;
        double sxx = 0, sxy = 0, syy = 0, sxe = 0, sye = 0, sxn = 0, syn = 0, me = 0, mn = 0;
        for (LocalPoint q : targets) {
            me += q.east();
            mn += q.north();
        }
        me /= n;
        mn /= n;
        for (int i = 0; i < n; i++) {
            double x = points.get(i).pixel().x() - mx, y = points.get(i).pixel().y() - my;
            double e = targets.get(i).east() - me, no = targets.get(i).north() - mn;
            sxx += x * x;
            sxy += x * y;
            syy += y * y;
            sxe += x * e;
            sye += y * e;
            sxn += x * no;
            syn += y * no;
        }
        double det = sxx * syy - sxy * sxy;
        if (!(det > 1e-9 * (sxx + syy) * (sxx + syy))) {
            throw new IllegalArgumentException("control points are (nearly) on one line: an affine fit needs "
                    + "points spread over the image, or use a similarity");
        }
        double ex = (syy * sxe - sxy * sye) / det, ey = (sxx * sye - sxy * sxe) / det;
        double nx = (syy * sxn - sxy * syn) / det, ny = (sxx * syn - sxy * sxn) / det;
        return new PixelTransform(ex, ey, me - ex * mx - ey * my, nx, ny, mn - nx * mx - ny * my);
    }
}
