package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.TreeMap;
import org.netconsole.core.testing.Measurements.Measurement;

/**
 * Where the walks' distance goes (docs/ACCURACY.md "Branch dist12"): each walk after its calibration circle, and
 * the K walk, processed with the subject's true K, its rows given to the truth step whose time span holds them, and
 * the difference of rows against truth summed per position in the bout (first, second, inner, last regular, the
 * closing step) and for rows in no step (inside a stand). A measurement command, asserts nothing:
 * {@code mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=IndependentDistanceSplit [-Dindependent.seeds=10]
 * [-Dindependent.bothWays=true]} (the walks after the calibration circle walked once each way).
 */
class IndependentDistanceSplit {
    final Path dir;

    IndependentDistanceSplit(Path dir) {
        this.dir = dir;
    }

    @Measurement
    void split() throws Exception {
        Subject u = Subject.waistNormal();
        int seeds = Integer.getInteger("independent.seeds", 10);
        boolean bothWays = Boolean.getBoolean("independent.bothWays");
        for (int i = 1; i <= seeds; i++) {
            Trials.Trial k = Trials.kTrial(u, Network.Config.field(), i + 1000);
            print("k-walk", i, k, u);
            for (Trials.Walk kind : Trials.Walk.values()) {
                print(
                        kind.name().toLowerCase(Locale.ROOT),
                        i,
                        Trials.walk(kind, u, Network.Config.field(), i, bothWays),
                        u);
            }
        }
    }

    private void print(String name, long seed, Trials.Trial t, Subject u) throws Exception {
        Path out = t.write(dir.resolve(name + seed)).resolve("out");
        String relay = out.resolveSibling("relay.uart").toString();
        Operator.netconsole("process", relay, "--out", out.toString(), "--k", Operator.fmt(u.k()))
                .ok();
        Trials.Session s = t.sessions().get(0);
        FieldWalk w = s.walk();
        // the K walk: after the calibration circle's closing mark (calibrate-k leaves the circle out); a walk: all of
        // it, as IndependentWalksTest scores it
        double from = name.equals("k-walk") ? w.events.get(1)[0] : Double.NEGATIVE_INFINITY;
        List<Operator.Row> rows = Operator.csv(out.resolve(IndependentDrTest.label(s) + ".csv"));
        List<FieldWalk.Step> steps = new ArrayList<>();
        for (FieldWalk.Step st : w.steps) {
            if (st.tStart() >= from - 1e-9) {
                steps.add(st);
            }
        }
        String[] pos = new String[steps.size()];
        int b0 = 0;
        for (int j = 0; j <= steps.size(); j++) {
            boolean ends = j == steps.size()
                    || (j > b0 && steps.get(j).tStart() > steps.get(j - 1).tEnd() + 1e-9);
            if (!ends) {
                continue;
            }
            for (int q = b0; q < j; q++) {
                pos[q] =
                        q == b0 ? "first" : q == b0 + 1 ? "second" : q == j - 1 ? "last" : q == j - 2 ? "pen" : "inner";
            }
            b0 = j;
        }
        TreeMap<String, double[]> agg = new TreeMap<>(); // {truth steps, rows, truth m, rows m}
        double truth = 0;
        double est = 0;
        for (int q = 0; q < steps.size(); q++) {
            if (Boolean.getBoolean("independent.verbose") && !pos[q].equals("inner")) {
                FieldWalk.Step st = steps.get(q);
                System.out.printf(
                        Locale.ROOT,
                        "  %s step %.2f-%.2f %.2f m%n",
                        pos[q],
                        st.tStart(),
                        st.tEnd(),
                        st.sEnd() - st.sStart());
            }
            double[] a = agg.computeIfAbsent(pos[q], x -> new double[4]);
            a[0]++;
            a[2] += steps.get(q).sEnd() - steps.get(q).sStart();
            truth += steps.get(q).sEnd() - steps.get(q).sStart();
        }
        for (Operator.Row r : rows) {
            if (r.t() < from + 0.3) {
                continue;
            }
            est += r.length();
            String p = "stand";
            for (int q = 0; q < steps.size(); q++) {
                if (r.t() >= steps.get(q).tStart() && r.t() <= steps.get(q).tEnd() + 1e-9) {
                    p = pos[q];
                    break;
                }
            }
            if (Boolean.getBoolean("independent.verbose") && !p.equals("inner")) {
                System.out.printf(
                        Locale.ROOT,
                        "  %s row t %.2f %.2f m%s%n",
                        p,
                        r.t(),
                        r.length(),
                        r.interpolated() ? " interpolated" : "");
            }
            double[] a = agg.computeIfAbsent(p, x -> new double[4]);
            a[1]++;
            a[3] += r.length();
        }
        StringBuilder sb = new StringBuilder(String.format(
                Locale.ROOT,
                "MEASURE split %s seed %d: truth %.2f m, rows %.2f m (%+.2f %%)",
                name,
                seed,
                truth,
                est,
                100 * (est - truth) / truth));
        for (var e : agg.entrySet()) {
            double[] a = e.getValue();
            sb.append(
                    String.format(Locale.ROOT, "; %s %d/%d %+.2f m", e.getKey(), (int) a[1], (int) a[0], a[3] - a[2]));
        }
        System.out.println(sb);
    }
}
