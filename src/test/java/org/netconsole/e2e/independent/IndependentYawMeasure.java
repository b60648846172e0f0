package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.testing.Measurements.Measurement;

/**
 * The centripetal correction's forward share on the independent generator (docs/ACCURACY.md "Branch yaw17"; OURS:
 * {@code e2e.ours.OursYawMeasure}). TiltCompensation takes v*omega out along the sensor's horizontal right axis; the
 * generator puts the centripetal v^2 kappa across the PATH and yaws the sensor by the mounting yaw and the pelvis
 * rotation against it ({@link FieldWalk}'s yawA), so -a_c sin(delta) = v^2 kappa sin(mount yaw + pelvis yaw) is left
 * along the sensor's X, and the lever arm adds -omega^2 arm. Per seed of the walk ({@code -Dyaw.walk=CIRCLE|LETTER_N|
 * LETTER_D|CORRIDORS}, default CIRCLE), at the firmware's extrema's 8-sample windows, stride means (weights 1/8, 1/4,
 * 1/4, 1/4, 1/8) of delta, a_c, both forward parts and the Hx each moves (the true field through the generator's
 * gravity at the window's attitude with and without it), grouped into the calibration circle, the walk's turns and its
 * straights. Prints YAW lines; asserts nothing:
 * {@code mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=IndependentYawMeasure}.
 */
class IndependentYawMeasure {
    IndependentYawMeasure(Path dir) {}

