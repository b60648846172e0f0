package org.netconsole.e2e.ours;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.TimeSpan;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.testing.Measurements.Measurement;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.Rng;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.Scenarios;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.sensor.BodyIron;
import org.netconsole.sim.sensor.BodyMotion;
import org.netconsole.sim.sensor.Mat3;
import org.netconsole.sim.sensor.Mounting;
import org.netconsole.sim.sensor.SensorModel;
import org.netconsole.sim.sensor.Vec3;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.GaitShape;
import org.netconsole.sim.walker.Walk;

/**
 * The centripetal correction's forward share on OUR simulator (docs/ACCURACY.md "Branch yaw17"): TiltCompensation takes
 * v*omega out along the sensor's horizontal right axis, but the centripetal acceleration is perpendicular to the pelvis
 * velocity; where the sensor's X is yawed by delta against that velocity, a_c sin(delta) is left along X. Per seed of
 * the accuracy command's walk ({@code -Dyaw.walk=circle|letter-n|letter-d}, default circle), lossless: at the received
 * extrema's 8-sample windows, stride means (weights 1/8, 1/4, 1/4, 1/4, 1/8) of delta (the centre of mass's velocity
 * clockwise of the sensor's horizontal X), the centripetal a_c (the centre of mass's acceleration across its velocity), the
 * horizontal kinematic acceleration along the sensor's horizontal X from the centre of mass and from the lever arm, and
 * the Hx that the forward part moves (true field through the true gravity with and without it); grouped into the
 * calibration circle, the walk's turns and its straights (stride means clear of a bout's edges). Also production's Hx
 * less the line's magnetometer through the window's true gravity, split into the lines' own stride means against the
 * true gravity's, TiltCompensation's centripetal correction, and the true stride mean against the window's. Prints YAW
 * lines; asserts nothing:
 * {@code mvn -B -q -pl e2e -am test -DskipTests -Dmeasure.package=org.netconsole.e2e.ours -Dmeasure=OursYawMeasure}.
 */
class OursYawMeasure {
    private static final double H = 1.0 / 240;
    final Path dir;

    OursYawMeasure(Path dir) {
        this.dir = dir;
    }

    /** Per-sample quantities: delta deg, a_c, forward COM, forward lever arm (m/s^2), Hx moved by the forward part. */
    static double[] sample(Walk walk, Mounting mounting, BodyIron iron, Vec3 bNed, double t) {
        Mat3 body = BodyMotion.bodyToNed(walk, t);
        Mat3 r = SensorModel.sensorToNed(walk, mounting, t);
        Vec3 xn = r.times(new Vec3(1, 0, 0));
        double hn = xn.x() / Math.hypot(xn.x(), xn.y());
        double he = xn.y() / Math.hypot(xn.x(), xn.y());
        Vec2 p0 = walk.comAt(t - H);
        Vec2 p2 = walk.comAt(t + H);
        double vn = (p2.north() - p0.north()) / (2 * H);
        double ve = (p2.east() - p0.east()) / (2 * H);
        double vv = Math.hypot(vn, ve);
        Vec3 aCom = BodyMotion.accelerationNed(walk, t);
        Vec3 aArm = BodyMotion.leverArmNed(walk, t, walk.subject().placement().leverArmM(), body);
        // delta: the velocity clockwise of the sensor's X; a_c: across the velocity, to its right (a_c right(v) has
        // -a_c sin(delta) along X)
        double delta = vv < 0.2 ? Double.NaN : Math.atan2(hn * ve - he * vn, hn * vn + he * ve);
        double ac = vv < 0.2 ? Double.NaN : (aCom.x() * -ve + aCom.y() * vn) / vv;
        double fCom = aCom.x() * hn + aCom.y() * he;
        double fArm = aArm.x() * hn + aArm.y() * he;
        // Hx that a forward acceleration moves: the true field through the true gravity with it (gravity minus
        // acceleration) against without it; for the centre of mass's part, the lever arm's and -a_c sin(delta) alone
        double[] m = OursRingMeasure.reading(iron, bNed, r);
        double[] g = OursRingMeasure.gravity(r);
        double hx0 = OursRingMeasure.project(m, g)[0];
        double[] hx = new double[3];
        double[] fwds = {fCom, fArm, vv < 0.2 ? 0 : -ac * Math.sin(delta)};
        for (int i = 0; i < 3; i++) {
            double fwd = fwds[i] / 9.80665;
            Vec3 fs = r.transposeTimes(new Vec3(-fwd * hn, -fwd * he, 0));
            double[] gf = {g[0] + fs.x(), g[1] + fs.y(), g[2] + fs.z()};
            hx[i] = OursRingMeasure.project(m, gf)[0] - hx0;
        }
        return new double[] {Math.toDegrees(delta), ac, fCom, fArm, hx[0], hx[1], hx[2]};
    }

