package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.TimeSpan;
import org.netconsole.core.heading.CircleRefit;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.heading.TiltCompensation;
import org.netconsole.core.msg.Message;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.testing.Measurements.Measurement;
import org.netconsole.link.dump.PacketInput;

/**
 * The measurement behind docs/ACCURACY.md "Branch ring13": where the one-way calibration circle's ring centre goes
 * sideways, stage by stage, against the generator's truth. Per seed, the track's circle (or {@code -Dring.walk}'s),
 * lossless, prepared at the subject's true K. Every ring is fitted as production fits the circle
 * ({@link CircleRefit#refit}: a conic through the stride means), and its centre (uT, sensor frame after tilt
 * compensation: X forward, Y right) is given against the reference R0, the ring a straight walk sees (the mount's
 * constant tilt, no lean, noiseless, evaluated round the compass):
 * <ul>
 * <li>A: the same analytic ring at the circle's mean true roll (mount roll plus the lean into the turn): the
 * lean-turned iron alone;</li>
 * <li>A@ext: the constant-lean analytic field evaluated at the circle's extrema's true yaws (their 8-sample windows,
 * yaw oscillation included), fitted as production: what the sampling, the stride means and the fit do to a perfect
 * ring;</li>
 * <li>T: each extremum's noiseless field through the true attitude of every sample of its window (gait pitch, roll,
 * yaw oscillation, the lean with the within-step speed), compensated with its window's true gravity;</li>
 * <li>M: the extremum's received magnetometer line (noise, quantisation, the firmware's shift) with the same true
 * gravity;</li>
 * <li>P: production's field (our stride-mean attitude with the centripetal correction, the circle's pitch levelled),
 * the same fit; P - straights: less the mean (production - true gravity) offset of the track's straight walking
 * extrema, the attitude error the walk shares (the accelerometer's bias);</li>
 * <li>F: production's calibration centre ({@link PreparedSession#refitCircle}), and F66 with the inclination given.</li>
 * </ul>
 * {@code -Dring.iron=none|noyz|nohard}: soft iron the identity / without its Y-Z coupling / no hard iron.
 * A measurement command (asserts nothing): {@code mvn -B -q -pl e2e -am test -DskipTests
 * -Dmeasure=IndependentRingMeasure}; prints RING lines.
 */
class IndependentRingMeasure {
    final Path dir;

    IndependentRingMeasure(Path dir) {
        this.dir = dir;
    }

    static PreparedSession prepare(Trials.Trial t, Path d, double k, double inclination) throws Exception {
        Path p = t.write(d);
        List<Message> msgs = new ArrayList<>();
        PacketInput.read(p.resolve("relay.uart"), rp -> msgs.add(rp.message()));
        return DeadReckoning.prepare(DeadReckoning.reassemble(msgs).get(0), DetectorSettings.DEFAULTS, k, inclination);
    }

    /** The centre of the ring a calibration maps onto the origin. */
    static double[] centre(CompassCalibration c) {
        double det = c.xsf() * c.ysf() - c.xy() * c.xy();
        double bx = -c.xoff();
        double by = -c.yoff();
        return new double[] {(c.ysf() * bx - c.xy() * by) / det, (-c.xy() * bx + c.xsf() * by) / det};
    }

    /** The sensor's noiseless magnetometer reading at attitude (yaw, pitch, roll) rad, uT. */
    static double[] reading(FieldWalk.Environment env, double yaw, double pitch, double roll) {
        double decl = Math.toRadians(env.declinationDeg());
        double inc = Math.toRadians(env.inclinationDeg());
        double bN = env.fieldUt() * Math.cos(inc) * Math.cos(decl);
        double bE = env.fieldUt() * Math.cos(inc) * Math.sin(decl);
        double bD = env.fieldUt() * Math.sin(inc);
        double[] bb = FieldWalk.toBody(bN, bE, bD, yaw, pitch, roll);
        double[][] s = env.softIron();
        double[] m = new double[3];
        for (int q = 0; q < 3; q++) {
            m[q] = s[q][0] * bb[0] + s[q][1] * bb[1] + s[q][2] * bb[2] + env.hardIronUt()[q];
        }
        return m;
    }

