package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.testing.Measurements.Measurement;

/**
 * The measurement run behind docs/INDEPENDENT.md: the track figures for several seeds and with one
 * input feature switched off at a time (sensitivity), so a failing figure can be traced to what
 * causes it. A measurement command (asserts nothing; the targets are in the Independent*Test classes):
 * {@code mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=IndependentMeasure [-Dmeasure.args="lowerBackSeeds
 * matching*"]}; prints MEASURE lines.
 */
class IndependentMeasure {
    final Path dir;

    IndependentMeasure(Path dir) {
        this.dir = dir;
    }

    /** Heading diagnostics: signed mean error, and the median error of a 4-step running mean. */
    static String headingDetail(FieldWalk w, List<Operator.Row> rows) {
        List<Double> err = new ArrayList<>();
        double prevT = 0;
        for (Operator.Row r : rows) {
            double s0 = w.sAtTime(prevT);
            double s1 = w.sAtTime(r.t());
            if (!r.interpolated() && s1 - s0 > 0.2) {
                err.add(Operator.wrap(r.heading() - w.path.at((s0 + s1) / 2)[2]));
            }
            prevT = r.t();
        }
        double mean = err.stream().mapToDouble(Double::doubleValue).average().orElse(Double.NaN);
        double[] smooth = new double[Math.max(0, err.size() - 3)];
        for (int i = 0; i < smooth.length; i++) {
            smooth[i] = Math.abs((err.get(i) + err.get(i + 1) + err.get(i + 2) + err.get(i + 3)) / 4);
        }
        double[] abs = err.stream().mapToDouble(Math::abs).toArray();
        double[] dev = err.stream().mapToDouble(e -> Math.abs(e - mean)).toArray();
        return String.format(
                Locale.ROOT,
                "heading signed mean %+.2f, median |err| %.2f, median |err - mean| %.2f, "
                        + "median |4-step mean| %.2f",
                mean,
                Operator.median(abs),
                Operator.median(dev),
                smooth.length == 0 ? Double.NaN : Operator.median(smooth));
    }

    static Trials.Circle circle(Subject u, long seed, double radiusM) {
        return Double.isNaN(radiusM) ? Trials.Circle.drawn(u, seed) : Trials.Circle.legacy(u, radiusM);
    }

    void track(String name, Subject u, FieldWalk.Environment env, long seed, boolean trueK) throws Exception {
        track(name, u, env, seed, trueK, Double.NaN);
    }

    /** {@code circleR}: the calibration circle's radius, walked at 0.8 pace once (NaN: each seed's own circle). */
    void track(String name, Subject u, FieldWalk.Environment env, long seed, boolean trueK, double circleR)
            throws Exception {
        double[] kr;
        Trials.Trial kt = Trials.kTrial(u, Network.Config.field(), seed, env, circle(u, seed, circleR));
        Path kd = kt.write(dir.resolve(name + "-k"));
        kr = Operator.calibrateK(kd.resolve("relay.uart"), 75.0, Trials.K_WALK_DIRECTION_DEG, Trials.DECLINATION_DEG);
        Path kout = kd.resolve("out");
        Operator.netconsole("process", kd.resolve("relay.uart").toString(), "--out", kout.toString())
                .ok();
        List<Operator.Row> krows = Operator.csv(kout.resolve(String.format("%04x-%d.csv", Trials.NAVMOTE, 3)));
        FieldWalk kw = kt.sessions().get(0).walk();
        double e2 = kw.events.get(1)[0];
        long kSteps = krows.stream().filter(r -> r.t() > e2).count();
        long kTrue = kw.steps.stream().filter(st -> st.tStart() >= e2).count();
        StringBuilder lost = new StringBuilder();
        for (FieldWalk.Step st : kw.steps) {
            if (st.tStart() >= e2
                    && krows.stream()
                            .noneMatch(r -> Math.abs(r.t() - st.tEnd()) < 0.45 * (st.tEnd() - st.tStart()) + 0.25)) {
                lost.append(String.format(Locale.ROOT, " %.2f", st.tEnd()));
            }
        }
        if (lost.length() > 0) {
            System.out.println(
                    "MEASURE " + name + " seed " + seed + " K-walk true steps (end s) with no step nearby:" + lost
                            + "; E2 at " + e2 + ", walk starts "
                            + kw.steps.stream()
                                    .filter(st -> st.tStart() >= e2)
                                    .findFirst()
                                    .get()
                                    .tStart()
                            + ", ends " + kw.steps.get(kw.steps.size() - 1).tEnd());
        }
        StringBuilder ev = new StringBuilder();
        for (int q = 0; q < kt.sessions().get(0).lines().size(); q++) {
            byte[] l = kt.sessions().get(0).lines().get(q);
            if (l[0] == 'E') {
                ev.append(" E")
                        .append(l[4])
                        .append(kt.net().truth.get(0)[q].relayCopies.isEmpty() ? " lost" : " received");
            }
        }
        System.out.println("MEASURE " + name + " seed " + seed + " K-walk event lines:" + ev);
        if (trueK) {
            kr[0] = u.k();
        }
        Trials.Trial t = Trials.track(u, 3, Network.Config.field(), seed + 1, env, circle(u, seed + 1, circleR));
        Path d = t.write(dir.resolve(name));
        Path out = d.resolve("out");
        Operator.process(d.resolve("relay.uart"), out, kr[0], kr[1]).ok();
        List<Operator.Row> rows = Operator.csv(out.resolve(String.format("%04x-%d.csv", Trials.NAVMOTE, 7)));
        FieldWalk w = t.sessions().get(0).walk();
        System.out.println(String.format(
                Locale.ROOT,
                "MEASURE %-22s seed %d K %.4f%s rot %+.2f (K walk: %d of %d steps after E2) %s; %s",
                name,
                seed,
                kr[0],
                trueK ? " (true)" : "",
                kr[1],
                kSteps,
                kTrue,
                Operator.score(w, rows),
                headingDetail(w, rows)));
    }

