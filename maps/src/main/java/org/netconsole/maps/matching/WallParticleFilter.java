package org.netconsole.maps.matching;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/**
 * Indoor map matching: a particle filter over the reconstructed steps in which no particle may walk
 * through a wall. Each particle carries a position, a step-length scale (K error) and a heading bias
 * (compass error indoors drifts with the building's steel), both slowly random-walking; every step
 * of the reconstruction moves each particle by the step's length and heading perturbed by per-step
 * noise. A particle whose step crosses a wall pixel dies; survivors are resampled (systematic) when
 * the effective sample size halves. The result is the path of the best surviving particle traced back
 * through its ancestors, so it never cuts through a wall (a weighted mean could).
 *
 * <p>Deterministic for a seed. Cost: steps x particles wall checks; memory: steps x particles x 12
 * bytes for the ancestry. Pure and Swing-free; run it off the EDT.
 */
public final class WallParticleFilter {

    /**
     * @param particles number of particles (500..5000 is typical)
     * @param startSigmaM spread of the start around the given one
     * @param lengthSigma per-step relative length noise (Weinberg scatter)
     * @param headingSigmaDeg per-step heading noise
     * @param scaleSigma initial spread of the K scale (relative)
     * @param biasSigmaDeg initial spread of the heading bias
     * @param biasWalkDeg random walk of the heading bias per step
     */
    public record Config(int particles, double startSigmaM, double lengthSigma, double headingSigmaDeg,
                         double scaleSigma, double biasSigmaDeg, double biasWalkDeg, long seed) {
        public Config {
            if (particles < 10) {
                throw new IllegalArgumentException("particle filter needs at least 10 particles");
            }
        }

        /** Noise of a calibrated NavMote walk (ALGORITHM.md: ~1-2 deg heading, a few % per step). */
        public static Config defaults(long seed) {
            return new Config(2000, 0.3, 0.05, 3.0, 0.03, 3.0, 0.2, seed);
        }
    }

    /**
     * @param path matched positions, one per input step (same times and flags)
     * @param blockedSteps steps at which every particle hit a wall; the filter then let the step
     *        through, a sign that the map or the start is wrong there
     * @param meanEss mean effective sample size over the steps, as a fraction of the particles
     */
    public record Result(List<TrackPoint> path, int blockedSteps, double meanEss) { }

    private WallParticleFilter() {
    }

    public static Result run(List<TrackPoint> steps, LocalPoint start, WalkableMask mask, Config cfg) {
        int n = cfg.particles(), m = steps.size();
        SplittableRandom rnd = new SplittableRandom(cfg.seed());
        double[] e = new double[n], no = new double[n], scale = new double[n], bias = new double[n], w = new double[n];
        float[][] histE = new float[m][], histN = new float[m][];
        int[][] parent = new int[m][];
        for (int i = 0; i < n; i++) {
            e[i] = start.east() + cfg.startSigmaM() * gauss(rnd);
            no[i] = start.north() + cfg.startSigmaM() * gauss(rnd);
            scale[i] = 1 + cfg.scaleSigma() * gauss(rnd);
            bias[i] = Math.toRadians(cfg.biasSigmaDeg()) * gauss(rnd);
            w[i] = 1.0 / n;
        }
        double prevE = start.east(), prevN = start.north();
        int blocked = 0;
        double essSum = 0;
        int[] identity = new int[n];
        for (int i = 0; i < n; i++) {
            identity[i] = i;
        }
        double[] ne = new double[n], nn = new double[n];
        for (int k = 0; k < m; k++) {
            TrackPoint s = steps.get(k);
            double de = s.east() - prevE, dn = s.north() - prevN;
            prevE = s.east();
            prevN = s.north();
            double len = Math.hypot(de, dn);
            double head = Math.atan2(de, dn);
            double alive = 0;
            for (int i = 0; i < n; i++) {
                bias[i] += Math.toRadians(cfg.biasWalkDeg()) * gauss(rnd);
                double l = len * scale[i] * (1 + cfg.lengthSigma() * gauss(rnd));
                double h = head + bias[i] + Math.toRadians(cfg.headingSigmaDeg()) * gauss(rnd);
                ne[i] = e[i] + l * Math.sin(h);
                nn[i] = no[i] + l * Math.cos(h);
                if (w[i] > 0 && !mask.clear(e[i], no[i], ne[i], nn[i])) {
                    w[i] = 0;
                }
                alive += w[i];
            }
            if (alive <= 0) {
                // every hypothesis hit a wall: let the step through rather than lose the walk
                blocked++;
                for (int i = 0; i < n; i++) {
                    w[i] = 1.0 / n;
                }
                alive = 1;
            }
            double sq = 0;
            for (int i = 0; i < n; i++) {
                w[i] /= alive;
                sq += w[i] * w[i];
                e[i] = ne[i];
                no[i] = nn[i];
            }
            double ess = 1 / sq;
            essSum += ess / n;
            int[] par = identity;
            if (ess < n / 2.0) {
                par = systematic(w, rnd.nextDouble() / n);
                double[] e2 = new double[n], n2 = new double[n], s2 = new double[n], b2 = new double[n];
                for (int i = 0; i < n; i++) {
                    e2[i] = e[par[i]];
                    n2[i] = no[par[i]];
                    s2[i] = scale[par[i]];
                    b2[i] = bias[par[i]];
                    w[i] = 1.0 / n;
                }
                e = e2;
                no = n2;
                scale = s2;
                bias = b2;
            }
            parent[k] = par;
            histE[k] = toFloat(e);
            histN[k] = toFloat(no);
        }
        List<TrackPoint> out = new ArrayList<>(m);
        if (m > 0) {
            int best = 0;
            for (int i = 1; i < n; i++) {
                if (w[i] > w[best]) {
                    best = i;
                }
            }
            TrackPoint[] path = new TrackPoint[m];
            int idx = best;
            for (int k = m - 1; k >= 0; k--) {
                TrackPoint s = steps.get(k);
                path[k] = new TrackPoint(s.timeS(), histE[k][idx], histN[k][idx], s.interpolated());
                idx = parent[k][idx];
            }
            out.addAll(List.of(path));
        }
        return new Result(out, blocked, m == 0 ? 1 : essSum / m);
    }

    private static int[] systematic(double[] w, double u0) {
        int n = w.length;
        int[] out = new int[n];
        double c = w[0];
        int j = 0;
        for (int i = 0; i < n; i++) {
            double u = u0 + (double) i / n;
            while (u > c && j < n - 1) {
                j++;
                c += w[j];
            }
            out[i] = j;
        }
        return out;
    }

    private static float[] toFloat(double[] a) {
        float[] f = new float[a.length];
        for (int i = 0; i < a.length; i++) {
            f[i] = (float) a[i];
        }
        return f;
    }

    private static double gauss(SplittableRandom r) {
        // Box-Muller; SplittableRandom has no nextGaussian in Java 17
        double u = r.nextDouble(), v = r.nextDouble();
        return Math.sqrt(-2 * Math.log(1 - u)) * Math.cos(2 * Math.PI * v);
    }
}
