package org.netconsole.e2e.realgait;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledIfSystemProperty;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Main;
import picocli.CommandLine;

/**
 * Issue 12 section 3 on real lower-back walks: the Mobilise-D laboratory recordings shipped with mobgap (Apache
 * 2.0), turned into NavMote lines by {@code tools/realgait/mobgap_to_navmote.py} (src/test/resources/realgait,
 * NOTICE.md there). Each trial goes through {@code process} as an operator's dump would; our step count is scored
 * against the reference footsteps (initial contacts of INDIP and stereophotogrammetry, merged).
 *
 * <p>The committed excerpt holds the four straight walks (stand, about 10 steps, stand) and one simulated
 * daily-activities trial (six walking bouts, turns, stands and sitting between). Run the opt-in measurement on all
 * converted trials with {@code -Drealgait.dir=DIR} (the converter's output).
 */
class RealLowerBackTest {
    static final ObjectMapper JSON = new ObjectMapper();
    static final String[] STRAIGHT = {
        "HA001-Test5-Trial1", "HA001-Test5-Trial2", "MS001-Test5-Trial1", "MS001-Test5-Trial2"
    };

    @TempDir
    Path dir;

    /** One trial's outcome: steps over the whole trial, reference footsteps, steps before the walk, per-bout counts. */
    record Score(String name, int steps, int reference, int beforeWalk, List<int[]> bouts, int outside) {
        boolean within5() {
            return Math.abs(steps - reference) <= 0.05 * reference;
        }

        String line() {
            StringBuilder b = new StringBuilder();
            for (int[] x : bouts) {
                b.append(' ').append(x[0]).append('/').append(x[1]);
            }
            return String.format(
                    Locale.ROOT,
                    "%s: %d steps / %d footsteps, %d before the walk, bouts (ours/ref):%s, " + "%d outside bouts",
                    name,
                    steps,
                    reference,
                    beforeWalk,
                    b,
                    outside);
        }
    }

    static Score score(String name, Path jsonl, JsonNode ref, Path out) throws IOException {
        StringWriter err = new StringWriter();
        CommandLine cl = Main.commandLine();
        cl.setErr(new PrintWriter(err, true));
        cl.setOut(new PrintWriter(new StringWriter(), true));
        int code = cl.execute("process", jsonl.toString(), "--out", out.toString());
        assertThat(code).as("process %s: %s", name, err).isZero();
        List<Double> t = new ArrayList<>();
        try (Stream<Path> files = Files.list(out)) {
            Path csv =
                    files.filter(p -> p.toString().endsWith(".csv")).findFirst().orElseThrow();
            List<String> rows = Files.readAllLines(csv);
            for (String r : rows.subList(2, rows.size())) { // after the header and the start (point 0)
                t.add(Double.parseDouble(r.split(",")[1]));
            }
        }
        List<int[]> bouts = new ArrayList<>();
        double firstIc = Double.POSITIVE_INFINITY;
        boolean[] inside = new boolean[t.size()];
        for (JsonNode b : ref.get("bouts")) {
            JsonNode ics = b.get("ics");
            double lo = ics.get(0).asDouble() - 0.3;
            double hi = ics.get(ics.size() - 1).asDouble() + 0.8; // our step is timed at its minimum, after the strike
            firstIc = Math.min(firstIc, ics.get(0).asDouble());
            int n = 0;
            for (int i = 0; i < t.size(); i++) {
                if (t.get(i) >= lo && t.get(i) <= hi) {
                    n++;
                    inside[i] = true;
                }
            }
            bouts.add(new int[] {n, b.get("steps").asInt()});
        }
        int outside = 0;
        int before = 0;
        for (int i = 0; i < t.size(); i++) {
            outside += inside[i] ? 0 : 1;
            before += t.get(i) < firstIc - 0.3 ? 1 : 0;
        }
        return new Score(name, t.size(), ref.get("reference_steps").asInt(), before, bouts, outside);
    }

    private Score resource(String name) throws IOException {
        Path jsonl = dir.resolve(name + ".jsonl");
        try (InputStream in = getClass().getResourceAsStream("/realgait/" + name + ".jsonl")) {
            Files.copy(in, jsonl);
        }
        JsonNode ref;
        try (InputStream in = getClass().getResourceAsStream("/realgait/" + name + ".json")) {
            ref = JSON.readTree(in);
        }
        return score(name, jsonl, ref, dir.resolve(name));
    }

