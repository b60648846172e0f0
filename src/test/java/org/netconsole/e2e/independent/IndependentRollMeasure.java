package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.TimeSpan;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.heading.HorizontalField;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.testing.Measurements.Measurement;

/**
 * The measurement behind docs/ACCURACY.md "Branch roll13": on each seed's one-way calibration circle (the track's,
 * the circle every walk of that seed draws), the roll the stride-mean tilt compensation ends with (the accelerometer's
 * stride mean plus v_est omega_est along the right axis, v_est from Weinberg at the subject's K, omega_est from the
 * circle's compensated field about its mean) against the generator's roll at the same extrema, and that difference
 * split into (a) the speed error, (b) the turn-rate error, (c) the lever arm (alpha arm sideways), (d) the gait-phase
 * sampling of v^2 kappa by the extrema's 8-sample windows, and what is left. A measurement command (asserts nothing):
 * {@code mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=IndependentRollMeasure}; prints ROLL lines.
 */
class IndependentRollMeasure {
    final Path dir;

    IndependentRollMeasure(Path dir) {
        this.dir = dir;
    }

    @Measurement
    void roll() throws Exception {
        Subject u = Subject.waistNormal();
        int seeds = Integer.getInteger("independent.seeds", 10);
        double g = Extremum.G;
        double arm = FieldWalk.leverArm(u);
        double kScale = Double.parseDouble(System.getProperty("roll.kScale", "1"));
        for (int seed = 1; seed <= seeds; seed++) {
            Trials.Circle c = Trials.Circle.drawn(u, seed);
            // -Droll.walk=LETTER_N (etc.): that walk's circle instead of the track's; -Droll.kScale: K times that
            String kind = System.getProperty("roll.walk");
            Trials.Trial t = kind == null
                    ? Trials.track(u, 1, Network.Config.lossless(), seed)
                    : Trials.walk(Trials.Walk.valueOf(kind), u, Network.Config.lossless(), seed);
            FieldWalk w = t.sessions().get(0).walk();
            PreparedSession ps = IndependentStrideSpread.prepare(t, dir.resolve("roll" + seed));
            TimeSpan span = ps.calibrationSpanS().orElseThrow();
            List<Extremum> ext = new ArrayList<>();
            for (int i = 0; i < ps.steps().count(); i++) {
                ext.add(ps.steps().maxima().get(i));
                ext.add(ps.steps().minima().get(i));
            }
            HorizontalField hf = ps.horizontalField();
            List<Integer> in = new ArrayList<>();
            for (int k = 0; k < ext.size(); k++) {
                if (span.contains(ext.get(k).tick() / ps.sampleRateHz())) {
                    in.add(k);
                }
            }
            double cx = 0;
            double cy = 0;
            for (int k : in) {
                cx += hf.hx()[k] / in.size();
                cy += hf.hy()[k] / in.size();
            }
            int n = ext.size();
            double[] psi = new double[n];
            for (int k = 0; k < n; k++) {
                psi[k] = Math.atan2(hf.hy()[k] - cy, hf.hx()[k] - cx);
            }
            // per-sample truth: speed, centripetal v^2 kappa, the lever arm's alpha arm, the roll
            int ns = w.samples;
            double[] v = new double[ns];
            double[] yaw = new double[ns];
            for (int j = 0; j < ns; j++) {
                int a = Math.max(0, j - 1);
                int b = Math.min(ns - 1, j + 1);
                v[j] = (w.sAt[b] - w.sAt[a]) * FieldWalk.FS / (b - a);
                yaw[j] = Math.toRadians(IndependentStrideSpread.attitude(w, j)[0]);
            }
            double[] cen = new double[ns];
            double[] lev = new double[ns];
            double[] roll = new double[ns];
            for (int j = 0; j < ns; j++) {
                cen[j] = v[j] * v[j] * w.path.at(w.sAt[j])[3];
                lev[j] = j > 0 && j < ns - 1
                        ? (yaw[j + 1] - 2 * yaw[j] + yaw[j - 1]) * FieldWalk.FS * FieldWalk.FS * arm
                        : 0;
                roll[j] = Math.toRadians(IndependentStrideSpread.attitude(w, j)[2])
                        + FieldWalk.LEAN_INTO_TURN * Math.atan(cen[j] / g);
            }
            double[] sum = new double[9];
            int cnt = 0;
            for (int idx = 6; idx < in.size() - 6; idx++) {
                int k = in.get(idx);
                int a = k - 2;
                int b = k + 2;
                double[] wt = {0.125, 0.25, 0.25, 0.25, 0.125};
                double gy = 0;
                double gz = 0;
                double lamTrue = 0;
                double cenS = 0;
                double levS = 0;
                for (int i = a; i <= b; i++) {
                    Extremum e = ext.get(i);
                    gy += wt[i - a] * e.ay();
                    gz += wt[i - a] * e.az();
                    lamTrue += wt[i - a] * window(roll, e.tick());
                    cenS += wt[i - a] * window(cen, e.tick());
                    levS += wt[i - a] * window(lev, e.tick());
                }
                double dt = (ext.get(b).tick() - ext.get(a).tick()) / ps.sampleRateHz();
                double turnEst = 0;
                double turnTrue = 0;
                for (int i = a; i < b; i++) {
                    turnEst += Angles.shortestArc(psi[i], psi[i + 1]);
                    turnTrue += Angles.shortestArc(
                            yawAt(w, ext.get(i).tick()), yawAt(w, ext.get(i + 1).tick()));
                }
                double omegaEst = turnEst / dt;
                double omegaTrue = turnTrue / dt;
                double vEst = Weinberg.length(
                                kScale * u.k(),
                                ext.get(k & ~1).az(),
                                ext.get(k | 1).az())
                        / (2 * dt / (b - a));
                double vTrue = (w.sAt[ext.get(b).tick()] - w.sAt[ext.get(a).tick()]) / dt;
                double lamApp = Math.atan2(gy, gz);
                double ac = vEst * omegaEst;
                double lamEst = Math.atan2(gy + ac * Math.cos(lamApp), gz - ac * Math.sin(lamApp));
                double total = lamEst - lamTrue;
                double ta = (vEst - vTrue) * omegaEst / g;
                double tb = vTrue * (omegaEst - omegaTrue) / g;
                double tc = -levS / g;
                double td = (vTrue * omegaTrue - cenS) / g;
                double[] row = {lamTrue, lamEst, total, ta, tb, tc, td, total - ta - tb - tc - td, vEst / vTrue - 1};
                for (int q = 0; q < row.length; q++) {
                    sum[q] += row[q];
                }
                cnt++;
            }
            // the same on the track's straights (steady, no curvature in the window): the roll error the walk shares
            // with the circle (the accelerometer's bias), which the ring's centre takes out for the walk as well
            double straight = 0;
            int ns0 = 0;
            List<Double> each = new ArrayList<>();
            for (int k = 6; k < n - 6; k++) {
                boolean ok = !in.contains(k);
                for (int i = k - 6; i < k + 6 && ok; i++) {
                    ok = ext.get(i + 1).tick() - ext.get(i).tick() < FieldWalk.FS;
                }
                for (int j = ext.get(k - 2).tick() - 7; j <= ext.get(k + 2).tick() && ok; j++) {
                    ok = w.path.at(w.sAt[j])[3] == 0;
                }
                if (!ok) {
                    continue;
                }
                double gy = 0;
                double gz = 0;
                double lamTrue = 0;
                double[] wt = {0.125, 0.25, 0.25, 0.25, 0.125};
                for (int i = k - 2; i <= k + 2; i++) {
                    Extremum e = ext.get(i);
                    gy += wt[i - k + 2] * e.ay();
                    gz += wt[i - k + 2] * e.az();
                    lamTrue += wt[i - k + 2] * window(roll, e.tick());
                }
                straight += Math.atan2(gy, gz) - lamTrue;
                each.add(Math.toDegrees(Math.atan2(gy, gz) - lamTrue));
                ns0++;
            }
            straight = Math.toDegrees(straight / ns0);
            // how far a mean over as many consecutive straight extrema as the circle has strays from the straights'
            // mean: the stride mean's residue of the sway and roll oscillation, which a circle of n extrema keeps
            double spread = 0;
            int blocks = 0;
            for (int s0 = 0; s0 + cnt <= each.size(); s0 += cnt) {
                double m = 0;
                for (int i = s0; i < s0 + cnt; i++) {
                    m += each.get(i) / cnt;
                }
                spread += (m - straight) * (m - straight);
                blocks++;
            }
            System.out.println(String.format(
                    Locale.ROOT,
                    "ROLL seed %d straights: rms of %d-extremum means %.3f deg",
                    seed,
                    cnt,
                    Math.sqrt(spread / blocks)));
            double[] d = new double[9];
            for (int q = 0; q < 9; q++) {
                d[q] = (q == 8 ? 100 : Math.toDegrees(1)) * sum[q] / cnt;
            }
            System.out.println(String.format(
                    Locale.ROOT,
                    "ROLL seed %d r %.2f v %.2f n %d: true %.3f est %.3f diff %+.3f deg | speed %+.3f turn %+.3f lever"
                            + " %+.3f phase %+.3f rest %+.3f deg | v_est/v_true %+.2f%% | straights %+.3f deg (n %d) | circle"
                            + " less straights %+.3f deg = %+.3f uT",
                    seed,
                    c.radiusM(),
                    c.speedMs(),
                    cnt,
                    d[0],
                    d[1],
                    d[2],
                    d[3],
                    d[4],
                    d[5],
                    d[6],
                    d[7],
                    d[8],
                    straight,
                    ns0,
                    d[2] - straight,
                    Math.toRadians(d[2] - straight) * 46.2));
        }
    }

    /** The mean of x over an extremum's 8-sample window, which ends at its tick. */
    private static double window(double[] x, int tick) {
        double s = 0;
        for (int q = tick - 7; q <= tick; q++) {
            s += x[Math.max(0, Math.min(x.length - 1, q))];
        }
        return s / 8;
    }

    /** The path's (not the trunk's) heading at a sample, rad. */
    private static double yawAt(FieldWalk w, int j) {
        return Math.toRadians(w.path.at(w.sAt[Math.max(0, Math.min(w.samples - 1, j))])[2]);
    }
}