    @Measurement
    void yaw() throws Exception {
        int seeds = Integer.getInteger("yaw.seeds", 8);
        String name = System.getProperty("yaw.walk", "circle");
        boolean bothWays = Boolean.getBoolean("yaw.bothWays");
        double[] wts = {0.125, 0.25, 0.25, 0.25, 0.125};
        String[] groups = {"calibration circle", "walk's turns", "walk's straights"};
        for (int seed = 1; seed <= seeds; seed++) {
            ScenarioSpec spec = switch (name) {
                case "letter-d" -> ScenarioSpec.letterD(20);
                case "letter-n" -> ScenarioSpec.letterN(20);
                default -> ScenarioSpec.circle(4, 1);
            };
            if (bothWays) {
                spec = spec.withCircle(new ScenarioSpec.Circle(
                        spec.circle().radiusM(), spec.circle().speedMs(), true));
            }
            SimulationResult run =
                    FieldTest.run(spec, seed, LossProfile.CLEAN, Dialect.TINYOS1, MagneticDisturbances.NONE);
            ScenarioSpec s = spec.withCircle(Scenarios.drawCircle(spec, Rng.stream(seed, "calibration-circle")));
            Scenarios.Layout layout = Scenarios.layout(s);
            GaitShape shape = GaitShape.typical(s.subject().placement(), Rng.stream(seed, "shape"));
            Walk walk = Walk.generate(layout.plan(), s.subject(), shape, Rng.stream(seed, "gait"));
            Rng body = Rng.stream(seed, "body");
            BodyIron iron = BodyIron.typical(body);
            Mounting mounting = OursRingMeasure.waistMounting(body);
            Vec3 bNed = s.field().ned();
            Path cap = dir.resolve("yaw" + seed + ".uart");
            Files.write(cap, run.relayCapture());
            PreparedSession ps =
                    OursRingMeasure.preparedLargest(cap, s.subject().k());
            TimeSpan span = ps.calibrationSpanS().orElseThrow();
            List<Extremum> ext = OursRingMeasure.extrema(ps);
            int n = ext.size();
            double[] px = ps.horizontalField().hx();
            double[][] win = new double[n][];
            double[][] gw = new double[3][n];
            for (int k = 0; k < n; k++) {
                double[] sum = new double[11];
                for (int q = ext.get(k).tick() - 7; q <= ext.get(k).tick(); q++) {
                    double t = Math.max(0, Math.min(walk.duration(), q / 30.0));
                    double[] v = sample(walk, mounting, iron, bNed, t);
                    double[] g = OursRingMeasure.gravity(SensorModel.sensorToNed(walk, mounting, t));
                    for (int i = 0; i < 7; i++) {
                        sum[i] += v[i] / 8;
                    }
                    for (int i = 0; i < 3; i++) {
                        gw[i][k] += g[i] / 8;
                    }
                }
                win[k] = sum;
            }
            // production's Hx less the line's magnetometer through the window's true gravity (every cause in
            // production's gravity at once), split: the lines' stride means against the true gravity's (the
            // accelerations they hold), production's centripetal correction, the true stride mean against the window's
            double maxGap = DetectorSettings.DEFAULTS.maxHalfStepS() * 30.0;
            boolean[] lost = new boolean[n];
            double[][] raw = new double[3][n];
            for (int k = 0; k < n; k++) {
                raw[0][k] = ext.get(k).ax();
                raw[1][k] = ext.get(k).ay();
                raw[2][k] = ext.get(k).az();
            }
            double[][] rs = new double[3][];
            double[][] ts = new double[3][];
            for (int i = 0; i < 3; i++) {
                rs[i] = org.netconsole.core.heading.TiltCompensation.strideMeans(ext, maxGap, lost, raw[i]);
                ts[i] = org.netconsole.core.heading.TiltCompensation.strideMeans(ext, maxGap, lost, gw[i]);
            }
            for (int k = 0; k < n; k++) {
                Extremum e = ext.get(k);
                double[] m = {e.mx(), e.my(), e.mz()};
                double hw = OursRingMeasure.project(m, new double[] {gw[0][k], gw[1][k], gw[2][k]})[0];
                double hr = OursRingMeasure.project(m, new double[] {rs[0][k], rs[1][k], rs[2][k]})[0];
                double ht = OursRingMeasure.project(m, new double[] {ts[0][k], ts[1][k], ts[2][k]})[0];
                win[k][7] = px[k] - hw;
                win[k][8] = hr - ht;
                win[k][9] = px[k] - hr;
                win[k][10] = ht - hw;
            }
            double[][] acc = new double[3][12];
            for (int k = 6; k < n - 6; k++) {
                if (ext.get(k + 2).tick() - ext.get(k - 2).tick() > 3 * 30) {
                    continue; // not one stride of steady walking
                }
                double t0 = (ext.get(k - 2).tick() - 7) / 30.0;
                double t1 = ext.get(k + 2).tick() / 30.0;
                boolean inSpan = span.contains(t0) && span.contains(t1);
                boolean outSpan = !span.contains(t0) && !span.contains(t1) && t0 > span.toS();
                int curved = 0;
                int samples = 0;
                for (double t = t0; t <= t1; t += 1 / 30.0) {
                    curved += walk.path().curvatureAt(walk.sAt(t)) != 0 ? 1 : 0;
                    samples++;
                }
                int grp = inSpan ? 0 : !outSpan ? -1 : curved == samples ? 1 : curved == 0 ? 2 : -1;
                if (grp < 0) {
                    continue;
                }
                double[] sm = new double[11];
                for (int i = -2; i <= 2; i++) {
                    for (int c = 0; c < 11; c++) {
                        sm[c] += wts[i + 2] * win[k + i][c];
                    }
                }
                if (java.util.Arrays.stream(sm).anyMatch(Double::isNaN)) {
                    continue; // no velocity, or no stride mean (a bout's edge)
                }
                for (int c = 0; c < 11; c++) {
                    acc[grp][c] += sm[c];
                }
                acc[grp][11]++;
            }
            for (int gI = 0; gI < 3; gI++) {
                double c = Math.max(1, acc[gI][11]);
                double d = acc[gI][0] / c;
                double ac = acc[gI][1] / c;
                System.out.println(String.format(
                        Locale.ROOT,
                        "YAW %s%s seed %d mount yaw %+.2f deg | %-18s (%3.0f stride means): delta %+.2f deg, a_c %+.3f,"
                                + " -a_c sin(delta) %+.4f, forward COM %+.4f, lever arm %+.4f m/s^2 | Hx moved: COM"
                                + " %+.3f, lever arm %+.3f, -a_c sin(delta) %+.3f uT | production's gravity %+.3f uT: lines' stride"
                                + " means %+.3f, centripetal correction %+.3f, true stride mean less window %+.3f",
                        name,
                        bothWays ? " both ways" : "",
                        seed,
                        mounting.yawDeg(),
                        groups[gI],
                        acc[gI][11],
                        d,
                        ac,
                        -ac * Math.sin(Math.toRadians(d)),
                        acc[gI][2] / c,
                        acc[gI][3] / c,
                        acc[gI][4] / c,
                        acc[gI][5] / c,
                        acc[gI][6] / c,
                        acc[gI][7] / c,
                        acc[gI][8] / c,
                        acc[gI][9] / c,
                        acc[gI][10] / c));
            }
        }
    }
}