    /** Operator variants for the heading: the K walk's compass calibration reused, and the ellipse method. */
    @Measurement
    void calibrationTransfer() throws Exception {
        Subject u = Subject.waistNormal();
        for (long seed : new long[] {11, 21, 31}) {
            Trials.Trial kt = Trials.kTrial(u, Network.Config.field(), seed);
            Path kd = kt.write(dir.resolve("ct-k" + seed));
            Path cal = kd.resolve("cal.json");
            Operator.netconsole("calibrate-compass", kd.resolve("relay.uart").toString(), "-o", cal.toString())
                    .ok();
            Trials.Trial t = Trials.track(u, 3, Network.Config.field(), seed + 1);
            Path d = t.write(dir.resolve("ct" + seed));
            FieldWalk w = t.sessions().get(0).walk();
            StringBuilder sb = new StringBuilder();
            for (String[] variant :
                    new String[][] {{"auto", "percentile"}, {cal.toString(), "percentile"}, {"auto", "ellipse"}}) {
                Operator.Run kr = Operator.netconsole(
                                "calibrate-k",
                                kd.resolve("relay.uart").toString(),
                                "--distance",
                                "75",
                                "--direction",
                                Operator.fmt(Trials.K_WALK_DIRECTION_DEG),
                                "--declination",
                                Operator.fmt(Trials.DECLINATION_DEG),
                                "--calibration",
                                variant[0])
                        .ok();
                String[] l = kr.out().trim().split("\\s+");
                Path out = d.resolve("out" + sb.length());
                Operator.netconsole(
                                "process",
                                d.resolve("relay.uart").toString(),
                                "--out",
                                out.toString(),
                                "--k",
                                l[0],
                                "--rotation",
                                l[1],
                                "--declination",
                                Operator.fmt(Trials.DECLINATION_DEG),
                                "--calibration",
                                variant[0],
                                "--calibration-method",
                                variant[1])
                        .ok();
                List<Operator.Row> rows = Operator.csv(out.resolve(String.format("%04x-%d.csv", Trials.NAVMOTE, 7)));
                Operator.Figures f = Operator.score(w, rows);
                sb.append(String.format(
                        Locale.ROOT,
                        " [%s %s: rot %s, heading %.2f, RMS %.2f%%; %s]",
                        variant[0].equals("auto") ? "auto" : "K-walk file",
                        variant[1],
                        l[1],
                        f.headingMedianDeg(),
                        f.rmsPct(),
                        headingDetail(w, rows)));
            }
            System.out.println("MEASURE calibration transfer seed " + seed + ":" + sb);
        }
    }

