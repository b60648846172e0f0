package org.netconsole.e2e.independent;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Issue 12's walks that do not go round the compass (the letters N and D, a 4 m circle, corridors with stops
 * and a room), each after the seed's calibration circle walked at 0.8-1.4 m/s on 1-3 m, field losses, through
 * the README's operator procedure: {@code calibrate-compass WALK --refine}, K and the rotation from
 * {@code calibrate-k} on the subject's 75 m walk read with that calibration, {@code process} with the known
 * declination and the start mark. The reference run takes the calibration of a clean stadium lap of the same
 * subject and NavMote instead. Heading: median over the steps after the calibration circle; distance and path
 * RMS over the whole session. The figures over 10 seeds: {@link IndependentMeasure#walks}.
 */
class IndependentWalksTest {
    @TempDir
    Path dir;

    /** One walk's figures, operator procedure or with the reference calibration. */
    static Operator.Figures run(Trials.Walk kind, Subject u, long seed, Path dir, boolean reference) throws Exception {
        return run(kind, u, seed, dir, reference, false);
    }

    /** {@link #run(Trials.Walk, Subject, long, Path, boolean)}, the circle walked once each way if {@code bothWays}. */
    static Operator.Figures run(Trials.Walk kind, Subject u, long seed, Path dir, boolean reference, boolean bothWays)
            throws Exception {
        Trials.Trial t = Trials.walk(kind, u, Network.Config.field(), seed, bothWays);
        String tag = kind.name().toLowerCase(Locale.ROOT) + seed + (reference ? "-ref" : "") + (bothWays ? "-2w" : "");
        Path d = t.write(dir.resolve(tag));
        Path compass = d.resolve("compass.json");
        if (reference) {
            Trials.Trial lap = Trials.track(u, 1, Network.Config.lossless(), seed + 500);
            Path ld = lap.write(dir.resolve(tag + "-lap"));
            Operator.netconsole(
                            "calibrate-compass",
                            ld.resolve("relay.uart").toString(),
                            "--refine",
                            "-o",
                            compass.toString())
                    .ok();
        } else {
            Operator.netconsole(
                            "calibrate-compass",
                            d.resolve("relay.uart").toString(),
                            "--refine",
                            "-o",
                            compass.toString())
                    .ok();
        }
        double[] kr = IndependentDrTest.operatorK(u, seed + 1000, dir.resolve(tag + "-k"), compass);
        Path out = d.resolve("out");
        List<String> more = new ArrayList<>(List.of("--start", Trials.START_E + "," + Trials.START_N));
        if (reference) {
            more.add("--calibration");
            more.add(compass.toString());
        }
        Operator.process(d.resolve("relay.uart"), out, kr[0], kr[1], more.toArray(String[]::new))
                .ok();
        if (Boolean.getBoolean("independent.verbose")) {
            System.out.println("  " + tag + ": K " + kr[0] + " rot " + kr[1] + " "
                    + Operator.summary(out).toString());
        }
        Trials.Session s = t.sessions().get(0);
        FieldWalk w = s.walk();
        return Operator.score(
                w,
                Operator.csv(out.resolve(IndependentDrTest.label(s) + ".csv")),
                w.events.get(1)[0]);
    }

    /**
     * Seed 7 (its circle: r 2.78 m at 1.30 m/s), each walk against bounds a little above what it measured (in the
     * comments); issue 12's targets are |distance| 1%, path RMS 0.8%, heading 0.5 deg, which the letters' and the
     * corridors' heading and the letters' and circle walk's path miss (docs/ACCURACY.md "Issue 12 section 1").
     */
    @Test
    void lettersCircleAndCorridorsAfterACircleAtWalkingSpeed() throws Exception {
        Subject u = Subject.waistNormal();
        // walk: {|distance| %, path RMS %, heading median deg} bounds; measured in the comments. Since the pelvis's
        // forward acceleration leads the vertical and carries the within-step speed swing (as on real lower backs)
        // the circle-decided one-way heading is worse on N and the circle walk, better on the corridors (before:
        // N -0.10%, 0.77%, 0.73 deg; D -0.35%, 0.64%, 0.58 deg; circle +0.70%, 1.26%, 0.47 deg; corridors +0.54%,
        // 0.38%, 1.18 deg): the bounds are re-set on the physical figures, docs/ACCURACY.md "Branch physind"
        double[][] bounds = {
            {1.0, 1.25, 1.4}, // N: -0.09%, 1.17%, 1.31 deg
            {1.0, 0.8, 0.75}, // D: +0.15%, 0.63%, 0.61 deg
            {1.0, 1.4, 1.0}, // circle: +0.97%, 0.46%, 0.94 deg
            {1.25, 0.5, 1.45}, // corridors: +1.11%, 0.37%, 1.14 deg
        };
        // the circle's pitch levelled from one stride per heading sector (branch heading11) moves seed 7's circle walk
        // 0.81 -> 0.94 deg and its corridors 1.38 -> 1.14 deg; over 10 seeds one way the circle walk's median 0.75 ->
        // 0.80, corridors 0.90 both, ours 1.23 -> 0.81 (docs/ACCURACY.md "Main at the end of the tenth session")
        // with the generator's physical bout ends (the default since branch ends4) N +0.82%, 0.68%, 1.10 deg; D +0.65%,
        // 0.65%, 0.67 deg; circle +0.97%, 0.41%, 0.81 deg; corridors (was +0.36%, 0.42%, 0.60 deg) +1.11%, 0.40%,
        // 1.38 deg: its four stops each start a bout whose first step moves the pelvis half a step and is counted at
        // a whole one, and its circle's calibration turns the rotation 0.3 deg (docs/ACCURACY.md "Branch ends4")
        StringBuilder sb = new StringBuilder();
        List<Operator.Figures> figures = new ArrayList<>();
        for (Trials.Walk kind : Trials.Walk.values()) {
            Operator.Figures f = run(kind, u, 7, dir, false);
            figures.add(f);
            sb.append(String.format(
                    Locale.ROOT,
                    " %s: %+.2f%% %.2f%% %.2f deg;",
                    kind,
                    f.distanceErrPct(),
                    f.rmsPct(),
                    f.headingMedianDeg()));
        }
        System.out.println("INDEPENDENT walks, seed 7:" + sb); // every walk's figures before any bound fails
        for (Trials.Walk kind : Trials.Walk.values()) {
            Operator.Figures f = figures.get(kind.ordinal());
            double[] b = bounds[kind.ordinal()];
            assertThat(Math.abs(f.distanceErrPct()))
                    .as(kind + " distance error %")
                    .isLessThanOrEqualTo(b[0]);
            assertThat(f.rmsPct()).as(kind + " path RMS %").isLessThanOrEqualTo(b[1]);
            assertThat(f.headingMedianDeg()).as(kind + " heading median deg").isLessThanOrEqualTo(b[2]);
        }
    }
}