    /** The straight walks: whole-trial footsteps within 5 %, and no step while standing before the walk. */
    @Test
    void straightWalksCountTheirFootstepsAndNothingBefore() throws IOException {
        int within = 0;
        int before = 0;
        StringBuilder sb = new StringBuilder();
        for (String name : STRAIGHT) {
            Score s = resource(name);
            within += s.within5() ? 1 : 0;
            before += s.beforeWalk();
            sb.append("\n  ").append(s.line());
        }
        System.out.println("REALGAIT straight walks: " + within + " of " + STRAIGHT.length + " within 5%, " + before
                + " steps before the walk:" + sb);
        assertThat(within).as("trials within 5%%:%s", sb).isGreaterThanOrEqualTo(WITHIN_STRAIGHT);
        assertThat(before).as("steps while standing before the walk:%s", sb).isLessThanOrEqualTo(BEFORE_STRAIGHT);
    }

    /**
     * Measured 2026-12-20 (docs/ACCURACY.md): 10/10, 9/9, 10/10, 10/9 (3 of 4: MS001-Test5-Trial2 keeps a last pair in
     * the walk's beat with lateral sway after the reference's last heel strike, which we take for a closing step), no
     * step before the walk.
     */
    static final int WITHIN_STRAIGHT = 3;

    static final int BEFORE_STRAIGHT = 0;

    /**
     * Two Parkinson's walks back and forth along the UNISS-UNIGE walkway (NOTICE.md): footsteps within 5 % and no step
     * while standing before the walk. Before branch gait8 each counted one: a lone weight shift 2 s before the walk
     * (S011), a faint weight shift in front of a walk that takes five steps to reach its swing (S020).
     */
    @Test
    void parkinsonWalksCountTheirFootstepsAndNothingBefore() throws IOException {
        StringBuilder sb = new StringBuilder();
        int within = 0;
        int before = 0;
        for (String name : new String[] {"UNISS-S011", "UNISS-S020"}) {
            Score s = resource(name);
            within += s.within5() ? 1 : 0;
            before += s.beforeWalk();
            sb.append("\n  ").append(s.line());
        }
        System.out.println("REALGAIT Parkinson's walks:" + sb);
        assertThat(within).as("trials within 5%%:%s", sb).isEqualTo(2);
        assertThat(before).as("steps while standing before the walk:%s", sb).isZero();
    }

    /** The daily-activities trial: steps per walking bout against its footsteps. */
    @Test
    void dailyActivitiesBouts() throws IOException {
        Score s = resource("HA001-Test11-Trial1");
        int within = 0;
        for (int[] b : s.bouts()) {
            within += Math.abs(b[0] - b[1]) <= 0.05 * b[1] ? 1 : 0;
        }
        System.out.println(
                "REALGAIT daily activities: " + within + " of " + s.bouts().size() + " bouts within 5%; " + s.line());
        assertThat(within).as(s.line()).isGreaterThanOrEqualTo(WITHIN_BOUTS);
    }

    /**
     * 2 of 6 (7/7 4/6 18/18 14/17 8/9 7/8): the bouts at 93.8 s and 119.9 s lost a pair that had
     * stood in for a heel strike the lower back does not show (a weight shift 1.1 s, 1.7 periods, before the walk's
     * next step; a lone pair after sitting down), 28.7 s a faint first heel strike.
     */
    static final int WITHIN_BOUTS = 2;

    /** Every converted trial in {@code -Drealgait.dir} (the converter's output): prints REALGAIT rows. */
    @Test
    @EnabledIfSystemProperty(named = "realgait.dir", matches = ".+")
    void measureAllConverted() throws IOException {
        Path in = Path.of(System.getProperty("realgait.dir"));
        List<Path> trials;
        try (Stream<Path> files = Files.list(in)) {
            trials = files.filter(p -> p.toString().endsWith(".jsonl")).sorted().toList();
        }
        int within = 0;
        int bouts = 0;
        int boutsWithin = 0;
        for (Path p : trials) {
            String name = p.getFileName().toString().replace(".jsonl", "");
            Score s = score(name, p, JSON.readTree(in.resolve(name + ".json").toFile()), dir.resolve(name));
            within += s.within5() ? 1 : 0;
            for (int[] b : s.bouts()) {
                bouts++;
                boutsWithin += Math.abs(b[0] - b[1]) <= 0.05 * b[1] ? 1 : 0;
            }
            System.out.println("REALGAIT " + s.line());
        }
        System.out.println("REALGAIT all: " + within + " of " + trials.size()
                + " trials within 5% over the whole trial, " + boutsWithin + " of " + bouts + " bouts within 5%");
    }
}
