package org.netconsole.e2e.realgait;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A real lower back walking back and forth with U-turns (UNISS-UNIGE S007, healthy elderly, 127 footsteps, NOTICE.md):
 * the count holds, and the U-turns' pivot steps get a short length (docs/ACCURACY.md "Branch gait3").
 */
class RealUTurnTest {
    private static final String NAME = "UNISS-S007";

    @TempDir
    Path dir;

    @Test
    void uTurnsKeepTheCountAndTheirPivotStepsAreShort() throws IOException {
        Path jsonl = dir.resolve(NAME + ".jsonl");
        try (InputStream in = getClass().getResourceAsStream("/realgait/" + NAME + ".jsonl")) {
            Files.copy(in, jsonl);
        }
        JsonNode ref;
        try (InputStream in = getClass().getResourceAsStream("/realgait/" + NAME + ".json")) {
            ref = RealLowerBackTest.JSON.readTree(in);
        }
        RealLowerBackTest.Score s = RealLowerBackTest.score(NAME, jsonl, ref, dir.resolve("count"));
        assertThat(s.within5()).as(s.line()).isTrue();
        assertThat(s.beforeWalk()).as(s.line()).isZero();

        List<double[]> rows = new ArrayList<>(); // t, heading, length
        try (Stream<Path> files = Files.list(dir.resolve("count"))) {
            List<String> lines = Files.readAllLines(
                    files.filter(p -> p.toString().endsWith(".csv")).findFirst().orElseThrow());
            List<String> header = List.of(lines.get(0).split(","));
            int t = header.indexOf("t_s");
            int h = header.indexOf("heading_deg");
            int len = header.indexOf("length_m");
            for (String r : lines.subList(2, lines.size())) { // row 1 is the start, not a step
                String[] f = r.split(",");
                rows.add(new double[] {Double.parseDouble(f[t]), Double.parseDouble(f[h]), Double.parseDouble(f[len])});
            }
        }
        List<Double> pivot = new ArrayList<>();
        List<Double> straight = new ArrayList<>();
        for (int i = 1; i + 1 < rows.size(); i++) {
            double turn = Math.abs(Math.IEEEremainder(rows.get(i + 1)[1] - rows.get(i - 1)[1], 360)) / 2;
            if (rows.get(i + 1)[0] - rows.get(i - 1)[0] > 3) {
                continue;
            }
            (turn >= 40 ? pivot : turn < 15 ? straight : new ArrayList<Double>()).add(rows.get(i)[2]);
        }
        double ratio = median(pivot) / median(straight);
        System.out.printf(
                "REALGAIT %s: %s; %d pivot steps, median %.3f m against %.3f m straight (%.2f)%n",
                NAME, s.line(), pivot.size(), median(pivot), median(straight), ratio);
        // Weinberg alone: 0.82 (0.622 / 0.754 m); with the pendulum's length for pivot steps 0.72
        assertThat(pivot).hasSizeGreaterThanOrEqualTo(8);
        assertThat(ratio).isLessThan(0.76);
    }

    private static double median(List<Double> v) {
        double[] a = v.stream().mapToDouble(Double::doubleValue).toArray();
        Arrays.sort(a);
        return a.length % 2 == 1 ? a[a.length / 2] : (a[a.length / 2 - 1] + a[a.length / 2]) / 2;
    }
}
