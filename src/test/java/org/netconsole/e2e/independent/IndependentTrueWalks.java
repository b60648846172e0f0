package org.netconsole.e2e.independent;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.netconsole.core.testing.Measurements.Measurement;

/**
 * Issue 12's walks by a NavMote without body iron or accelerometer bias, processed through the true (identity) compass calibration: the
 * per-step heading alone, as {@code accuracy --heading-floor}'s "true calibration" row on our simulator. The rotation
 * is read by calibrate-k on an iron-free 75 m walk through the same identity (the K walk is straight: its rotation
 * is the mounting's as the per-step pipeline sees it). A measurement command (asserts nothing): {@code mvn -B -q -pl
 * e2e -am test -DskipTests -Dmeasure=IndependentTrueWalks [-Dmeasure.args=walksBothWays]}; prints MEASURE lines.
 */
class IndependentTrueWalks {
    final Path dir;

    IndependentTrueWalks(Path dir) {
        this.dir = dir;
    }

    /**
     * The field's environment (its noise) with no hard or soft iron and no accelerometer bias: a bias tilts every
     * stride mean alike (6 mg is 0.35 deg of pitch, 0.8 deg of heading once per turn), which a ring fitted to the
     * walker's own extrema absorbs as iron and the identity cannot.
     */
    static FieldWalk.Environment ironFree() {
        FieldWalk.Environment f = FieldWalk.Environment.field(Trials.DECLINATION_DEG);
        return new FieldWalk.Environment(
                f.fieldUt(),
                f.inclinationDeg(),
                f.declinationDeg(),
                new double[3],
                new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                f.accNoiseMg(),
                new double[3],
                f.magNoiseUt());
    }

    @Measurement
    void walks() throws Exception {
        walks(false);
    }

    @Measurement
    void walksBothWays() throws Exception {
        walks(true);
    }

    private void walks(boolean bothWays) throws Exception {
        Subject u = Subject.waistNormal();
        int seeds = Integer.getInteger("independent.seeds", 10);
        FieldWalk.Environment env = ironFree();
        Path compass = dir.resolve("identity.json");
        Files.writeString(compass, "{\"xsf\": 1, \"ysf\": 1, \"xoff\": 0, \"yoff\": 0, \"xy\": 0}");
        for (Trials.Walk kind : Trials.Walk.values()) {
            StringBuilder sb = new StringBuilder();
            double[][] f = new double[3][seeds];
            for (int i = 0; i < seeds; i++) {
                long seed = i + 1;
                String tag = kind.name().toLowerCase(Locale.ROOT) + seed + (bothWays ? "-2w" : "") + "-true";
                Trials.Trial k =
                        Trials.kTrial(u, Network.Config.field(), seed + 1000, env, Trials.Circle.drawn(u, seed + 1000));
                Path kd = k.write(dir.resolve(tag + "-k"));
                double[] kr = Operator.calibrateK(
                        kd.resolve("relay.uart"), 75.0, Trials.K_WALK_DIRECTION_DEG, Trials.DECLINATION_DEG, compass);
                Trials.Trial t = Trials.walk(kind, u, Network.Config.field(), seed, bothWays, env);
                Path d = t.write(dir.resolve(tag));
                Path out = d.resolve("out");
                Operator.process(
                                d.resolve("relay.uart"),
                                out,
                                kr[0],
                                kr[1],
                                "--start",
                                Trials.START_E + "," + Trials.START_N,
                                "--calibration",
                                compass.toString())
                        .ok();
                Trials.Session s = t.sessions().get(0);
                FieldWalk w = s.walk();
                Operator.Figures op = Operator.score(
                        w,
                        Operator.csv(out.resolve(IndependentDrTest.label(s) + ".csv")),
                        w.events.get(1)[0]);
                sb.append(String.format(
                        Locale.ROOT,
                        "%n  seed %d rot %.2f: %+.2f%% %.2f deg %.2f%%",
                        seed,
                        kr[1],
                        op.distanceErrPct(),
                        op.headingMedianDeg(),
                        op.rmsPct()));
                f[0][i] = Math.abs(op.distanceErrPct());
                f[1][i] = op.headingMedianDeg();
                f[2][i] = op.rmsPct();
            }
            System.out.println(String.format(
                            Locale.ROOT,
                            "MEASURE true calibration walk %s%s (worst / median): |distance| %s %%, heading %s deg, "
                                    + "path RMS %s %%",
                            kind,
                            bothWays ? " circle both ways" : "",
                            IndependentMeasure.wm(f[0]),
                            IndependentMeasure.wm(f[1]),
                            IndependentMeasure.wm(f[2]))
                    + sb);
        }
    }
}