    @Measurement
    void headingResidual() throws Exception {
        FieldWalk.Environment env = FieldWalk.Environment.field(Trials.DECLINATION_DEG);
        FieldWalk.Environment clean = new FieldWalk.Environment(
                50.0,
                66.0,
                Trials.DECLINATION_DEG,
                env.hardIronUt(),
                env.withSoftIronXY(0).softIron(),
                4.0,
                new double[3],
                0.06);
        FieldWalk.Environment noIron = new FieldWalk.Environment(
                50.0,
                66.0,
                Trials.DECLINATION_DEG,
                new double[3],
                new double[][] {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                4.0,
                new double[3],
                0.06);
        Subject u = Subject.waistNormal();
        Subject calm = u.withYawOsc(0).withSway(0);
        track("r20 calm, no xy/bias", calm, clean, 11, false, 20.0);
        track("r20 calm, no tilt osc", calm.withoutTiltOsc(), clean, 11, false, 20.0);
        track("r20 calm, level mount", calm.withoutTiltOsc().withMountTilt(0, 0), clean, 11, false, 20.0);
        track("r20 calm, no iron", calm.withoutTiltOsc().withMountTilt(0, 0), noIron, 11, false, 20.0);
        track("r20 no iron only", u, noIron, 11, false, 20.0);
        track("r2 calm, no iron", calm.withoutTiltOsc().withMountTilt(0, 0), noIron, 11, false, 2.0);
    }

    @Measurement
    void kWalkLosses() throws Exception {
        Subject u = Subject.waistNormal();
        for (long seed : new long[] {11, 41}) {
            Trials.Trial ft = Trials.kTrial(u, Network.Config.field(), seed);
            Path d = ft.write(dir.resolve("kf" + seed));
            Operator.Run r = Operator.netconsole(
                            "calibrate-k", d.resolve("relay.uart").toString(), "--distance", "75")
                    .ok();
            Trials.Trial ct = Trials.kTrial(u, Network.Config.lossless(), seed);
            Path c = ct.write(dir.resolve("kc" + seed));
            Operator.Run rc = Operator.netconsole(
                            "calibrate-k", c.resolve("relay.uart").toString(), "--distance", "75")
                    .ok();
            StringBuilder kinds = new StringBuilder();
            for (long q : ft.sets(0).missing) {
                byte[] l = ft.sessions().get(0).lines().get((int) q);
                int tick = (l[1] & 0xFF) | (l[2] & 0xFF) << 8 | (l[3] & 0xFF) << 16;
                short az = (short) ((l[8] & 0xFF) | (l[9] & 0xFF) << 8);
                kinds.append(String.format(Locale.ROOT, " %d:%c@%.2fs/%d", q, (char) l[0], tick / 30.0, az));
            }
            Operator.netconsole(
                            "process",
                            d.resolve("relay.uart").toString(),
                            "--out",
                            d.resolve("o").toString())
                    .ok();
            Operator.netconsole(
                            "process",
                            c.resolve("relay.uart").toString(),
                            "--out",
                            c.resolve("o").toString())
                    .ok();
            List<Operator.Row> fr =
                    Operator.csv(d.resolve("o").resolve(String.format("%04x-%d.csv", Trials.NAVMOTE, 3)));
            List<Operator.Row> cr =
                    Operator.csv(c.resolve("o").resolve(String.format("%04x-%d.csv", Trials.NAVMOTE, 3)));
            StringBuilder ft2 = new StringBuilder();
            fr.stream()
                    .filter(Operator.Row::interpolated)
                    .forEach(x -> ft2.append(String.format(Locale.ROOT, " %.2f", x.t())));
            System.out.println("MEASURE kwalk seed " + seed + ": field "
                    + r.err().trim() + " | lossless " + rc.err().trim()
                    + " | process steps field " + fr.size() + " lossless " + cr.size() + " interpolated at" + ft2
                    + " | lost lines" + kinds);
        }
    }

    /**
     * Issue 12 section 2: K of the 75 m walk with 5 % loss and a 40-line EEPROM gap (on both NetMotes the
     * walk dumps to, so no copy survives) against K of the same walk without loss, over seeds and gap
     * positions drawn over the whole session (circle, stands, walk). Prints one MEASURE row per trial and
     * the summary.
     */
    @Measurement
    void kWalkHarshSeeds() throws Exception {
        Subject u = Subject.waistNormal();
        int seeds = Integer.getInteger("independent.kseeds", 20);
        java.util.Random pick = new java.util.Random(12);
        int within = 0;
        double worst = 0;
        for (long seed = 101; seed < 101 + seeds; seed++) {
            Trials.Trial ct = Trials.kTrial(u, Network.Config.lossless(), seed);
            String keepC = System.getProperty("independent.dump");
            double kc = Operator.calibrateK(
                    ct.write((keepC == null ? dir : Path.of(keepC)).resolve("kc" + seed))
                            .resolve("relay.uart"),
                    75.0,
                    Trials.K_WALK_DIRECTION_DEG,
                    Trials.DECLINATION_DEG)[0];
            int lines = ct.sessions().get(0).lines().size();
            int at = 10 + pick.nextInt(lines - 60);
            List<int[]> gap = List.of(new int[] {101, at, 40}, new int[] {102, at, 40});
            Trials.Trial ht = Trials.kTrial(u, Network.Config.harsh(gap), seed);
            String keep = System.getProperty("independent.dump");
            Path hd = ht.write((keep == null ? dir : Path.of(keep)).resolve("kh" + seed));
            Operator.Run r = Operator.netconsole(
                            "calibrate-k", hd.resolve("relay.uart").toString(), "--distance", "75")
                    .ok();
            double kh = Double.parseDouble(r.out().trim().split("\\s+")[0]);
            byte[] first = ct.sessions().get(0).lines().get(at);
            byte[] last = ct.sessions().get(0).lines().get(at + 39);
            FieldWalk w = ct.sessions().get(0).walk();
            double err = 100 * (kh / kc - 1);
            worst = Math.max(worst, Math.abs(err));
            within += Math.abs(err) <= 1 ? 1 : 0;
            if (Boolean.getBoolean("independent.kdetail")) {
                Operator.netconsole(
                                "process",
                                hd.resolve("relay.uart").toString(),
                                "--out",
                                hd.resolve("o").toString())
                        .ok();
                List<Operator.Row> rows =
                        Operator.csv(hd.resolve("o").resolve(String.format("%04x-%d.csv", Trials.NAVMOTE, 3)));
                String bins = stepDiff(w, rows);
                StringBuilder holes = new StringBuilder();
                long prev = -2;
                for (long q : ht.sets(0).missing) {
                    if (q != prev + 1) {
                        holes.append(String.format(
                                Locale.ROOT,
                                " %.1f",
                                tick(ct.sessions().get(0).lines().get((int) q)) / 30.0));
                    }
                    prev = q;
                }
                System.out.println("MEASURE kharsh seed " + seed + " step diff:" + bins + " | holes start at" + holes);
            }
            System.out.println(String.format(
                    Locale.ROOT,
                    "MEASURE kharsh seed %d: lossless %.4f, harsh %.4f (%+.2f%%), "
                            + "%.1f%% lost, gap %.1f-%.1f s (E1 %.1f, E2 %.1f, walk %.1f-%.1f) | %s",
                    seed,
                    kc,
                    kh,
                    err,
                    100.0 * ht.sets(0).missing.size() / lines,
                    tick(first) / 30.0,
                    tick(last) / 30.0,
                    w.events.get(0)[0],
                    w.events.get(1)[0],
                    Trials.timeAt(w, 2 * Math.PI * Trials.CIRCLE_R),
                    w.duration(),
                    r.err().trim()));
        }
        System.out.println(String.format(
                Locale.ROOT,
                "MEASURE kharsh: %d of %d within 1%% of the lossless K, worst %.2f%%",
                within,
                seeds,
                worst));
    }

    /**
     * Slots matched to true steps by time (a slot is its minimum's time: a quarter of the next cycle plus the
     * 8-sample mean's 3.5-sample delay after the step's end); lists true steps with no slot ("-t") and
     * surplus slots ("+t", i = inferred).
     */
    static String stepDiff(FieldWalk w, List<Operator.Row> rows) {
        int n = w.steps.size();
        double[] at = new double[n];
        for (int i = 0; i < n; i++) {
            FieldWalk.Step st = w.steps.get(i);
            double next =
                    i + 1 < n ? w.steps.get(i + 1).tEnd() - w.steps.get(i + 1).tStart() : st.tEnd() - st.tStart();
            at[i] = st.tEnd() + 0.25 * next + 3.5 / FieldWalk.FS;
        }
        int[] hits = new int[n];
        StringBuilder sb = new StringBuilder();
        for (Operator.Row r : rows) {
            int best = -1;
            for (int i = 0; i < n; i++) {
                if (best < 0 || Math.abs(at[i] - r.t()) < Math.abs(at[best] - r.t())) {
                    best = i;
                }
            }
            if (best >= 0 && Math.abs(at[best] - r.t()) < 0.6 && hits[best] == 0) {
                hits[best]++;
            } else {
                sb.append(String.format(Locale.ROOT, " +%.2f%s", r.t(), r.interpolated() ? "i" : ""));
            }
        }
        for (int i = 0; i < n; i++) {
            if (hits[i] == 0) {
                sb.append(String.format(Locale.ROOT, " -%.2f", at[i]));
            }
        }
        return sb.toString();
    }

    /**
     * Issue 12's target "3 laps, 5 % loss + 40-line gap, K from a lossy 75 m walk, 5 seeds": track seeds 22..102 by
     * 20 (harsh, gap on NetMote 410), K walk seed one less with harsh loss and a 40-line gap on both its NetMotes at
     * a drawn position over the whole session. Prints MEASURE rows.
     */
    @Measurement
    void trackHarshKHarshSeeds() throws Exception {
        Subject u = Subject.waistNormal();
        java.util.Random pick = new java.util.Random(22);
        StringBuilder sum = new StringBuilder();
        for (long seed = 22; seed <= 102; seed += 20) {
            int lines = Trials.kTrial(u, Network.Config.lossless(), seed - 1)
                    .sessions()
                    .get(0)
                    .lines()
                    .size();
            int at = 10 + pick.nextInt(lines - 60);
            Network.Config kCfg = Network.Config.harsh(List.of(new int[] {101, at, 40}, new int[] {102, at, 40}));
            Trials.Trial t = Trials.track(u, 3, Network.Config.harsh(List.of(new int[] {410, 2200, 40})), seed);
            double[] kr = new double[2];
            Operator.Figures f = IndependentDrTest.operatorTrack(u, seed - 1, t, dir.resolve("s" + seed), kr, kCfg);
            String row = String.format(
                    Locale.ROOT,
                    "| %d | %d | %.4f | %.2f | %+.2f | %.2f | %.2f | %.2f | %d / %d |",
                    seed,
                    at,
                    kr[0],
                    kr[1],
                    f.distanceErrPct(),
                    f.rmsPct(),
                    f.headingMedianDeg(),
                    f.endErrPct(),
                    f.steps(),
                    f.trueSteps());
            System.out.println("MEASURE trackharsh-kharsh " + row);
            sum.append('\n').append(row);
        }
        System.out.println(
                "MEASURE trackharsh-kharsh table (seed, K-walk gap line, K, rot, dist %, RMS %, heading, end %, "
                        + "steps):" + sum);
    }

    private static int tick(byte[] l) {
        return (l[1] & 0xFF) | (l[2] & 0xFF) << 8 | (l[3] & 0xFF) << 16;
    }

    @Measurement
    void circleAndLowerBack() throws Exception {
        FieldWalk.Environment env = FieldWalk.Environment.field(Trials.DECLINATION_DEG);
        Subject u = Subject.waistNormal();
        track("circle r 6 m", u, env, 21, false, 6.0);
        track("r 6 m, none of three", u.withYawOsc(0).withSway(0), env.withSoftIronXY(0), 11, false, 6.0);
        track("r 6 m, no sway", u.withSway(0), env, 11, false, 6.0);
        track("r 20 m", u, env, 11, false, 20.0);
        track("r 20 m", u, env, 41, false, 20.0);
        for (double turnPace : new double[] {0.5, 0.8, 1.0}) {
            List<Trials.Session> sessions = new ArrayList<>();
            int n = 1;
            for (Subject s : Subject.lowerBackSet()) {
                for (double pace : new double[] {0.9, 1.1}) {
                    sessions.add(
                            Trials.session(Trials.NAVMOTE, n, Trials.lowerBackWalk(s, pace, turnPace, 100 + n), false));
                    n++;
                }
            }
            Trials.Trial t = Trials.oneAfterAnother("lowerback", sessions, Network.Config.lossless(), 5);
            Path d = t.write(dir.resolve("lb" + turnPace));
            Path out = d.resolve("out");
            Operator.netconsole("process", d.resolve("relay.uart").toString(), "--out", out.toString())
                    .ok();
            StringBuilder sb = new StringBuilder();
            int within = 0;
            for (Trials.Session s : sessions) {
                List<Operator.Row> rows =
                        Operator.csv(out.resolve(String.format("%04x-%d.csv", s.navmote(), s.session())));
                int est = rows.size();
                if (turnPace == 1.0) {
                    StringBuilder lost = new StringBuilder();
                    for (FieldWalk.Step st : s.walk().steps) {
                        double half = 0.5 * (st.tEnd() - st.tStart());
                        if (rows.stream().noneMatch(r -> r.t() > st.tStart() - 0.1 && r.t() <= st.tEnd() + half)) {
                            lost.append(String.format(
                                    Locale.ROOT, " %.2f-%.2f@%.1fm", st.tStart(), st.tEnd(), st.sStart()));
                        }
                    }
                    StringBuilder got = new StringBuilder();
                    rows.forEach(r -> got.append(String.format(Locale.ROOT, " %.2f", r.t())));
                    System.out.println("MEASURE lowerback " + s.walk().subject.name() + " s" + s.session()
                            + " true steps "
                            + s.walk().steps.size() + " ["
                            + s.walk().steps.get(0).tStart() + " .. "
                            + s.walk().steps.get(s.walk().steps.size() - 1).tEnd() + "] without a detected step:" + lost
                            + " | detected:" + got);
                }
                int tr = s.walk().steps.size();
                within += Math.abs(est - tr) <= 0.05 * tr ? 1 : 0;
                sb.append(' ')
                        .append(s.walk().subject.name())
                        .append(':')
                        .append(est)
                        .append('/')
                        .append(tr);
            }
            System.out.println("MEASURE lowerback turn pace " + turnPace + ": " + within + "/10 within 5%:" + sb);
        }
    }

    /**
     * The heading rotation calibrate-k reads from the 75 m walk of seeds 11..121 (field losses and
     * lossless), all with one compass calibration (track seed 12's, refined over its laps, as
     * {@code calibrate-compass --refine} writes it), against the mounting: the spread over seeds is the
     * rotation's own error, the common offset the calibration's residual at the walk's heading.
     */
    @Measurement
    void rotationOverSeeds() throws Exception {
        Subject u = Subject.waistNormal();
        for (FieldWalk.Environment env : List.of(
                FieldWalk.Environment.field(Trials.DECLINATION_DEG),
                FieldWalk.Environment.field(Trials.DECLINATION_DEG).withSoftIronXY(0))) {
            String name = env.softIron()[0][1] == 0 ? "no soft-iron xy" : "field iron";
            Trials.Trial t = Trials.track(u, 3, Network.Config.field(), 12, env);
            Path d = t.write(dir.resolve("rot-track-" + name.length()));
            Path compass = d.resolve("compass.json");
            Operator.netconsole(
                            "calibrate-compass",
                            d.resolve("relay.uart").toString(),
                            "--refine",
                            "-o",
                            compass.toString())
                    .ok();
            for (boolean lossy : new boolean[] {true, false}) {
                StringBuilder sb = new StringBuilder();
                double sum = 0;
                double sum2 = 0;
                double max = 0;
                int n = 0;
                for (long seed = 11; seed <= 121; seed += 10) {
                    Trials.Trial kt = Trials.kTrial(
                            u,
                            lossy ? Network.Config.field() : Network.Config.lossless(),
                            seed,
                            env,
                            Trials.Circle.drawn(u, seed));
                    Path kd = kt.write(dir.resolve("rot-k-" + name.length() + lossy + seed));
                    double[] kr = Operator.calibrateK(
                            kd.resolve("relay.uart"),
                            75.0,
                            Trials.K_WALK_DIRECTION_DEG,
                            Trials.DECLINATION_DEG,
                            compass);
                    double err = kr[1] + u.mountYawDeg();
                    sb.append(String.format(Locale.ROOT, " %+.2f", err));
                    sum += err;
                    sum2 += err * err;
                    max = Math.max(max, Math.abs(err));
                    n++;
                }
                System.out.println(String.format(
                        Locale.ROOT,
                        "MEASURE rotation error (vs mounting %.1f) %s, %s, seeds "
                                + "11..121:%s; mean %+.2f RMS %.2f max %.2f",
                        -u.mountYawDeg(),
                        name,
                        lossy ? "field losses" : "lossless",
                        sb,
                        sum / n,
                        Math.sqrt(sum2 / n),
                        max));
            }
        }
    }

    @Measurement
    void sensitivity() throws Exception {
        FieldWalk.Environment env = FieldWalk.Environment.field(Trials.DECLINATION_DEG);
        Subject u = Subject.waistNormal();
        for (long seed : new long[] {11, 21, 31, 41, 51}) {
            track("baseline", u, env, seed, false);
        }
        track("circle r 6 m", u, env, 11, false, 6.0);
        track("circle r 6 m", u, env, 21, false, 6.0);
        track("baseline true K", u, env, 11, true);
        track("no yaw oscillation", u.withYawOsc(0), env, 11, false);
        track("no walking sway", u.withSway(0), env, 11, false);
        track("no soft-iron xy", u, env.withSoftIronXY(0), 11, false);
        track("none of the three", u.withYawOsc(0).withSway(0), env.withSoftIronXY(0), 11, false);
    }

    /**
     * Lower-back trials over several seed sets (10 trials each, as {@code IndependentDrTest.lowerBackStepCounts}
     * with seed base 100), lossless and with field losses, plus standing and stops walks: prints per-set
     * counts within 5 %, and the extra steps inside the stands. With {@code -Dindependent.dump=DIR} the
     * captures and a truth file are kept there, to re-run {@code process} on them without the generator.
     */
    @Measurement
    void lowerBackSeeds() throws Exception {
        String keep = System.getProperty("independent.dump");
        Path root = keep == null ? dir : Path.of(keep);
        StringBuilder truth = new StringBuilder();
        int allWithin = 0;
        int all = 0;
        for (boolean field : new boolean[] {false, true}) {
            for (int base : new int[] {100, 200, 300, 400, 500, 600}) {
                List<Trials.Session> sessions = new ArrayList<>();
                int n = 1;
                for (Subject u : Subject.lowerBackSet()) {
                    for (double pace : new double[] {0.9, 1.1}) {
                        sessions.add(Trials.session(Trials.NAVMOTE, n, Trials.lowerBackWalk(u, pace, base + n), false));
                        n++;
                    }
                }
                String name = "lb" + base + (field ? "f" : "");
                Trials.Trial t = Trials.oneAfterAnother(
                        name, sessions, field ? Network.Config.field() : Network.Config.lossless(), base / 100 + 4);
                Path d = t.write(root.resolve(name));
                Path out = d.resolve("out");
                Operator.netconsole("process", d.resolve("relay.uart").toString(), "--out", out.toString())
                        .ok();
                StringBuilder sb = new StringBuilder();
                int within = 0;
                for (Trials.Session s : sessions) {
                    String label = String.format("%04x-%d", s.navmote(), s.session());
                    int est = Operator.csv(out.resolve(label + ".csv")).size();
                    int tr = s.walk().steps.size();
                    within += Math.abs(est - tr) <= 0.05 * tr ? 1 : 0;
                    sb.append(' ')
                            .append(s.walk().subject.name())
                            .append(':')
                            .append(est)
                            .append('/')
                            .append(tr);
                    truth.append(name).append(' ').append(label).append(' ').append(tr);
                    s.walk().steps.forEach(st -> truth.append(String.format(Locale.ROOT, " %.2f", st.tEnd())));
                    truth.append('\n');
                }
                allWithin += within;
                all += sessions.size();
                System.out.println("MEASURE lowerback " + name + ": " + within + "/10 within 5%:" + sb);
            }
        }
        System.out.println("MEASURE lowerback all sets: " + allWithin + "/" + all + " within 5%");
        List<Trials.Session> stands = new ArrayList<>();
        int n = 40;
        for (Subject u : List.of(Subject.lowerBackSlow(), Subject.lowerBackShuffle(), Subject.waistNormal())) {
            stands.add(Trials.session(Trials.NAVMOTE, n++, Trials.standing(u, n), false));
            stands.add(Trials.session(Trials.NAVMOTE, n++, Trials.stopsWalk(u, n), false));
        }
        Trials.Trial t = Trials.oneAfterAnother("stands", stands, Network.Config.lossless(), 9);
        Path d = t.write(root.resolve("stands"));
        Path out = d.resolve("out");
        Operator.netconsole("process", d.resolve("relay.uart").toString(), "--out", out.toString())
                .ok();
        StringBuilder sb = new StringBuilder();
        for (Trials.Session s : stands) {
            String label = String.format("%04x-%d", s.navmote(), s.session());
            List<Operator.Row> rows = Operator.csv(out.resolve(label + ".csv"));
            int inStands = 0;
            for (double[] st : s.walk().stands) {
                inStands += (int) rows.stream()
                        .filter(r -> r.t() > st[0] + 1.0 && r.t() < st[1] - 0.5)
                        .count();
            }
            sb.append(String.format(
                    Locale.ROOT,
                    " %s %s: %d/%d steps, %d inside stands;",
                    label,
                    s.walk().subject.name(),
                    rows.size(),
                    s.walk().steps.size(),
                    inStands));
            truth.append("stands ")
                    .append(label)
                    .append(' ')
                    .append(s.walk().steps.size());
            s.walk().steps.forEach(st -> truth.append(String.format(Locale.ROOT, " %.2f", st.tEnd())));
            truth.append('\n');
        }
        System.out.println("MEASURE stands:" + sb);
        if (keep != null) {
            java.nio.file.Files.writeString(root.resolve("truth.txt"), truth);
        }
    }

    /**
     * The reconstruction's error split (rows against the walk's truth, both from the true start): the best
     * similarity about the start (what K and rotation can fix, fitted to the truth itself), the RMS left
     * after it, and the gap from start to end. Returns {K factor - 1 in %, rotation in deg (compass sense),
     * RMS after it in m, misclosure in m}.
     */
    static double[] errorSplit(FieldWalk w, List<Operator.Row> rows) {
        double sx = 0, sy = 0, zz = 0;
        for (Operator.Row r : rows) {
            double ze = r.east() - Trials.START_E, zn = r.north() - Trials.START_N;
            double[] p = w.positionAt(r.t());
            double we = p[0] - Trials.START_E, wn = p[1] - Trials.START_N;
            // sum conj(z) w with z = e + i n
            sx += ze * we + zn * wn;
            sy += ze * wn - zn * we;
            zz += ze * ze + zn * zn;
        }
        double ar = sx / zz, ai = sy / zz;
        double ss = 0;
        for (Operator.Row r : rows) {
            double ze = r.east() - Trials.START_E, zn = r.north() - Trials.START_N;
            double[] p = w.positionAt(r.t());
            ss += Math.pow(Trials.START_E + ar * ze - ai * zn - p[0], 2)
                    + Math.pow(Trials.START_N + ai * ze + ar * zn - p[1], 2);
        }
        Operator.Row end = rows.get(rows.size() - 1);
        double[] trueEnd = w.positionAt(end.t());
        double mis = Math.hypot(end.east() - trueEnd[0], end.north() - trueEnd[1]);
        return new double[] {
            100 * (Math.hypot(ar, ai) - 1), -Math.toDegrees(Math.atan2(ai, ar)), Math.sqrt(ss / rows.size()), mis
        };
    }

    /** Bearing (deg, compass sense: reconstruction minus truth) and range (%) error of the position at time t, from the start. */
    static double[] bearingAt(FieldWalk w, List<Operator.Row> rows, double t) {
        Operator.Row at = rows.get(0);
        for (Operator.Row r : rows) {
            if (Math.abs(r.t() - t) < Math.abs(at.t() - t)) {
                at = r;
            }
        }
        double[] p = w.positionAt(at.t());
        double be = Math.toDegrees(Math.atan2(at.east() - Trials.START_E, at.north() - Trials.START_N));
        double bt = Math.toDegrees(Math.atan2(p[0] - Trials.START_E, p[1] - Trials.START_N));
        double re = Math.hypot(at.east() - Trials.START_E, at.north() - Trials.START_N);
        double rt = Math.hypot(p[0] - Trials.START_E, p[1] - Trials.START_N);
        return new double[] {Operator.wrap(be - bt), 100 * (re / rt - 1)};
    }

    /**
     * Issue 7 over seeds (docs/INDEPENDENT.md, "Map matching"): per track seed (K walk seed one less),
     * the 3-control-point fit on 1 lap for both placements, with the unspoilt reconstruction's figures
     * that explain the fit's departures from the operator's knobs, and --close-loop on 3 laps, for the
     * operator procedure (compass refined over the laps) and the paper's (calibration walk alone).
     * Prints MEASURE rows (markdown).
     */
    @Measurement
    void matching() throws Exception {
        Subject u = Subject.waistNormal();
        StringBuilder fits = new StringBuilder();
        StringBuilder diag = new StringBuilder();
        StringBuilder laps = new StringBuilder();
        for (long seed = 12; seed <= 102; seed += 10) {
            Trials.Trial t = Trials.track(u, 1, Network.Config.field(), seed);
            Path d = t.write(dir.resolve("m1-" + seed));
            double[] kr = IndependentMatchingTest.operatorKnobs(u, seed - 1, d, dir);
            Trials.Session s = t.sessions().get(0);
            FieldWalk w = s.walk();
            Path plain = d.resolve("plain");
            Operator.process(d.resolve("relay.uart"), plain, kr[0], kr[1]).ok();
            List<Operator.Row> rows = Operator.csv(plain.resolve(IndependentDrTest.label(s) + ".csv"));
            Operator.Figures f = Operator.score(w, rows);
            double[] split = errorSplit(w, rows);
            double[] half = bearingAt(
                    w, rows, IndependentMatchingTest.Placement.SESSION_START.times(w)[1]);
            double[] third =
                    bearingAt(w, rows, IndependentMatchingTest.Placement.THIRDS.times(w)[0]);
            diag.append(String.format(
                    Locale.ROOT,
                    "MEASURE matching-diag | %d | %+.2f%% | %d/%d | %.2f | %+.2f / %+.2f%% | "
                            + "%+.2f / %+.2f%% | %+.2f%% / %+.2f | %.2f |%n",
                    seed,
                    f.distanceErrPct(),
                    f.steps(),
                    f.trueSteps(),
                    split[3],
                    half[0],
                    half[1],
                    third[0],
                    third[1],
                    split[0],
                    split[1],
                    split[2]));
            for (IndependentMatchingTest.Placement pl : IndependentMatchingTest.Placement.values()) {
                IndependentMatchingTest.Fit fit = IndependentMatchingTest.fit(u, t, d, kr, pl);
                fits.append(String.format(
                        Locale.ROOT,
                        "MEASURE matching | %d | %s | %.4f | %+.2f | %.2f | %+.2f | %+.2f | "
                                + "%+.2f | %+.2f | %.2f |%n",
                        seed,
                        pl == IndependentMatchingTest.Placement.SESSION_START ? "start mark" : "thirds",
                        kr[0],
                        kr[1],
                        fit.startErrM(),
                        fit.kErrPct(),
                        100 * (fit.k() / u.k() - 1),
                        fit.rotErrDeg(),
                        fit.rotErrMountDeg(),
                        fit.residualRmsM()));
            }
            Trials.Trial t3 = Trials.track(u, 3, Network.Config.field(), seed);
            Path d3 = t3.write(dir.resolve("m3-" + seed));
            FieldWalk w3 = t3.sessions().get(0).walk();
            String label = IndependentDrTest.label(t3.sessions().get(0)) + ".csv";
            for (boolean refine : new boolean[] {true, false}) {
                double[] kr3 = IndependentMatchingTest.operatorKnobs(u, seed - 1, d3, dir, refine);
                double[] c = IndependentMatchingTest.closure(t3, d3, kr3, refine);
                String sfx = refine ? "" : "-walk";
                List<Operator.Row> p3 = Operator.csv(d3.resolve("plain" + sfx).resolve(label));
                List<Operator.Row> c3 = Operator.csv(d3.resolve("closed" + sfx).resolve(label));
                double[] sp = errorSplit(w3, p3);
                double[] sc = errorSplit(w3, c3);
                // distance error per lap (the laps are walked at paces 1.0, 1.15, 0.85)
                double circle = 2 * Math.PI * Trials.CIRCLE_R;
                double lap = 2 * 84.39 + 2 * Math.PI * 36.8;
                StringBuilder perLap = new StringBuilder();
                for (int i = 0; i < 3; i++) {
                    double ta = Trials.timeAt(w3, circle + i * lap), tb = Trials.timeAt(w3, circle + (i + 1) * lap);
                    double sum = p3.stream()
                            .filter(r -> r.t() > ta && r.t() <= tb)
                            .mapToDouble(Operator.Row::length)
                            .sum();
                    perLap.append(String.format(
                            Locale.ROOT,
                            "%s%+.2f%%",
                            i == 0 ? "" : " / ",
                            100 * (sum / (w3.sAtTime(tb) - w3.sAtTime(ta)) - 1)));
                }
                laps.append(String.format(
                        Locale.ROOT,
                        "MEASURE closure | %d | %s | %.4f | %+.2f | %.2f | %.2f | %.2f | %.2f "
                                + "| %+.2f%% | %s | %+.2f%% / %+.2f / %.2f | %.2f |%n",
                        seed,
                        refine ? "refined (default)" : "walk alone",
                        kr3[0],
                        kr3[1],
                        c[2],
                        c[0],
                        c[1],
                        c[1] / c[0],
                        Operator.score(w3, p3).distanceErrPct(),
                        perLap,
                        sp[0],
                        sp[1],
                        sp[2],
                        sc[2]));
            }
        }
        System.out.println("MEASURE matching | track seed | control points | operator K | operator rot | start err m "
                + "| K err vs operator % | K err vs true % | rot err vs operator deg | rot err vs mounting deg "
                + "| residual RMS m |");
        System.out.print(fits);
        System.out.println(
                "MEASURE matching-diag | track seed | distance err | steps | misclosure m | half-way bearing / "
                        + "range err | 1/3 bearing / range err | best similarity K / rot | RMS after it m |");
        System.out.print(diag);
        System.out.println(
                "MEASURE closure | track seed | compass | operator K | operator rot | misclosure m | path RMS m "
                        + "| closed m | ratio | distance err | per lap | best similarity K / rot / RMS after it m | closed, after it m |");
        System.out.print(laps);
    }

    /**
     * Where the start-mark fit's rotation comes from: the 1-lap reconstruction's signed heading error
     * per piece of the lap (first straight, first bend, second straight, second bend), its position error
     * where the calibration circle ends, and the half-way bearing error, for the baseline and with one
     * generator feature off at a time (sensitivity; nothing here is tuned).
     */
    @Measurement
    void matchingHeading() throws Exception {
        FieldWalk.Environment env = FieldWalk.Environment.field(Trials.DECLINATION_DEG);
        Subject u = Subject.waistNormal();
        System.out.println("MEASURE matching-heading | variant | track seed | circle end err m | heading signed mean, "
                + "straight 1 / bend 1 / straight 2 / bend 2 deg | half-way bearing deg | start-mark fit rotation vs "
                + "operator / mounting deg |");
        for (long seed : new long[] {12, 22, 42, 82}) {
            matchingHeading("baseline", u, env, seed);
        }
        for (long seed : new long[] {22, 42}) {
            matchingHeading("no soft-iron xy", u, env.withSoftIronXY(0), seed);
            matchingHeading("no pelvis yaw osc", u.withYawOsc(0), env, seed);
            matchingHeading("no walking sway", u.withSway(0), env, seed);
            matchingHeading("no tilt osc", u.withoutTiltOsc(), env, seed);
            matchingHeading(
                    "none of the four", u.withYawOsc(0).withSway(0).withoutTiltOsc(), env.withSoftIronXY(0), seed);
        }
    }

    void matchingHeading(String name, Subject u, FieldWalk.Environment env, long seed) throws Exception {
        Trials.Trial t = Trials.track(u, 1, Network.Config.field(), seed, env);
        Path d = t.write(dir.resolve("mh-" + name.replace(' ', '_') + seed));
        Trials.Trial kt = Trials.kTrial(u, Network.Config.field(), seed - 1, env, Trials.Circle.drawn(u, seed - 1));
        Path kd = kt.write(dir.resolve("mhk-" + name.replace(' ', '_') + seed));
        Path compass = d.resolve("compass.json");
        Operator.netconsole(
                        "calibrate-compass", d.resolve("relay.uart").toString(), "--refine", "-o", compass.toString())
                .ok();
        double[] kr = Operator.calibrateK(
                kd.resolve("relay.uart"), 75.0, Trials.K_WALK_DIRECTION_DEG, Trials.DECLINATION_DEG, compass);
        FieldWalk w = t.sessions().get(0).walk();
        Path plain = d.resolve("plain");
        Operator.process(d.resolve("relay.uart"), plain, kr[0], kr[1]).ok();
        List<Operator.Row> rows =
                Operator.csv(plain.resolve(IndependentDrTest.label(t.sessions().get(0)) + ".csv"));
        double circle = 2 * Math.PI * Trials.CIRCLE_R;
        double[] bounds = {
            circle,
            circle + 84.39,
            circle + 84.39 + Math.PI * 36.8,
            circle + 2 * 84.39 + Math.PI * 36.8,
            circle + 2 * 84.39 + 2 * Math.PI * 36.8
        };
        double[] sum = new double[4];
        int[] n = new int[4];
        double prevT = 0;
        for (Operator.Row r : rows) {
            double s0 = w.sAtTime(prevT);
            double s1 = w.sAtTime(r.t());
            double mid = (s0 + s1) / 2;
            if (!r.interpolated() && s1 - s0 > 0.2) {
                for (int p = 0; p < 4; p++) {
                    if (mid > bounds[p] && mid <= bounds[p + 1]) {
                        sum[p] += Operator.wrap(r.heading() - w.path.at(mid)[2]);
                        n[p]++;
                    }
                }
            }
            prevT = r.t();
        }
        double e2 = w.events.get(1)[0];
        Operator.Row atE2 = rows.get(0);
        for (Operator.Row r : rows) {
            if (r.t() <= e2 + 0.5) {
                atE2 = r;
            }
        }
        double[] trueE2 = w.positionAt(atE2.t());
        double[] half = bearingAt(
                w, rows, IndependentMatchingTest.Placement.SESSION_START.times(w)[1]);
        IndependentMatchingTest.Fit fit =
                IndependentMatchingTest.fit(u, t, d, kr, IndependentMatchingTest.Placement.SESSION_START);
        System.out.println(String.format(
                Locale.ROOT,
                "MEASURE matching-heading | %s | %d | %.2f | %+.2f / %+.2f / %+.2f / "
                        + "%+.2f | %+.2f | %+.2f / %+.2f |",
                name,
                seed,
                Math.hypot(atE2.east() - trueE2[0], atE2.north() - trueE2[1]),
                sum[0] / n[0],
                sum[1] / n[1],
                sum[2] / n[2],
                sum[3] / n[3],
                half[0],
                fit.rotErrDeg(),
                fit.rotErrMountDeg()));
    }

    /**
     * Issue 12's walks that do not go round the compass, 10 seeds each, operator procedure and reference
     * calibration ({@link IndependentWalksTest#run}); seeds from {@code -Dindependent.seeds} (default 1..10).
     */
    @Measurement
    void walks() throws Exception {
        walks(false);
    }

    /** {@link #walks()} with the calibration circle walked once each way (the README's procedure). */
    @Measurement
    void walksBothWays() throws Exception {
        walks(true);
    }

    private void walks(boolean bothWays) throws Exception {
        Subject u = Subject.waistNormal();
        int seeds = Integer.getInteger("independent.seeds", 10);
        for (Trials.Walk kind : Trials.Walk.values()) {
            StringBuilder sb = new StringBuilder();
            double[][] f = new double[6][seeds];
            for (int i = 0; i < seeds; i++) {
                long seed = i + Integer.getInteger("independent.firstSeed", 1);
                Operator.Figures op = IndependentWalksTest.run(kind, u, seed, dir, false, bothWays);
                Operator.Figures ref = IndependentWalksTest.run(kind, u, seed, dir, true, bothWays);
                Trials.Circle c = Trials.Circle.drawn(u, seed);
                sb.append(String.format(
                        Locale.ROOT,
                        "%n  seed %d circle r %.2f v %.2f: %+.2f%% %.2f deg %.2f%% | ref " + "%+.2f%% %.2f deg %.2f%%",
                        seed,
                        c.radiusM(),
                        c.speedMs(),
                        op.distanceErrPct(),
                        op.headingMedianDeg(),
                        op.rmsPct(),
                        ref.distanceErrPct(),
                        ref.headingMedianDeg(),
                        ref.rmsPct()));
                f[0][i] = Math.abs(op.distanceErrPct());
                f[1][i] = op.headingMedianDeg();
                f[2][i] = op.rmsPct();
                f[3][i] = Math.abs(ref.distanceErrPct());
                f[4][i] = ref.headingMedianDeg();
                f[5][i] = ref.rmsPct();
            }
            System.out.println(String.format(
                            Locale.ROOT,
                            "MEASURE walk %s%s (worst / median): |distance| %s %%, heading "
                                    + "%s deg, path RMS %s %% | reference %s %%, %s deg, %s %%",
                            kind,
                            bothWays ? " circle both ways" : "",
                            wm(f[0]),
                            wm(f[1]),
                            wm(f[2]),
                            wm(f[3]),
                            wm(f[4]),
                            wm(f[5]))
                    + sb);
        }
    }

    /**
     * The calibration circle at r 1.0, 1.5, 2, 3 m and 0.8, 1.1, 1.4 m/s, followed by a clean stadium lap whose own
     * ellipse is the truth ({@link org.netconsole.app.accuracy.CircleMetrics}); 3 seeds each (-Dindependent.seeds).
     */
    @Measurement
    void circles() throws Exception {
        Subject u = Subject.waistNormal();
        int seeds = Integer.getInteger("independent.seeds", 3);
        StringBuilder sb = new StringBuilder();
        for (double r : new double[] {1.0, 1.5, 2.0, 3.0}) {
            for (double v : new double[] {0.8, 1.1, 1.4}) {
                double[] m = new double[10];
                for (int seed = 1; seed <= seeds; seed++) {
                    Trials.Trial t = Trials.track(
                            u,
                            1,
                            Network.Config.lossless(),
                            100 + seed,
                            FieldWalk.Environment.field(Trials.DECLINATION_DEG),
                            Trials.Circle.of(r, v));
                    PreparedSession ps = IndependentStrideSpread.prepare(t, dir.resolve("c" + r + v + seed));
                    FieldWalk w = t.sessions().get(0).walk();
                    org.netconsole.app.accuracy.CircleMetrics c = org.netconsole.app.accuracy.CircleMetrics.of(
                            ps, w::positionAt, Trials.DECLINATION_DEG, -u.mountYawDeg());
                    double[] f = {
                        c.ratioBefore(),
                        c.ratioAfter(),
                        c.ratioTrue(),
                        c.centreBeforePct(),
                        c.centreAfterPct(),
                        c.headingPercentile(),
                        c.headingCircle(),
                        c.headingTrue(),
                        c.cyclePercentile(),
                        c.cycleCircle()
                    };
                    for (int i = 0; i < f.length; i++) {
                        m[i] += f[i] / seeds;
                    }
                }
                sb.append(String.format(
                        Locale.ROOT,
                        "%n| %.1f | %.1f | %.3f / %.3f / %.3f | %.1f / %.1f | %.2f / %.2f / " + "%.2f | %.2f / %.2f |",
                        r,
                        v,
                        m[0],
                        m[1],
                        m[2],
                        m[3],
                        m[4],
                        m[5],
                        m[6],
                        m[7],
                        m[8],
                        m[9]));
            }
        }
        System.out.println("MEASURE circles (r, v, axis ratio before / after / lap, centre % of R before / re-fitted, "
                + "heading median percentile / re-fitted / lap, one-cycle amplitude percentile / re-fitted):" + sb);
    }

    static String wm(double[] v) {
        double[] s = v.clone();
        java.util.Arrays.sort(s);
        return String.format(Locale.ROOT, "%.2f / %.2f", s[s.length - 1], s[s.length / 2]);
    }
}