    /** ALGORITHM.md section 4's projection of reading m with gravity g: {Hx, Hy, Hz}. */
    static double[] project(double[] m, double[] g) {
        double norm = Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        double wx = g[0] / norm;
        double wy = g[1] / norm;
        double wz = g[2] / norm;
        double hz = wx * m[0] + wy * m[1] + wz * m[2];
        return new double[] {m[0] - wx * hz, wy * m[2] - wz * m[1], hz};
    }

    /** The analytic ring at constant (pitch, roll) rad round the compass: production's circle fit of 360 points. */
    static double[] analytic(FieldWalk.Environment env, double pitch, double roll, double[] yaws) {
        int n = yaws.length;
        double[] x = new double[n];
        double[] y = new double[n];
        for (int i = 0; i < n; i++) {
            double[] m = reading(env, yaws[i], pitch, roll);
            double[] g = FieldWalk.toBody(0, 0, 1, yaws[i], pitch, roll);
            double[] h = project(m, g);
            x[i] = h[0];
            y[i] = h[1];
        }
        return centre(CompassCalibrator.ring(x, y, 0, n));
    }

    /** The ring production fits to the stride means of (x, y) over the extrema {@code in}. */
    static double[] fitted(List<Extremum> ext, double maxGap, double[] x, double[] y, List<Integer> in) {
        boolean[] lost = new boolean[ext.size()];
        double[] sx = TiltCompensation.strideMeans(ext, maxGap, lost, x);
        double[] sy = TiltCompensation.strideMeans(ext, maxGap, lost, y);
        double[] cx = new double[in.size()];
        double[] cy = new double[in.size()];
        double[] hx = new double[in.size()];
        double[] hy = new double[in.size()];
        for (int i = 0; i < in.size(); i++) {
            cx[i] = sx[in.get(i)];
            cy[i] = sy[in.get(i)];
            hx[i] = x[in.get(i)];
            hy[i] = y[in.get(i)];
        }
        CompassCalibration c = CircleRefit.refit(cx, cy, in.size());
        for (int pass = 0; pass < UNSHRINK_PASSES && c != null; pass++) {
            double[][] u = unshrink(c, cx, cy, hx, hy);
            c = CircleRefit.refit(u[0], u[1], in.size());
        }
        return c == null ? new double[] {Double.NaN, Double.NaN} : centre(c);
    }

    /**
     * {@code -Dring.unshrink=N}: N passes of {@link #unshrink} before each fit (0, production's fit, by default): the
     * stage A@ext then shows what is left of the fit's bias once each stride mean is put back on the ring.
     */
    static final int UNSHRINK_PASSES = Integer.getInteger("ring.unshrink", 0);

    /**
     * Each stride mean {@code (sx, sy)} put back on the ring {@code cal} makes a circle: a stride mean over a turning
     * stride lies on the chord of its extrema's headings, at the ring's radius times the length of the mean of their
     * unit vectors (weights 1/2, 1, 1, 1, 1/2); a bout's first and last strides turn less (half a step of pelvis
     * travel) and sit farther out, at the heading where the circle starts and ends. Scaled out by one over that length.
     */
    static double[][] unshrink(CompassCalibration cal, double[] sx, double[] sy, double[] hx, double[] hy) {
        int n = sx.length;
        double[] w = {0.5, 1, 1, 1, 0.5};
        double det = cal.xsf() * cal.ysf() - cal.xy() * cal.xy();
        double[] ox = sx.clone();
        double[] oy = sy.clone();
        for (int k = 2; k + 2 < n; k++) {
            if (Double.isNaN(sx[k])) {
                continue;
            }
            double ex = 0;
            double ey = 0;
            for (int i = k - 2; i <= k + 2; i++) {
                double x = cal.x(hx[i], hy[i]);
                double y = cal.y(hx[i], hy[i]);
                double r = Math.hypot(x, y);
                ex += w[i - k + 2] * x / r / 4;
                ey += w[i - k + 2] * y / r / 4;
            }
            double rho = Math.hypot(ex, ey);
            double x = cal.x(sx[k], sy[k]) / rho - cal.xoff();
            double y = cal.y(sx[k], sy[k]) / rho - cal.yoff();
            ox[k] = (cal.ysf() * x - cal.xy() * y) / det;
            oy[k] = (-cal.xy() * x + cal.xsf() * y) / det;
        }
        return new double[][] {ox, oy};
    }

