package org.netconsole.core.step;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.netconsole.core.heading.Angles;

/**
 * The column accessors every pass reads through stay small enough for C1 (the JIT {@code process} runs under) to
 * inline them: a child JVM with C1 alone prints its inlining decisions for a loop over them, and none of them is
 * refused ("callee is too large", "callee uses too much stack") where the loop calls them.
 */
class AccessorInliningTest {
    /** The child: a day-like loop over columns' accessors, long enough for C1 to compile it. */
    public static void main(String[] args) {
        List<Extremum> ext = new ArrayList<>();
        for (int i = 0; i < 1000; i++) {
            ext.add(new Extremum(i % 2 == 0, 3 * i, 2L * i, 0.1 * i, -0.2 * i, 9.8 + 0.01 * i, 20, -5, 40));
        }
        ExtremumColumns cols = ExtremumColumns.copyOf(ext);
        double sum = 0;
        for (int r = 0; r < 2000; r++) {
            sum += pass(cols);
        }
        System.out.println("sum " + sum);
    }

    static double pass(ExtremumColumns cols) {
        double s = 0;
        for (int i = 1; i < cols.size(); i++) {
            s += cols.tick(i) + cols.az(i) + cols.seq(i) + Angles.shortestArc(cols.mx(i - 1), cols.my(i));
        }
        return s;
    }

    @Test
    void c1InlinesTheColumnAccessorsAndTheShortestArc() throws Exception {
        List<String> cmd = List.of(
                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-XX:TieredStopAtLevel=1",
                "-XX:+UnlockDiagnosticVMOptions",
                "-XX:+PrintInlining",
                "-cp",
                System.getProperty("java.class.path"),
                AccessorInliningTest.class.getName());
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        p.getInputStream().transferTo(buf);
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        String out = buf.toString(StandardCharsets.UTF_8);
        assertThat(out).contains("sum ");
        for (String m : List.of(
                "ExtremumColumns::at ",
                "ExtremumColumns$Channel::get ",
                "ExtremumColumns::seqAt ",
                "Angles::shortestArc ")) {
            assertThat(out).as(m).containsPattern(java.util.regex.Pattern.quote(m) + "\\(\\d+ bytes\\)\\s+inline");
            assertThat(out)
                    .as(m)
                    .doesNotContainPattern(java.util.regex.Pattern.quote(m) + "\\(\\d+ bytes\\)\\s+callee");
        }
    }
}
