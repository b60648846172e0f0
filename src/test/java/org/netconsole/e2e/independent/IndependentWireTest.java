package org.netconsole.e2e.independent;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledIfSystemProperty;
import org.junit.jupiter.api.io.TempDir;

/**
 * decode conformance (issue 2) and the Listener's compare (issue 5) on the independent generator's
 * captures: every good frame decoded identically, no damaged frame accepted; compare's missing,
 * duplicate and mismatched sets equal to the generator's truth.
 */
class IndependentWireTest {
    @TempDir
    Path dir;

    static List<String> expected(List<Wire.Sent> sent) {
        HexFormat hex = HexFormat.of();
        List<String> e = new ArrayList<>();
        for (Wire.Sent s : sent) {
            e.add(s.offset() + " " + s.dialect() + " " + s.am() + " " + s.dest() + " " + s.src() + " " + s.group() + " "
                    + hex.formatHex(s.payload()));
        }
        return e;
    }

    static List<String> decoded(String jsonl) throws Exception {
        List<String> d = new ArrayList<>();
        for (String l : jsonl.split("\n")) {
            if (l.isBlank()) {
                continue;
            }
            JsonNode n = Operator.JSON.readTree(l);
            d.add(n.get("offset").asLong() + " " + n.get("dialect").asText() + " "
                    + n.get("am").asInt() + " "
                    + n.get("dest").asInt() + " "
                    + (n.get("src").isNull() ? "null" : n.get("src").asText()) + " "
                    + n.get("group").asInt() + " " + n.get("payload").asText());
        }
        return d;
    }

    @Test
    void decodeMatchesEveryGoodFrameAndNothingElse() throws Exception {
        Trials.Trial t = Trials.track(Subject.waistNormal(), 1, Network.Config.field(), 41);
        Path d = t.write(dir.resolve("decode"));
        for (String f : List.of("relay.uart", "listener.uart")) {
            Operator.Run r =
                    Operator.netconsole("decode", d.resolve(f).toString()).ok();
            List<Wire.Sent> sent = f.equals("relay.uart") ? t.net().relaySent : t.net().listenerSent;
            List<String> got = decoded(r.out());
            List<String> want = expected(sent);
            int i = 0;
            while (i < Math.min(got.size(), want.size()) && got.get(i).equals(want.get(i))) {
                i++;
            }
            System.out.println("INDEPENDENT decode " + f + ": " + want.size() + " good frames, decoded " + got.size()
                    + (i == want.size() && got.size() == want.size()
                            ? ", identical"
                            : ", first difference at #" + i + ": got " + (i < got.size() ? got.get(i) : "-") + " want "
                                    + (i < want.size() ? want.get(i) : "-")));
            assertThat(got).as(f).containsExactlyElementsOf(want);
        }
        assertThat(t.net().relayCorrupted).isPositive();
    }

    /** compare --json of the listener capture and the relay input, against the truth of every session. */
    static void compareEqualsTruth(Trials.Trial t, Path listener, Path relay) throws Exception {
        Operator.Run r = Operator.listener("compare", listener.toString(), relay.toString(), "--json");
        assertThat(r.exit()).as(r.err()).isIn(0, 1);
        JsonNode root = Operator.JSON.readTree(r.out());
        for (int i = 0; i < t.sessions().size(); i++) {
            Trials.Session s = t.sessions().get(i);
            Trials.Sets truth = t.sets(i);
            JsonNode js = null;
            for (JsonNode n : root.get("sessions")) {
                if (n.get("navmote").asInt() == s.navmote() && n.get("session").asInt() == s.session()) {
                    js = n;
                }
            }
            assertThat(js).as("session %d in compare's output", s.session()).isNotNull();
            TreeSet<Long> missing = new TreeSet<>();
            for (JsonNode range : js.get("missing")) {
                for (long q = range.get(0).asLong(); q <= range.get(1).asLong(); q++) {
                    missing.add(q);
                }
            }
            TreeSet<Long> decidableMissing = new TreeSet<>(truth.missing);
            decidableMissing.removeAll(truth.undecidableMissing);
            TreeSet<Long> dup = new TreeSet<>();
            js.get("duplicates").forEach(n -> dup.add(n.asLong()));
            TreeSet<Long> mis = new TreeSet<>();
            js.get("mismatched").forEach(n -> mis.add(n.asLong()));
            TreeSet<Long> decidableMis = new TreeSet<>(truth.mismatched);
            decidableMis.removeAll(truth.unverifiableMismatched);
            String what = t.name() + " session " + s.session();
            String diff = diff("missing", missing, decidableMissing)
                    + diff("duplicates", dup, truth.duplicates)
                    + diff("mismatched", mis, decidableMis);
            System.out.println("INDEPENDENT compare " + what + ": truth missing " + truth.missing.size()
                    + " (undecidable " + truth.undecidableMissing.size() + "), duplicates " + truth.duplicates.size()
                    + ", mismatched " + truth.mismatched.size() + " (unverifiable "
                    + truth.unverifiableMismatched.size()
                    + ")" + (diff.isEmpty() ? ": exact" : diff));
            assertThat(diff).as(what).isEmpty();
            assertThat(js.get("received").asLong()).as(what + " received").isEqualTo(truth.received);
        }
    }

