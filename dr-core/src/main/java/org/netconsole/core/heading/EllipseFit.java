package org.netconsole.core.heading;

import java.util.Arrays;
import java.util.function.Function;

/** Weighted least-squares rings: an axis-aligned ellipse (the model a static calibration can undo) or a circle. */
final class EllipseFit {
    private EllipseFit() {}

    /** The regressors of one point in the frame. */
    private interface Terms {
        void fill(double u, double v, double[] r);
    }

    /**
     * The weighted centroid and mean distance from it: the fits work in this frame, where the normal
     * equations are well conditioned whatever the field's offset and size.
     */
    private record Frame(double mx, double my, double s) {
        static Frame of(double[] x, double[] y, double[] w) {
            // the sums over CHUNK points a call, in the same order: a method compiled by invocation, where a loop over
            // a
            // day's 260,000 points would run interpreted until its OSR compile after 60,000
            double[] sums = new double[3]; // weight, weighted x, weighted y
            for (int i = 0; i < x.length; i += CHUNK) {
                weightedSums(x, y, w, sums, i, Math.min(x.length, i + CHUNK));
            }
            double sw = sums[0];
            double mx = sums[1];
            double my = sums[2];
            if (!(sw > 0)) {
                return null;
            }
            mx /= sw;
            my /= sw;
            double s = 0;
            for (int i = 0; i < x.length; i += CHUNK) {
                s = radiusSum(x, y, w, mx, my, s, i, Math.min(x.length, i + CHUNK));
            }
            s /= sw;
            return s > 0 ? new Frame(mx, my, s) : null;
        }

        /** Points a sum's method takes at a time. */
        private static final int CHUNK = 64;

        private static void weightedSums(double[] x, double[] y, double[] w, double[] sums, int from, int to) {
            double sw = sums[0];
            double mx = sums[1];
            double my = sums[2];
            for (int i = from; i < to; i++) {
                sw += w[i];
                mx += w[i] * x[i];
                my += w[i] * y[i];
            }
            sums[0] = sw;
            sums[1] = mx;
            sums[2] = my;
        }

        /** {@code s} plus points from..to-1's weighted distance from (mx, my). */
        private static double radiusSum(
                double[] x, double[] y, double[] w, double mx, double my, double s, int from, int to) {
            for (int i = from; i < to; i++) {
                s += w[i] * Math.hypot(x[i] - mx, y[i] - my);
            }
            return s;
        }

        /** Weighted least squares of {@code sum c_k r_k(u, v) = 1}; null if singular. */
        double[] solveForOnes(double[] x, double[] y, double[] w, int n, Terms terms) {
            double[][] m = new double[n][n + 1];
            double[] r = new double[n];
            for (int i = 0; i < x.length; i++) {
                addPoint(x, y, w, n, terms, m, r, i); // a method: compiled by invocation, not OSR
            }
            return LinearSolve.solve(m);
        }

        /** Point i's weighted terms into the normal equations m. */
        private void addPoint(double[] x, double[] y, double[] w, int n, Terms terms, double[][] m, double[] r, int i) {
            if (w[i] == 0) {
                return;
            }
            terms.fill((x[i] - mx) / s, (y[i] - my) / s, r);
            for (int p = 0; p < n; p++) {
                for (int q = 0; q < n; q++) {
                    m[p][q] += w[i] * r[p] * r[q];
                }
                m[p][n] += w[i] * r[p];
            }
        }
    }

    /**
     * Fits {@code A u^2 + B v^2 + C u + D v = 1} to the weighted points (centred and scaled first for
     * conditioning). Returns {x0, y0, semi-axis x, semi-axis y}, or null if degenerate.
     */
    static double[] fit(double[] x, double[] y, double[] w) {
        Frame f = Frame.of(x, y, w);
        if (f == null) {
            return null;
        }
        double mx = f.mx();
        double my = f.my();
        double s = f.s();
        double[] c = f.solveForOnes(x, y, w, 4, (u, v, r) -> {
            r[0] = u * u;
            r[1] = v * v;
            r[2] = u;
            r[3] = v;
        });
        if (c == null || !(c[0] > 0) || !(c[1] > 0)) {
            return null;
        }
        double u0 = -c[2] / (2 * c[0]);
        double v0 = -c[3] / (2 * c[1]);
        double rhs = 1 + c[0] * u0 * u0 + c[1] * v0 * v0;
        if (!(rhs > 0)) {
            return null;
        }
        return new double[] {mx + u0 * s, my + v0 * s, Math.sqrt(rhs / c[0]) * s, Math.sqrt(rhs / c[1]) * s};
    }