    /** The conic through the single extrema {@code in} (no stride means). */
    static double[] single(double[] x, double[] y, List<Integer> in) {
        double[] cx = new double[in.size()];
        double[] cy = new double[in.size()];
        for (int i = 0; i < in.size(); i++) {
            cx[i] = x[in.get(i)];
            cy[i] = y[in.get(i)];
        }
        return centre(CompassCalibrator.ring(cx, cy, 0, in.size()));
    }

    static FieldWalk.Environment environment() {
        FieldWalk.Environment e = FieldWalk.Environment.field(Trials.DECLINATION_DEG);
        String iron = System.getProperty("ring.iron", "");
        double[][] s = {e.softIron()[0].clone(), e.softIron()[1].clone(), e.softIron()[2].clone()};
        double[] h = e.hardIronUt().clone();
        switch (iron) {
            case "none" -> s = new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            case "noyz" -> {
                s[1][2] = 0;
                s[2][1] = 0;
            }
            case "nohard" -> h = new double[3];
            case "bare" -> {
                s = new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
                h = new double[3];
            }
            default -> {}
        }
        boolean clean = "clean".equals(System.getProperty("ring.acc"));
        return new FieldWalk.Environment(
                e.fieldUt(),
                e.inclinationDeg(),
                e.declinationDeg(),
                h,
                s,
                clean ? 0 : e.accNoiseMg(),
                clean ? new double[3] : e.accBiasMg(),
                e.magNoiseUt());
    }

    /** The waist subject, {@code -Dring.subject=noscatter|noasym|steady}: without the per-step K scatter, etc. */
    static Subject subject() {
        Subject u = Subject.waistNormal();
        String v = System.getProperty("ring.subject", "");
        double scatter = v.equals("noscatter") || v.equals("steady") ? 0 : u.scatter();
        double asym = v.equals("noasym") || v.equals("steady") ? 0 : u.asym();
        return u.withGaitScatter(scatter, asym);
    }