    /** What compare reported that the truth does not have (+) and what it missed (-). */
    static String diff(String name, TreeSet<Long> reported, TreeSet<Long> truth) {
        TreeSet<Long> extra = new TreeSet<>(reported);
        extra.removeAll(truth);
        TreeSet<Long> lacking = new TreeSet<>(truth);
        lacking.removeAll(reported);
        if (extra.isEmpty() && lacking.isEmpty()) {
            return "";
        }
        return " " + name + ": reported not true " + head(extra) + ", true not reported " + head(lacking);
    }

    static String head(TreeSet<Long> s) {
        return s.size() + " " + (s.size() > 12 ? new ArrayList<>(s).subList(0, 12) + "..." : s.toString());
    }

    @Test
    void compareOnTrackWithFieldLossesAndLossySniffer() throws Exception {
        Trials.Trial t = Trials.track(Subject.waistNormal(), 3, Network.Config.field(), 12);
        Path d = t.write(dir.resolve("field"));
        assertThat(t.sets(0).missing).isNotEmpty();
        assertThat(t.sets(0).duplicates).isNotEmpty();
        assertThat(t.sets(0).mismatched).isNotEmpty();
        compareEqualsTruth(t, d.resolve("listener.uart"), d.resolve("relay.uart"));
        compareEqualsTruth(t, d.resolve("listener.uart"), d.resolve("relay.jsonl"));
        // process's reassembly report: conflicting duplicates are the lines whose relay copies differ
        Operator.netconsole(
                        "process",
                        d.resolve("relay.uart").toString(),
                        "--out",
                        d.resolve("out").toString())
                .ok();
        JsonNode rep = Operator.summary(d.resolve("out")).get("sessions").get(0).get("reassembly");
        TreeSet<Long> conflicts = new TreeSet<>();
        rep.get("conflicts").forEach(c -> conflicts.add(c.get("seq").asLong()));
        TreeSet<Long> truthConflicts = new TreeSet<>();
        Network.LineTruth[] lt = t.net().truth.get(0);
        for (int q = 0; q < lt.length; q++) {
            List<byte[]> c = lt[q].relayCopies;
            if (c.stream().anyMatch(x -> !java.util.Arrays.equals(x, c.get(0)))) {
                truthConflicts.add((long) q);
            }
        }
        System.out.println("INDEPENDENT process conflicts: " + conflicts.size() + " truth " + truthConflicts.size()
                + diff("conflicts", conflicts, truthConflicts));
        assertThat(conflicts).isEqualTo(truthConflicts);
        long extraCopies = 0;
        for (Network.LineTruth x : lt) {
            extraCopies += Math.max(0, x.relayCopies.size() - 1);
        }
        // summary.json's "duplicates" counts dropped copies (copies - received), not lines
        assertThat(rep.get("duplicates").asLong()).isEqualTo(extraCopies);
        assertThat(rep.get("missing").asLong()).isEqualTo(t.sets(0).missing.size());
    }

