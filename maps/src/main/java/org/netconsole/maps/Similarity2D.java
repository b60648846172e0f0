package org.netconsole.maps;

import java.util.List;

/**
 * A planar similarity {@code q = scale * R(angle) * p + (tx, ty)} with {@code angle} counter-clockwise
 * in the (x, y) = (east, north) plane, and its closed-form least-squares fit.
 *
 * <p>The fit is Umeyama's (IEEE PAMI 13(4), 1991) restricted to proper rotations. In two dimensions
 * the SVD of the 2x2 cross-covariance reduces to one atan2: with centred point sets p', q',
 * {@code a = sum(p'.q')}, {@code b = sum(p' x q')}, the optimal angle is {@code atan2(b, a)} and the
 * optimal scale {@code hypot(a, b) / sum|p'|^2}.
 */
public record Similarity2D(double scale, double angleRad, double tx, double ty) {

    public static final Similarity2D IDENTITY = new Similarity2D(1, 0, 0, 0);

    public LocalPoint apply(LocalPoint p) {
        double c = Math.cos(angleRad) * scale, s = Math.sin(angleRad) * scale;
        return new LocalPoint(c * p.east() - s * p.north() + tx, s * p.east() + c * p.north() + ty);
    }

    /**
     * Least-squares similarity taking {@code from.get(i)} onto {@code to.get(i)}.
     *
     * @throws IllegalArgumentException with fewer than 2 pairs or when all {@code from} points coincide
     */
    public static Similarity2D fit(List<LocalPoint> from, List<LocalPoint> to) {
        return fit(from, to, true);
    }

    /**
     * @param withScale false for a rigid fit (rotation and translation only, scale fixed at 1), the
     *        Umeyama solution with the scale constrained
     */
    public static Similarity2D fit(List<LocalPoint> from, List<LocalPoint> to, boolean withScale) {
        return fit(from, to, null, withScale);
    }

    /**
     * The weighted least-squares similarity: pair i counts {@code weight[i]} times (null: all once; weights
     * of 1 give exactly the unweighted fit).
     */
    public static Similarity2D fit(List<LocalPoint> from, List<LocalPoint> to, double[] weight, boolean withScale) {
        int n = from.size();
        if (n != to.size()) {
            throw new IllegalArgumentException("point lists differ in length: " + n + " vs " + to.size());
        }
        if (n < 2) {
            throw new IllegalArgumentException("a similarity needs at least 2 point pairs, got " + n);
        }
        double mpx = 0, mpy = 0, mqx = 0, mqy = 0, wsum = 0;
        for (int i = 0; i < n; i++) {
            double w = weight == null ? 1 : weight[i];
            mpx += w * from.get(i).east();
            mpy += w * from.get(i).north();
            mqx += w * to.get(i).east();
            mqy += w * to.get(i).north();
            wsum += w;
        }
        mpx /= wsum;
        mpy /= wsum;
        mqx /= wsum;
        mqy /= wsum;
        double[] sums = crossSums(from, to, weight, mpx, mpy, mqx, mqy);
        double a = sums[0], b = sums[1], pp = sums[2];
        double spread = Math.sqrt(pp / wsum);
        if (!(spread > 1e-9 * (1 + Math.hypot(mpx, mpy)))) {
            throw new IllegalArgumentException("the points to fit coincide: scale and rotation are undetermined");
        }
        return solve(a, b, pp, mpx, mpy, mqx, mqy, withScale);
    }

    /**
     * The least-squares similarity that takes {@code p0} exactly onto {@code q0} and the pairs as
     * near as it can: the closed form above with the centres fixed at p0 and q0 instead of the
     * centroids (used where one point is known exactly, as a map matcher's start mark).
     *
     * @throws IllegalArgumentException when the {@code from} points all lie at p0 (or the cross-covariance
     *         vanishes): rotation and scale are undetermined
     */
    public static Similarity2D fitAbout(
            LocalPoint p0, LocalPoint q0, List<LocalPoint> from, List<LocalPoint> to, boolean withScale) {
        return fitAbout(p0, q0, from, to, null, withScale);
    }

    /** {@link #fitAbout} with pair i counting {@code weight[i]} times (null: all once). */
    public static Similarity2D fitAbout(
            LocalPoint p0,
            LocalPoint q0,
            List<LocalPoint> from,
            List<LocalPoint> to,
            double[] weight,
            boolean withScale) {
        if (from.size() != to.size()) {
            throw new IllegalArgumentException("point lists differ in length: " + from.size() + " vs " + to.size());
        }
        double[] sums = crossSums(from, to, weight, p0.east(), p0.north(), q0.east(), q0.north());
        if (!(sums[2] > 1e-12) || !(Math.hypot(sums[0], sums[1]) > 0)) {
            throw new IllegalArgumentException(
                    "the points to fit lie at the fixed point: scale and rotation are undetermined");
        }
        return solve(sums[0], sums[1], sums[2], p0.east(), p0.north(), q0.east(), q0.north(), withScale);
    }

    /** Weighted {sum p'.q', sum p' x q', sum |p'|^2} of the pairs relative to the centres (mpx, mpy) and (mqx, mqy). */
    private static double[] crossSums(
            List<LocalPoint> from,
            List<LocalPoint> to,
            double[] weight,
            double mpx,
            double mpy,
            double mqx,
            double mqy) {
        double a = 0, b = 0, pp = 0;
        for (int i = 0; i < from.size(); i++) {
            double w = weight == null ? 1 : weight[i];
            double px = from.get(i).east() - mpx, py = from.get(i).north() - mpy;
            double qx = to.get(i).east() - mqx, qy = to.get(i).north() - mqy;
            a += w * (px * qx + py * qy);
            b += w * (px * qy - py * qx);
            pp += w * (px * px + py * py);
        }
        return new double[] {a, b, pp};
    }

    /** The similarity from the sums, taking the centre (mpx, mpy) onto (mqx, mqy). */
    private static Similarity2D solve(
            double a, double b, double pp, double mpx, double mpy, double mqx, double mqy, boolean withScale) {
        double angle = Math.atan2(b, a);
        double scale = withScale ? Math.hypot(a, b) / pp : 1.0;
        double c = Math.cos(angle) * scale, s = Math.sin(angle) * scale;
        double tx = mqx - (c * mpx - s * mpy);
        double ty = mqy - (s * mpx + c * mpy);
        return new Similarity2D(scale, angle, tx, ty);
    }
}