    /**
     * Fits a circle {@code u^2 + v^2 + C u + D v + E = 0} (Kasa's algebraic fit) to the weighted points.
     * Returns {x0, y0, r, r}, or null if degenerate.
     */
    static double[] circle(double[] x, double[] y, double[] w) {
        double[][] m = new double[3][4];
        for (int i = 0; i < x.length; i++) {
            if (w[i] == 0) {
                continue;
            }
            double[] r = {x[i], y[i], 1};
            double rhs = -(x[i] * x[i] + y[i] * y[i]);
            for (int p = 0; p < 3; p++) {
                for (int q = 0; q < 3; q++) {
                    m[p][q] += w[i] * r[p] * r[q];
                }
                m[p][3] += w[i] * r[p] * rhs;
            }
        }
        double[] c = LinearSolve.solve(m);
        if (c == null) {
            return null;
        }
        double x0 = -c[0] / 2;
        double y0 = -c[1] / 2;
        double rr = x0 * x0 + y0 * y0 - c[2];
        if (!(rr > 0)) {
            return null;
        }
        double r = Math.sqrt(rr);
        return new double[] {x0, y0, r, r};
    }

    /** A ring {@code (p - c)^T Q (p - c) = 1}: centre and shape. */
    record Ring(double cx, double cy, Sym2 q) {
        /** How far p is off the ring, relative: 0 on it. */
        double deviation(double x, double y) {
            // q (x - c), written out: no array per point (a day's walk has 700,000)
            double dx = x - cx;
            double dy = y - cy;
            double v0 = q.a() * dx + q.b() * dy;
            double v1 = q.b() * dx + q.d() * dy;
            return Math.abs(Math.sqrt(Math.max(0, v0 * dx + v1 * dy)) - 1);
        }

        /** Mean of the semi-axes. */
        double radius() {
            return (1 / Math.sqrt(q.minEigenvalue()) + 1 / Math.sqrt(q.maxEigenvalue())) / 2;
        }

        /** Longer over shorter semi-axis. */
        double axisRatio() {
            return Math.sqrt(q.maxEigenvalue() / q.minEigenvalue());
        }

        /**
         * The calibration that maps this ring onto a circle centred on the origin: the symmetric square root of
         * its shape, scaled so the longer axis keeps its length, and the offsets that centre it.
         */
        CompassCalibration calibration(String method) {
            Sym2 t = q.sqrt().scale(1 / Math.sqrt(q.minEigenvalue()));
            double[] off = t.times(-cx, -cy);
            return new CompassCalibration(t.a(), t.d(), off[0], off[1], method, t.b());
        }

        static Ring circle(double[] c) {
            return c == null ? null : new Ring(c[0], c[1], new Sym2(1 / (c[2] * c[2]), 0, 1 / (c[2] * c[2])));
        }
    }

    /**
     * Fits a general ellipse {@code A u^2 + B uv + C v^2 + D u + E v = 1} (any orientation) to the
     * weighted points; null if degenerate or not an ellipse.
     */
    static Ring conic(double[] x, double[] y, double[] w) {
        Frame f = Frame.of(x, y, w);
        if (f == null) {
            return null;
        }
        double mx = f.mx();
        double my = f.my();
        double s = f.s();
        double[] c = f.solveForOnes(x, y, w, 5, (u, v, r) -> {
            r[0] = u * u;
            r[1] = u * v;
            r[2] = v * v;
            r[3] = u;
            r[4] = v;
        });
        if (c == null) {
            return null;
        }
        Sym2 q = new Sym2(c[0], c[1] / 2, c[2]);
        if (!q.positiveDefinite()) {
            return null;
        }
        double[] centre = q.solve(-c[3] / 2, -c[4] / 2);
        double[] qc = q.times(centre[0], centre[1]);
        double g = 1 + qc[0] * centre[0] + qc[1] * centre[1];
        if (!(g > 0)) {
            return null;
        }
        return new Ring(mx + s * centre[0], my + s * centre[1], q.scale(1 / (g * s * s)));
    }

