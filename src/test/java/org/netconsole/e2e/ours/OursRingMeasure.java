package org.netconsole.e2e.ours;

import java.io.IOException;
import java.nio.file.Files;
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
import org.netconsole.core.heading.TiltCompensation;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.testing.Measurements.Measurement;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.Rng;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.Scenarios;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.sensor.BodyIron;
import org.netconsole.sim.sensor.Mat3;
import org.netconsole.sim.sensor.Mounting;
import org.netconsole.sim.sensor.SensorModel;
import org.netconsole.sim.sensor.Vec3;
import org.netconsole.sim.walker.GaitShape;
import org.netconsole.sim.walker.Walk;

/**
 * {@code e2e.independent.IndependentRingMeasure}'s split on OUR simulator (in its own package: the independent generator
 * shares no code with the simulator) (docs/ACCURACY.md "Branch ring13"): the accuracy command's
 * walk ({@code -Dring.walk=letter-n|letter-d|circle}, default letter-n) per seed, lossless, prepared at the subject's
 * true K; its truth rebuilt as {@code FieldTest.run} builds it (the walk, the body's iron, the mounting from the
 * seed's streams). Stages against R0, the analytic ring at the sensor's mean attitude on the walk's straights: A the
 * same at the circle's mean attitude (the iron turned by the lean), T the extrema's noiseless field through the true
 * attitude of their windows, M the received lines with the true gravity, P production's field less the straights'
 * (production - true gravity) offset, F production's centre. Prints OURS lines; asserts nothing:
 * {@code mvn -B -q -pl e2e -am test -DskipTests -Dmeasure.package=org.netconsole.e2e.ours -Dmeasure=OursRingMeasure}.
 */
class OursRingMeasure {
    final Path dir;