    @Measurement
    void ring() throws Exception {
        Subject u = subject();
        int seeds = Integer.getInteger("independent.seeds", 10);
        FieldWalk.Environment env = environment();
        String kind = System.getProperty("ring.walk");
        double kScale = Double.parseDouble(System.getProperty("ring.kScale", "1"));
        double maxGap = DetectorSettings.DEFAULTS.maxHalfStepS() * 30.0;
        double[] yaws360 = new double[360];
        for (int i = 0; i < 360; i++) {
            yaws360[i] = Math.toRadians(i);
        }
        double pitch0 = Math.toRadians(u.mountPitchDeg());
        double roll0 = Math.toRadians(u.mountRollDeg());
        double[] r0 = analytic(env, pitch0, roll0, yaws360);
        System.out.println(String.format(
                Locale.ROOT,
                "RING reference R0 (straight walk, mount tilt, analytic): centre %+.3f %+.3f uT; columns: dX/dY uT of each"
                        + " stage against R0",
                r0[0],
                r0[1]));
        List<double[]> rows = new ArrayList<>();
        for (int seed = 1; seed <= seeds; seed++) {
            Trials.Circle c = Trials.Circle.drawn(u, seed);
            if (kind != null && (System.getProperty("ring.iron") != null || System.getProperty("ring.acc") != null)) {
                throw new IllegalArgumentException("-Dring.walk takes the walk's own environment: no -Dring.iron");
            }
            Trials.Trial t = kind == null
                    ? Trials.track(u, 1, Network.Config.lossless(), seed, env)
                    : Trials.walk(Trials.Walk.valueOf(kind), u, Network.Config.lossless(), seed);
            FieldWalk w = t.sessions().get(0).walk();
            PreparedSession ps = prepare(t, dir.resolve("ring" + seed), kScale * u.k(), Double.NaN);
            PreparedSession ps66 = prepare(t, dir.resolve("ring66-" + seed), kScale * u.k(), 66);
            TimeSpan span = ps.calibrationSpanS().orElseThrow();
            List<Extremum> ext = new ArrayList<>();
            for (int i = 0; i < ps.steps().count(); i++) {
                ext.add(ps.steps().maxima().get(i));
                ext.add(ps.steps().minima().get(i));
            }
            int n = ext.size();
            List<Integer> in = new ArrayList<>();
            for (int k = 0; k < n; k++) {
                if (span.contains(ext.get(k).tick() / ps.sampleRateHz())) {
                    in.add(k);
                }
            }
            // per-sample truth: the attitude with the lean into the turn at the within-step speed
            int ns = w.samples;
            double[][] att = new double[ns][];
            for (int j = 0; j < ns; j++) {
                int a = Math.max(0, j - 1);
                int b = Math.min(ns - 1, j + 1);
                double v = (w.sAt[b] - w.sAt[a]) * FieldWalk.FS / (b - a);
                double cen = v * v * w.path.at(w.sAt[j])[3];
                double[] d = IndependentStrideSpread.attitude(w, j);
                att[j] = new double[] {
                    Math.toRadians(d[0]),
                    Math.toRadians(d[1]),
                    Math.toRadians(d[2]) + FieldWalk.LEAN_INTO_TURN * Math.atan(cen / FieldWalk.G)
                };
            }
            double[] tx = new double[n];
            double[] ty = new double[n];
            double[] mxs = new double[n];
            double[] mys = new double[n];
            double[] ax = new double[n];
            double[] ay = new double[n];
            double[] yawExt = new double[n];
            double rollMean = 0;
            double pitchMean = 0;
            for (int k = 0; k < n; k++) {
                Extremum e = ext.get(k);
                double[] m = new double[3];
                double[] g = new double[3];
                double sx = 0;
                double sy = 0;
                for (int q = e.tick() - 7; q <= e.tick(); q++) {
                    double[] a = att[Math.max(0, Math.min(ns - 1, q))];
                    double[] mq = reading(env, a[0], a[1], a[2]);
                    double[] gq = FieldWalk.toBody(0, 0, 1, a[0], a[1], a[2]);
                    for (int i = 0; i < 3; i++) {
                        m[i] += mq[i] / 8;
                        g[i] += gq[i] / 8;
                    }
                    sx += Math.cos(a[0]);
                    sy += Math.sin(a[0]);
                }
                yawExt[k] = Math.atan2(sy, sx);
                double[] h = project(m, g);
                tx[k] = h[0];
                ty[k] = h[1];
                double[] hm = project(new double[] {e.mx(), e.my(), e.mz()}, g);
                mxs[k] = hm[0];
                mys[k] = hm[1];
                if (in.contains(k)) {
                    rollMean += Math.atan2(g[1], g[2]) / in.size();
                    pitchMean += Math.atan2(-g[0], Math.hypot(g[1], g[2])) / in.size();
                }
            }
            double[] ra = analytic(env, pitch0, rollMean, yaws360);
            for (int k = 0; k < n; k++) {
                double[] m = reading(env, yawExt[k], pitch0, rollMean);
                double[] h = project(m, FieldWalk.toBody(0, 0, 1, yawExt[k], pitch0, rollMean));
                ax[k] = h[0];
                ay[k] = h[1];
            }
            double[] aExt = fitted(ext, maxGap, ax, ay, in);
            double[] aSingle = single(ax, ay, in);
            double[] tFit = fitted(ext, maxGap, tx, ty, in);
            double[] tSingle = single(tx, ty, in);
            double[] mFit = fitted(ext, maxGap, mxs, mys, in);
            double[] px = ps.horizontalField().hx();
            double[] py = ps.horizontalField().hy();
            double[] pFit = fitted(ext, maxGap, px, py, in);
            int edge = Integer.getInteger("ring.edge", 6);
            List<Integer> inner = in.subList(edge, in.size() - edge);
            double[] pInner = fitted(ext, maxGap, px, py, inner);
            double[] mInner = fitted(ext, maxGap, mxs, mys, inner);
            // the attitude error the walk shares: production's field less the true gravity's, on straight walking
            double bx = 0;
            double by = 0;
            int nb = 0;
            for (int k = 6; k < n - 6; k++) {
                boolean ok = !in.contains(k)
                        && ext.get(k + 6).tick() - ext.get(k - 6).tick() < 6 * FieldWalk.FS;
                for (int j = ext.get(k - 6).tick() - 7; j <= ext.get(k + 6).tick() && ok; j++) {
                    ok = w.path.at(w.sAt[j])[3] == 0;
                }
                if (ok) {
                    bx += px[k] - mxs[k];
                    by += py[k] - mys[k];
                    nb++;
                }
            }
            bx /= Math.max(1, nb);
            by /= Math.max(1, nb);
            if (Integer.getInteger("ring.trace", 0) == seed) {
                double[] dx = new double[n];
                double[] dy = new double[n];
                for (int k = 0; k < n; k++) {
                    dx[k] = px[k] - mxs[k];
                    dy[k] = py[k] - mys[k];
                }
                double[] sdx = TiltCompensation.strideMeans(ext, maxGap, new boolean[n], dx);
                double[] sdy = TiltCompensation.strideMeans(ext, maxGap, new boolean[n], dy);
                for (int k : in) {
                    System.out.println(String.format(
                            Locale.ROOT,
                            "RING trace %d t %.2f yaw %.0f ours-true dHx %+.3f dHy %+.3f uT, stride means %+.3f %+.3f",
                            k,
                            ext.get(k).tick() / 30.0,
                            Math.toDegrees(yawExt[k]),
                            px[k] - mxs[k],
                            py[k] - mys[k],
                            sdx[k],
                            sdy[k]));
                }
            }
            double[] f = centre(ps.refitCircle(span.fromS(), span.toS()));
            double[] f66 = centre(ps66.refitCircle(span.fromS(), span.toS()));
            double[] row = {
                ra[0] - r0[0],
                ra[1] - r0[1],
                aExt[0] - ra[0],
                aExt[1] - ra[1],
                aSingle[0] - ra[0],
                aSingle[1] - ra[1],
                tFit[0] - aExt[0],
                tFit[1] - aExt[1],
                tSingle[0] - aSingle[0],
                tSingle[1] - aSingle[1],
                mFit[0] - tFit[0],
                mFit[1] - tFit[1],
                pFit[0] - mFit[0] - bx,
                pFit[1] - mFit[1] - by,
                f[0] - pFit[0],
                f[1] - pFit[1],
                pInner[0] - mInner[0] - bx,
                pInner[1] - mInner[1] - by,
                f[0] - r0[0] - bx,
                f[1] - r0[1] - by,
                f66[0] - r0[0] - bx,
                f66[1] - r0[1] - by,
                bx,
                by
            };
            rows.add(row);
            System.out.println(String.format(
                    Locale.ROOT,
                    "RING seed %d r %.2f v %.2f n %d (straights %d) roll %+.2f pitch %+.2f deg | lean A %+.3f/%+.3f |"
                            + " sampling+fit A@ext %+.3f/%+.3f (single %+.3f/%+.3f) | gait T %+.3f/%+.3f (single"
                            + " %+.3f/%+.3f) | lines M %+.3f/%+.3f | ours P %+.3f/%+.3f | strays+levelling F %+.3f/%+.3f |"
                            + " ours inner %+.3f/%+.3f |"
                            + " total %+.3f/%+.3f | total --inclination 66 %+.3f/%+.3f | straights' bias %+.3f/%+.3f",
                    seed,
                    c.radiusM(),
                    c.speedMs(),
                    in.size(),
                    nb,
                    Math.toDegrees(rollMean),
                    Math.toDegrees(pitchMean),
                    row[0],
                    row[1],
                    row[2],
                    row[3],
                    row[4],
                    row[5],
                    row[6],
                    row[7],
                    row[8],
                    row[9],
                    row[10],
                    row[11],
                    row[12],
                    row[13],
                    row[14],
                    row[15],
                    row[16],
                    row[17],
                    row[18],
                    row[19],
                    row[20],
                    row[21],
                    row[22],
                    row[23]));
        }
        String[] names = {
            "lean A",
            "sampling+fit",
            "single",
            "gait T",
            "gait single",
            "lines M",
            "ours P",
            "strays+lev F",
            "ours inner",
            "total",
            "total66",
            "straights"
        };
        StringBuilder sb = new StringBuilder("RING median (signed) dX/dY:");
        for (int q = 0; q < names.length; q++) {
            double[] xs = new double[rows.size()];
            double[] ys = new double[rows.size()];
            for (int i = 0; i < rows.size(); i++) {
                xs[i] = rows.get(i)[2 * q];
                ys[i] = rows.get(i)[2 * q + 1];
            }
            Arrays.sort(xs);
            Arrays.sort(ys);
            sb.append(String.format(Locale.ROOT, " | %s %+.3f/%+.3f", names[q], xs[xs.length / 2], ys[ys.length / 2]));
        }
        System.out.println(sb);
    }
}