    /**
     * Two rings of one shape, a centre each: the points before {@code at} on one, the rest on the other. A conic
     * {@code A u^2 + B uv + C v^2 + D_k u + E_k v + F_k = 0} with {@code A + C = 1} (a normalisation that does not
     * depend on the rotation), linear least squares in the points' common frame; null if singular or no ellipse.
     */
    static Ring[] sharedShape(double[] x, double[] y, double[] w, int at) {
        Frame f = Frame.of(x, y, w);
        if (f == null) {
            return null;
        }
        int n = 8; // A, B, then D, E, F of each part
        double[][] m = new double[n][n + 1];
        double[] r = new double[n];
        for (int i = 0; i < x.length; i++) {
            if (w[i] == 0) {
                continue;
            }
            double u = (x[i] - f.mx()) / f.s();
            double v = (y[i] - f.my()) / f.s();
            Arrays.fill(r, 0);
            r[0] = u * u - v * v;
            r[1] = u * v;
            int k = i < at ? 2 : 5;
            r[k] = u;
            r[k + 1] = v;
            r[k + 2] = 1;
            for (int p = 0; p < n; p++) {
                for (int q = 0; q < n; q++) {
                    m[p][q] += w[i] * r[p] * r[q];
                }
                m[p][n] -= w[i] * r[p] * v * v;
            }
        }
        double[] c = LinearSolve.solve(m);
        if (c == null) {
            return null;
        }
        Sym2 q = new Sym2(c[0], c[1] / 2, 1 - c[0]);
        if (!q.positiveDefinite()) {
            return null;
        }
        Ring[] rings = new Ring[2];
        for (int part = 0; part < 2; part++) {
            int k = 2 + 3 * part;
            double[] centre = q.solve(-c[k] / 2, -c[k + 1] / 2);
            double[] qc = q.times(centre[0], centre[1]);
            double g = qc[0] * centre[0] + qc[1] * centre[1] - c[k + 2];
            if (!(g > 0)) {
                return null;
            }
            rings[part] =
                    new Ring(f.mx() + f.s() * centre[0], f.my() + f.s() * centre[1], q.scale(1 / (g * f.s() * f.s())));
        }
        return rings;
    }

    /** A conic through the weighted points, a circle when they do not fit an ellipse; null if neither fits. */
    static Ring[] oneRing(double[] x, double[] y, double[] w) {
        Ring e = conic(x, y, w);
        if (e == null || !(e.axisRatio() < 2)) {
            e = Ring.circle(circle(x, y, w));
        }
        return e == null ? null : new Ring[] {e};
    }

    /**
     * The rings {@code fit} gives for the weights {@code w} (points before {@code at} on the first, the rest on the
     * last), refitted without the point farthest off its ring while that one is a stray
     * ({@link CompassCalibrator#stray}), for at most a quarter of the points.
     */
    static Ring[] withoutStrays(double[] x, double[] y, double[] w, int at, Function<double[], Ring[]> fit) {
        for (int dropped = 0; ; dropped++) {
            Ring[] r = fit.apply(w);
            if (r == null || dropped >= x.length / 4) {
                return r;
            }
            int worst = -1;
            double most = 0;
            for (int i = 0; i < x.length; i++) {
                double d = w[i] > 0 ? r[i < at ? 0 : r.length - 1].deviation(x[i], y[i]) : 0;
                if (d > most) {
                    most = d;
                    worst = i;
                }
            }
            if (worst < 0 || !CompassCalibrator.stray(most)) {
                return r;
            }
            w[worst] = 0;
        }
    }

    /** Marks (weight 0) the strays ({@link CompassCalibrator#stray}) off the one ring through all ({@link #oneRing}). */
    static void dropStrays(double[] x, double[] y, double[] w) {
        withoutStrays(x, y, w, x.length, v -> oneRing(x, y, v));
    }
}