    OursRingMeasure(Path dir) {
        this.dir = dir;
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

    /** The centre of the ring a calibration maps onto the origin. */
    static double[] centre(CompassCalibration c) {
        double det = c.xsf() * c.ysf() - c.xy() * c.xy();
        return new double[] {
            (c.ysf() * -c.xoff() - c.xy() * -c.yoff()) / det, (-c.xy() * -c.xoff() + c.xsf() * -c.yoff()) / det
        };
    }

    /** The ring production fits ({@link CircleRefit#refit}) to the stride means of (x, y) over the extrema in. */
    static double[] fitted(List<Extremum> ext, double maxGap, double[] x, double[] y, List<Integer> in) {
        boolean[] lost = new boolean[ext.size()];
        double[] sx = TiltCompensation.strideMeans(ext, maxGap, lost, x);
        double[] sy = TiltCompensation.strideMeans(ext, maxGap, lost, y);
        double[] cx = new double[in.size()];
        double[] cy = new double[in.size()];
        for (int i = 0; i < in.size(); i++) {
            cx[i] = sx[in.get(i)];
            cy[i] = sy[in.get(i)];
        }
        CompassCalibration c = CircleRefit.refit(cx, cy, in.size());
        return c == null ? new double[] {Double.NaN, Double.NaN} : centre(c);
    }

    /** FieldTest.typicalMounting for a waist NavMote (package-private there): the same draws in the same order. */
    static Mounting waistMounting(Rng rng) {
        return new Mounting(rng.gaussian(0, 3), 2 + rng.gaussian(0, 2), rng.gaussian(0, 2));
    }

    static double[] reading(BodyIron iron, Vec3 bNed, Mat3 r) {
        Vec3 m = iron.apply(r.transposeTimes(bNed));
        return new double[] {m.x(), m.y(), m.z()};
    }

    static double[] gravity(Mat3 r) {
        Vec3 g = r.transposeTimes(new Vec3(0, 0, 1));
        return new double[] {g.x(), g.y(), g.z()};
    }

    /** The analytic ring at the sensor attitude whose gravity reads {@code g} (sensor frame), round the compass. */
    static double[] analytic(BodyIron iron, Vec3 bNed, double[] g) {
        double pitch = Math.atan2(-g[0], Math.hypot(g[1], g[2]));
        double roll = Math.atan2(g[1], g[2]);
        double[] x = new double[360];
        double[] y = new double[360];
        for (int i = 0; i < 360; i++) {
            Mat3 r = Mat3.fromEuler(Math.toRadians(i), pitch, roll);
            double[] h = project(reading(iron, bNed, r), gravity(r));
            x[i] = h[0];
            y[i] = h[1];
        }
        return centre(org.netconsole.core.heading.CompassCalibrator.ring(x, y, 0, 360));
    }

    @Measurement
    void ring() throws Exception {
        int seeds = Integer.getInteger("ring.seeds", 8);
        String name = System.getProperty("ring.walk", "letter-n");
        double maxGap = DetectorSettings.DEFAULTS.maxHalfStepS() * 30.0;
        List<double[]> rows = new ArrayList<>();
        for (int seed = 1; seed <= seeds; seed++) {
            ScenarioSpec spec = switch (name) {
                case "letter-d" -> ScenarioSpec.letterD(20);
                case "circle" -> ScenarioSpec.circle(4, 1);
                default -> ScenarioSpec.letterN(20);
            };
            SimulationResult run =
                    FieldTest.run(spec, seed, LossProfile.CLEAN, Dialect.TINYOS1, MagneticDisturbances.NONE);
            // the truth as FieldTest.run draws it
            ScenarioSpec s = spec.withCircle(Scenarios.drawCircle(spec, Rng.stream(seed, "calibration-circle")));
            Scenarios.Layout layout = Scenarios.layout(s);
            GaitShape shape = GaitShape.typical(s.subject().placement(), Rng.stream(seed, "shape"));
            Walk walk = Walk.generate(layout.plan(), s.subject(), shape, Rng.stream(seed, "gait"));
            Rng body = Rng.stream(seed, "body");
            BodyIron iron = BodyIron.typical(body);
            Mounting mounting = waistMounting(body);
            Vec3 bNed = s.field().ned();
            Path cap = dir.resolve("ours" + seed + ".uart");
            Files.write(cap, run.relayCapture());
            PreparedSession ps = preparedLargest(cap, s.subject().k());
            TimeSpan span = ps.calibrationSpanS().orElseThrow();
            List<Extremum> ext = extrema(ps);
            int n = ext.size();
            List<Integer> in = new ArrayList<>();
            for (int k = 0; k < n; k++) {
                if (span.contains(ext.get(k).tick() / ps.sampleRateHz())) {
                    in.add(k);
                }
            }
            double[] tx = new double[n];
            double[] ty = new double[n];
            double[] mx = new double[n];
            double[] my = new double[n];
            double[][] gw = new double[n][];
            for (int k = 0; k < n; k++) {
                Extremum e = ext.get(k);
                double[] m = new double[3];
                double[] g = new double[3];
                for (int q = e.tick() - 7; q <= e.tick(); q++) {
                    double t = Math.max(0, Math.min(walk.duration(), q / 30.0));
                    Mat3 r = SensorModel.sensorToNed(walk, mounting, t);
                    double[] mq = reading(iron, bNed, r);
                    double[] gq = gravity(r);
                    for (int i = 0; i < 3; i++) {
                        m[i] += mq[i] / 8;
                        g[i] += gq[i] / 8;
                    }
                }
                gw[k] = g;
                double[] h = project(m, g);
                tx[k] = h[0];
                ty[k] = h[1];
                double[] hm = project(new double[] {e.mx(), e.my(), e.mz()}, g);
                mx[k] = hm[0];
                my[k] = hm[1];
            }
            double[] px = ps.horizontalField().hx();
            double[] py = ps.horizontalField().hy();
            double[] gc = new double[3];
            for (int k : in) {
                for (int i = 0; i < 3; i++) {
                    gc[i] += gw[k][i] / in.size();
                }
            }
            // the straights: windows of 13 extrema without curvature, outside the circle
            double[] gs = new double[3];
            double bx = 0;
            double by = 0;
            int nb = 0;
            for (int k = 6; k < n - 6; k++) {
                boolean ok = !in.contains(k)
                        && ext.get(k + 6).tick() - ext.get(k - 6).tick() < 6 * 30;
                for (int j = ext.get(k - 6).tick() - 7; j <= ext.get(k + 6).tick() && ok; j++) {
                    ok = walk.path().curvatureAt(walk.sAt(j / 30.0)) == 0;
                }
                if (ok) {
                    bx += px[k] - mx[k];
                    by += py[k] - my[k];
                    for (int i = 0; i < 3; i++) {
                        gs[i] += gw[k][i];
                    }
                    nb++;
                }
            }
            bx /= Math.max(1, nb);
            by /= Math.max(1, nb);
            double[] r0 = analytic(iron, bNed, gs);
            double[] ra = analytic(iron, bNed, gc);
            double[] tFit = fitted(ext, maxGap, tx, ty, in);
            double[] mFit = fitted(ext, maxGap, mx, my, in);
            double[] pFit = fitted(ext, maxGap, px, py, in);
            double[] f = centre(ps.refitCircle(span.fromS(), span.toS()));
            double lean = Math.toDegrees(Math.atan2(gc[1], gc[2]) - Math.atan2(gs[1], gs[2]));
            // the circle's centripetal: the truth's sideways kinematic acceleration at the sensor (8-sample windows,
            // stride means) against production's v_est omega_est (Weinberg at the true K, turn rate off the headings
            // about the circle's mean field), extrema 6 or more from the circle's ends
            double cxm = 0;
            double cym = 0;
            for (int k : in) {
                cxm += px[k] / in.size();
                cym += py[k] / in.size();
            }
            double[] latTrue = new double[n];
            for (int k = 0; k < n; k++) {
                double sum = 0;
                for (int q = ext.get(k).tick() - 7; q <= ext.get(k).tick(); q++) {
                    double t = Math.max(0, Math.min(walk.duration(), q / 30.0));
                    Mat3 r = SensorModel.sensorToNed(walk, mounting, t);
                    Vec3 fs = SensorModel.specificForce(walk, mounting, t);
                    Vec3 fn = r.times(fs);
                    Vec3 xn = r.times(new Vec3(1, 0, 0));
                    double hn = xn.x() / Math.hypot(xn.x(), xn.y());
                    double he = xn.y() / Math.hypot(xn.x(), xn.y());
                    // kinematic a = gravity - specific force (NED, down positive), along the sensor's right
                    sum += (-fn.x()) * (-he) + (-fn.y()) * hn;
                }
                latTrue[k] = sum / 8;
            }
            double[] wts = {0.125, 0.25, 0.25, 0.25, 0.125};
            double sTrue = 0;
            double sEst = 0;
            double sV = 0;
            double sW = 0;
            double sRoll = 0;
            double sPitch = 0;
            int cnt = 0;
            for (int idx = 6; idx < in.size() - 6; idx++) {
                int k = in.get(idx);
                double lt = 0;
                for (int i = -2; i <= 2; i++) {
                    lt += wts[i + 2] * latTrue[k + i];
                }
                double turn = 0;
                double turnTrue = 0;
                for (int i = k - 2; i < k + 2; i++) {
                    turn += org.netconsole.core.heading.Angles.shortestArc(
                            Math.atan2(py[i] - cym, px[i] - cxm), Math.atan2(py[i + 1] - cym, px[i + 1] - cxm));
                    turnTrue += Math.toRadians(walk.headingAt(ext.get(i + 1).tick() / 30.0)
                            - walk.headingAt(ext.get(i).tick() / 30.0));
                }
                double dt = (ext.get(k + 2).tick() - ext.get(k - 2).tick()) / 30.0;
                double v = org.netconsole.core.step.Weinberg.length(
                                s.subject().k(),
                                ext.get(k & ~1).az(),
                                ext.get(k | 1).az())
                        / (2 * dt / 4);
                double vt = (walk.sAt(ext.get(k + 2).tick() / 30.0)
                                - walk.sAt(ext.get(k - 2).tick() / 30.0))
                        / dt;
                // the turn runs clockwise in the sensor's (Hx, Hy) as psi falls: the centripetal's sign follows
                // production's gravity for k: the stride mean of the accelerations plus v_est omega_est along the
                // horizontal right axis (TiltCompensation's second pass, one iteration), its roll against the truth's
                double[] ga = new double[3];
                double[] gt = new double[3];
                for (int i = -2; i <= 2; i++) {
                    Extremum e = ext.get(k + i);
                    ga[0] += wts[i + 2] * e.ax();
                    ga[1] += wts[i + 2] * e.ay();
                    ga[2] += wts[i + 2] * e.az();
                    for (int c = 0; c < 3; c++) {
                        gt[c] += wts[i + 2] * gw[k + i][c];
                    }
                }
                double ac = v * turn / dt;
                double nrm = Math.sqrt(ga[0] * ga[0] + ga[1] * ga[1] + ga[2] * ga[2]);
                double wx = ga[0] / nrm;
                double wy = ga[1] / nrm;
                double wz = ga[2] / nrm;
                double rx = wy * (-wx * wz) - wz * (-wx * wy);
                double ry = wz * (1 - wx * wx) - wx * (-wx * wz);
                double rz = wx * (-wx * wy) - wy * (1 - wx * wx);
                double rn = Math.sqrt(rx * rx + ry * ry + rz * rz);
                double[] gc2 = {ga[0] + ac * rx / rn, ga[1] + ac * ry / rn, ga[2] + ac * rz / rn};
                sRoll += Math.atan2(gc2[1], gc2[2]) - Math.atan2(gt[1], gt[2]);
                sPitch +=
                        Math.atan2(-gc2[0], Math.hypot(gc2[1], gc2[2])) - Math.atan2(-gt[0], Math.hypot(gt[1], gt[2]));
                sEst += v * turn / dt;
                sTrue += lt;
                sV += v / vt;
                sW += turn / turnTrue;
                cnt++;
            }
            System.out.println(String.format(
                    Locale.ROOT,
                    "OURS %s seed %d centripetal: true sideways %+.4f, v_est omega_est %+.4f m/s^2 (est/true %.3f),"
                            + " v_est/v_true %.3f, omega_est/omega_true %.3f | circle's gravity roll error %+.3f deg, pitch"
                            + " %+.3f deg",
                    name,
                    seed,
                    sTrue / cnt,
                    sEst / cnt,
                    sEst / sTrue,
                    sV / cnt,
                    sW / cnt,
                    Math.toDegrees(sRoll / cnt),
                    Math.toDegrees(sPitch / cnt)));
            double[] row = {
                ra[0] - r0[0],
                ra[1] - r0[1],
                tFit[0] - ra[0],
                tFit[1] - ra[1],
                mFit[0] - tFit[0],
                mFit[1] - tFit[1],
                pFit[0] - mFit[0] - bx,
                pFit[1] - mFit[1] - by,
                f[0] - pFit[0],
                f[1] - pFit[1],
                f[0] - r0[0] - bx,
                f[1] - r0[1] - by,
                bx,
                by
            };
            rows.add(row);
            System.out.println(String.format(
                    Locale.ROOT,
                    "OURS %s seed %d r %.2f v %.2f n %d (straights %d) lean %+.2f deg | lean A %+.3f/%+.3f | sampling,"
                            + " gait, fit T %+.3f/%+.3f | lines M %+.3f/%+.3f | ours P %+.3f/%+.3f | strays+levelling F"
                            + " %+.3f/%+.3f | total %+.3f/%+.3f | straights' bias %+.3f/%+.3f",
                    name,
                    seed,
                    s.circle().radiusM(),
                    s.circle().speedMs(),
                    in.size(),
                    nb,
                    lean,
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
                    row[13]));
        }
        String[] names = {"lean A", "T", "lines M", "ours P", "F", "total", "straights"};
        StringBuilder sb = new StringBuilder("OURS median (signed) dX/dY:");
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

    /** The capture's largest session prepared at Weinberg K {@code k}, as process would (DetectorSettings.DEFAULTS). */
    static PreparedSession preparedLargest(Path cap, double k) throws IOException {
        List<Message> msgs = new ArrayList<>();
        PacketInput.read(cap, rp -> msgs.add(rp.message()));
        SessionLines lines = DeadReckoning.reassemble(msgs).stream()
                .max((a, b) -> Integer.compare(a.size(), b.size()))
                .orElseThrow();
        return DeadReckoning.prepare(lines, DetectorSettings.DEFAULTS, k);
    }

    /** The session's step extrema in walk order: each step's maximum, then its minimum. */
    static List<Extremum> extrema(PreparedSession ps) {
        List<Extremum> ext = new ArrayList<>();
        for (int i = 0; i < ps.steps().count(); i++) {
            ext.add(ps.steps().maxima().get(i));
            ext.add(ps.steps().minima().get(i));
        }
        return ext;
    }
}