    @Measurement
    void yaw() {
        Subject u = Subject.waistNormal();
        Trials.Walk kind = Trials.Walk.valueOf(System.getProperty("yaw.walk", "CIRCLE"));
        boolean bothWays = Boolean.getBoolean("yaw.bothWays");
        int seeds = Integer.getInteger("yaw.seeds", 10);
        String[] groups = {"calibration circle", "walk's turns", "walk's straights"};
        double[] wts = {0.125, 0.25, 0.25, 0.25, 0.125};
        for (int seed = 1; seed <= seeds; seed++) {
            FieldWalk w = Trials.walk(kind, u, Network.Config.lossless(), seed, bothWays)
                    .sessions()
                    .get(0)
                    .walk();
            Trials.Circle c = bothWays ? Trials.Circle.drawn(u, seed).bothWaysRound() : Trials.Circle.drawn(u, seed);
            double circleEnd = c.path(0).length();
            // per sample: delta deg, a_c, forward centripetal share, lever arm, Hx of each
            int n = w.samples;
            double[] yaw = new double[n];
            double[][] q = new double[n][];
            double[] yawO = new double[n];
            int si = 0;
            for (int j = 0; j < n; j++) {
                double t = j / FieldWalk.FS;
                while (si < w.steps.size() - 1 && w.steps.get(si).tEnd() <= t) {
                    si++;
                }
                FieldWalk.Step st = w.steps.get(si);
                if (t >= st.tStart() && t < st.tEnd()) {
                    double frac = (t - st.tStart()) / (st.tEnd() - st.tStart());
                    yawO[j] = u.yawOscDeg() * Math.sin(Math.PI * (si + frac) - 0.4); // FieldWalk's, steady steps
                }
                yaw[j] = Math.toRadians(w.path.at(w.sAt[j])[2] + yawO[j]);
            }
            double arm = FieldWalk.leverArm(u);
            double inc = Math.toRadians(w.env.inclinationDeg());
            double decl = Math.toRadians(w.env.declinationDeg());
            double bN = w.env.fieldUt() * Math.cos(inc) * Math.cos(decl);
            double bE = w.env.fieldUt() * Math.cos(inc) * Math.sin(decl);
            double bD = w.env.fieldUt() * Math.sin(inc);
            for (int j = 1; j < n - 1; j++) {
                double v = (w.sAt[j + 1] - w.sAt[j - 1]) * FieldWalk.FS / 2;
                double[] pos = w.path.at(w.sAt[j]);
                double ac = v * v * pos[3];
                double mount = Math.toRadians(u.mountYawDeg() + yawO[j]);
                // the velocity lies along the path: delta, the velocity clockwise of the sensor's X, is -mount
                double fwdC = ac * Math.sin(mount);
                double omega = (yaw[j + 1] - yaw[j - 1]) * FieldWalk.FS / 2;
                double fwdA = -omega * omega * arm;
                double roll = Math.toRadians(
                        u.mountRollDeg() + Math.toDegrees(FieldWalk.LEAN_INTO_TURN * Math.atan(ac / FieldWalk.G)));
                double pitch = Math.toRadians(u.mountPitchDeg());
                double y = yaw[j] + Math.toRadians(u.mountYawDeg());
                double[] m = FieldWalk.toBody(bN, bE, bD, y, pitch, roll);
                double[] g = FieldWalk.toBody(0, 0, 1, y, pitch, roll);
                double hx0 = IndependentRingMeasure.project(m, g)[0];
                double[] hx = new double[2];
                double[] f = {fwdC, fwdA};
                for (int i = 0; i < 2; i++) {
                    // gravity-positive reading: gravity minus the acceleration, along the sensor's horizontal X
                    double a = f[i] / FieldWalk.G;
                    double[] gf = FieldWalk.toBody(-a * Math.cos(y), -a * Math.sin(y), 1, y, pitch, roll);
                    hx[i] = IndependentRingMeasure.project(m, gf)[0] - hx0;
                }
                q[j] = new double[] {-Math.toDegrees(mount), ac, fwdC, fwdA, hx[0], hx[1]};
            }
            List<Integer> ticks = new ArrayList<>();
            for (byte[] line : w.lines(1, 0, 0, 0, false)) {
                if (line[0] == 'M' || line[0] == 'm') {
                    ticks.add((line[1] & 0xff) | (line[2] & 0xff) << 8 | (line[3] & 0xff) << 16);
                }
            }
            double[][] win = new double[ticks.size()][6];
            for (int k = 0; k < ticks.size(); k++) {
                for (int j = ticks.get(k) - 7; j <= ticks.get(k); j++) {
                    for (int i = 0; i < 6; i++) {
                        win[k][i] += q[Math.max(1, Math.min(n - 2, j))][i] / 8;
                    }
                }
            }
            double[][] acc = new double[3][7];
            for (int k = 6; k < ticks.size() - 6; k++) {
                int t0 = ticks.get(k - 2) - 7;
                int t1 = ticks.get(k + 2);
                if (t1 - t0 > 3 * FieldWalk.FS) {
                    continue; // not one stride of steady walking
                }
                int curved = 0;
                boolean inCircle = true;
                boolean after = true;
                for (int j = t0; j <= t1; j++) {
                    double s = w.sAt[Math.max(0, Math.min(n - 1, j))];
                    curved += w.path.at(s)[3] != 0 ? 1 : 0;
                    inCircle &= s < circleEnd;
                    after &= s > circleEnd;
                }
                int len = t1 - t0 + 1;
                int grp = inCircle ? 0 : !after ? -1 : curved == len ? 1 : curved == 0 ? 2 : -1;
                if (grp < 0) {
                    continue;
                }
                for (int i = -2; i <= 2; i++) {
                    for (int cI = 0; cI < 6; cI++) {
                        acc[grp][cI] += wts[i + 2] * win[k + i][cI];
                    }
                }
                acc[grp][6]++;
            }
            for (int gI = 0; gI < 3; gI++) {
                double cnt = Math.max(1, acc[gI][6]);
                System.out.println(String.format(
                        Locale.ROOT,
                        "YAW %s%s seed %d mount yaw %+.2f deg | %-18s (%3.0f stride means): delta %+.2f deg, a_c %+.3f,"
                                + " -a_c sin(delta) %+.4f, lever arm %+.4f m/s^2 | Hx moved: -a_c sin(delta) %+.3f,"
                                + " lever arm %+.3f uT",
                        kind,
                        bothWays ? " both ways" : "",
                        seed,
                        u.mountYawDeg(),
                        groups[gI],
                        acc[gI][6],
                        acc[gI][0] / cnt,
                        acc[gI][1] / cnt,
                        acc[gI][2] / cnt,
                        acc[gI][3] / cnt,
                        acc[gI][4] / cnt,
                        acc[gI][5] / cnt));
            }
        }
    }
}