    @Test
    void compareHarshTinyos2SnifferWithFortyLineGap() throws Exception {
        Trials.Trial t =
                Trials.track(Subject.waistNormal(), 3, Network.Config.harsh(List.of(new int[] {410, 2200, 40})), 22);
        Path d = t.write(dir.resolve("harsh"));
        compareEqualsTruth(t, d.resolve("listener.uart"), d.resolve("relay.uart"));
    }

    @Test
    @EnabledIfSystemProperty(
            named = "independent.long",
            matches = "true",
            disabledReason = "26 s: run with -Dindependent.long=true")
    void compareAndProcessAcrossLineSeqWrap() throws Exception {
        // a 5-hour track session: more than 65,536 lines, lineSeq wraps
        Subject u = Subject.waistNormal();
        FieldWalk w = Trials.trackWalk(u, 60, 77);
        Trials.Session s = Trials.session(Trials.NAVMOTE, 9, w, false);
        assertThat(s.lines().size()).isGreaterThan(65536);
        List<double[]> times =
                List.of(new double[] {0, w.duration() / 3}, new double[] {0, 2 * w.duration() / 3}, new double[] {
                    0, Double.POSITIVE_INFINITY
                });
        Trials.Trial t = Trials.network(
                "wrap",
                List.of(s),
                times,
                List.of(List.of(101, 102), List.of(203, 410), List.of(102, 305)),
                Network.Config.field(),
                78);
        Path d = t.write(dir.resolve("wrap"));
        compareEqualsTruth(t, d.resolve("listener.uart"), d.resolve("relay.uart"));
        Path out = d.resolve("out");
        Operator.netconsole(
                        "process",
                        d.resolve("relay.uart").toString(),
                        "--out",
                        out.toString(),
                        "--k",
                        Operator.fmt(u.k()))
                .ok();
        JsonNode ses = Operator.summary(out).get("sessions").get(0);
        long missing = t.sets(0).missing.size();
        System.out.println("INDEPENDENT wrap: lines " + s.lines().size() + " truth missing " + missing
                + " process missing " + ses.get("reassembly").get("missing") + " received "
                + ses.get("reassembly").get("received") + " truth received " + t.sets(0).received);
        assertThat(ses.get("reassembly").get("received").asLong()).isEqualTo(t.sets(0).received);
        assertThat(ses.get("reassembly").get("missing").asLong()).isEqualTo(missing);
    }

    @Test
    void processReadsOwnJsonlDumpLikeTheCapture() throws Exception {
        Trials.Trial t = Trials.kTrial(Subject.waistNormal(), Network.Config.field(), 51);
        Path d = t.write(dir.resolve("jsonl"));
        Operator.netconsole(
                        "process",
                        d.resolve("relay.uart").toString(),
                        "--out",
                        d.resolve("a").toString())
                .ok();
        Operator.netconsole(
                        "process",
                        d.resolve("relay.jsonl").toString(),
                        "--out",
                        d.resolve("b").toString())
                .ok();
        String name = String.format("%04x-%d.csv", Trials.NAVMOTE, 3);
        // the same walk; only the wall-clock column differs: the dump carries the time each packet arrived, the
        // bare capture has none and is timed from its file
        assertThat(withoutTimeUtc(d.resolve("b").resolve(name)))
                .isEqualTo(withoutTimeUtc(d.resolve("a").resolve(name)))
                .hasSizeGreaterThan(50);
    }

    /** The CSV's rows without the time_utc column. */
    private static java.util.List<String> withoutTimeUtc(Path csv) throws java.io.IOException {
        java.util.List<String> lines = Files.readAllLines(csv);
        int col = java.util.List.of(lines.get(0).split(",", -1)).indexOf("time_utc");
        assertThat(col).isPositive();
        return lines.stream()
                .map(l -> {
                    java.util.List<String> f = new java.util.ArrayList<>(java.util.List.of(l.split(",", -1)));
                    f.remove(col);
                    return String.join(",", f);
                })
                .toList();
    }
}
