package org.netconsole.maps.matching;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/**
 * Indoor map matching: a particle filter over the reconstructed steps in which no particle may walk
 * through a wall. Each particle carries a position, a step-length scale (K error) and a heading bias
 * (compass error indoors drifts with the building's steel, as a bounded Gauss-Markov process); every step
 * of the reconstruction moves each particle by the step's length and heading perturbed by per-step
 * noise. A particle whose step crosses a wall pixel dies; survivors are resampled (systematic) when
 * the effective sample size halves. If every particle would die, the step is retried with wider
 * heading noise, then after scattering the particles over the places reachable on foot within a few
 * metres of the best one (the cloud had lost the walk, e.g. missed the door it left a room by), and
 * if that fails too the particles stand still for that step. A scatter is a jump, so at such a step
 * the output path may pass a wall through the nearest opening without drawing it; {@code blockedSteps}
 * counts those steps. The result is the path of the best surviving particle traced back
 * through its ancestors, so between scatters it never cuts through a wall (a weighted mean could).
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
     * @param biasSigmaDeg spread of the heading bias; the bias is a first-order Gauss-Markov process
     *        with this stationary deviation, so no hypothesis drifts to an implausible compass error
     * @param biasCorrelationSteps correlation length of the heading bias, in steps
     * @param relocateRadiusM when every particle is blocked even with widened noise, they are
     *        scattered over the places reachable on foot within this distance of the best one
     *        before the step is tried once more
     */
    public record Config(
            int particles,
            double startSigmaM,
            double lengthSigma,
            double headingSigmaDeg,
            double scaleSigma,
            double biasSigmaDeg,
            double biasCorrelationSteps,
            double relocateRadiusM,
            long seed) {
        public Config {
            if (particles < 10) {
                throw new IllegalArgumentException("particle filter needs at least 10 particles");
            }
            if (!(biasCorrelationSteps >= 1)) {
                throw new IllegalArgumentException("bias correlation must be at least one step");
            }
        }

        /**
         * Noise of a calibrated NavMote walk indoors: per-step heading 3 deg and length 5 % (Weinberg
         * scatter), a compass bias of 3 deg that changes over about 100 steps (steel in the walls),
         * K known to 3 %, start known to 0.3 m; relocation within 4 m on foot (a room's door is
         * within that of the wall the walk ran into).
         */
        public static Config defaults(long seed) {
            return new Config(2000, 0.3, 0.05, 3.0, 0.03, 3.0, 100, 4.0, seed);
        }
    }

    /**
     * @param path matched positions, one per input step (same times and flags)
     * @param blockedSteps steps at which every particle hit a wall even with the heading noise
     *        widened (x2, x4); the particles were then scattered over the places reachable on foot
     *        within {@code relocateRadiusM} and, if still blocked, stood still for that step. Many of them mean the map, the start or the scale
     *        is wrong there
     * @param meanEss mean effective sample size over the steps, as a fraction of the particles
     */
    public record Result(List<TrackPoint> path, int blockedSteps, double meanEss) {}

    private WallParticleFilter() {}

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
        double rho = 1 - 1 / cfg.biasCorrelationSteps();
        double biasKick = Math.toRadians(cfg.biasSigmaDeg()) * Math.sqrt(1 - rho * rho);
        for (int k = 0; k < m; k++) {
            TrackPoint s = steps.get(k);
            double de = s.east() - prevE, dn = s.north() - prevN;
            prevE = s.east();
            prevN = s.north();
            double len = Math.hypot(de, dn);
            double head = Math.atan2(de, dn);
            for (int i = 0; i < n; i++) {
                bias[i] = rho * bias[i] + biasKick * gauss(rnd);
            }
            double[] before = w.clone();
            double alive = move(e, no, ne, nn, w, scale, bias, len, head, 1, mask, cfg, rnd);
            // every hypothesis hit a wall: the step's noise was too small for the turn the walk
            // made here (a door missed by a heading error); retry with wider noise
            for (int attempt = 1; alive <= 0 && attempt <= RETRIES; attempt++) {
                System.arraycopy(before, 0, w, 0, n);
                alive = move(e, no, ne, nn, w, scale, bias, len, head, 1 << attempt, mask, cfg, rnd);
            }
            if (alive <= 0) {
                blocked++;
                // the hypotheses are all wrong here (the walk left a room by a door the cloud missed):
                // scatter them over the places reachable on foot from the best one, and try once more
                int best = 0;
                for (int i = 1; i < n; i++) {
                    if (before[i] > before[best]) {
                        best = i;
                    }
                }
                List<LocalPoint> near = mask.reachable(new LocalPoint(e[best], no[best]), cfg.relocateRadiusM(), 2);
                if (!near.isEmpty()) {
                    for (int i = 0; i < n; i++) {
                        LocalPoint q = near.get(rnd.nextInt(near.size()));
                        e[i] = q.east();
                        no[i] = q.north();
                        before[i] = 1.0 / n;
                    }
                }
                System.arraycopy(before, 0, w, 0, n);
                alive = move(e, no, ne, nn, w, scale, bias, len, head, 1, mask, cfg, rnd);
            }
            if (alive <= 0) {
                // still blocked: stand still rather than walk through a wall
                System.arraycopy(before, 0, w, 0, n);
                System.arraycopy(e, 0, ne, 0, n);
                System.arraycopy(no, 0, nn, 0, n);
                alive = 0;
                for (double x : w) {
                    alive += x;
                }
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

    /** Retries of a step that every particle failed, each with the heading noise doubled again. */
    static final int RETRIES = 2;

    /** Moves every particle by one step with {@code inflate} times the heading noise; returns the surviving weight. */
    private static double move(
            double[] e,
            double[] no,
            double[] ne,
            double[] nn,
            double[] w,
            double[] scale,
            double[] bias,
            double len,
            double head,
            double inflate,
            WalkableMask mask,
            Config cfg,
            SplittableRandom rnd) {
        double alive = 0;
        for (int i = 0; i < e.length; i++) {
            // only the heading noise widens: widened length noise would let particles creep along a
            // wall on near-zero steps instead of admitting the hypothesis is wrong
            double l = len * scale[i] * (1 + cfg.lengthSigma() * gauss(rnd));
            double h = head + bias[i] + inflate * Math.toRadians(cfg.headingSigmaDeg()) * gauss(rnd);
            ne[i] = e[i] + l * Math.sin(h);
            nn[i] = no[i] + l * Math.cos(h);
            if (w[i] > 0 && !mask.clear(e[i], no[i], ne[i], nn[i])) {
                w[i] = 0;
            }
            alive += w[i];
        }
        return alive;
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
