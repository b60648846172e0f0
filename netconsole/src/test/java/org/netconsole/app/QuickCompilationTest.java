package org.netconsole.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * The directive is asked for in a child JVM (in this one it would leave every later test of the fork with C1
 * only): HotSpot must answer that it took it, and a method made hot afterwards must be refused to C2 and run C1
 * code.
 */
class QuickCompilationTest {

    /** The child: asks for C1 only, then makes {@link #hot} hot. */
    public static void main(String[] args) {
        System.out.println("directive taken: " + QuickCompilation.request());
        long x = 0;
        for (int i = 0; i < 40_000; i++) {
            x += hot(i);
        }
        System.out.println("sum " + x);
    }

    static long hot(int n) {
        long s = 0;
        for (int i = 0; i < 200; i++) {
            s += (long) i * n ^ (s >>> 3);
        }
        return s;
    }

    @Test
    void theJvmTakesTheDirectiveAndCompilesNothingWithC2Afterwards() throws Exception {
        String out = child();
        assertThat(out).contains("directive taken: true");
        // HotSpot logs the refusal of tier 4 (C2) for the hot method, and no tier-4 compile of it (PrintCompilation:
        // time, id, flags, tier, method)
        assertThat(out)
                .containsPattern("made not compilable on level 4 +org\\.netconsole\\.app\\.QuickCompilationTest::hot");
        assertThat(
                        out.lines()
                                .filter(
                                        l -> l.matches(
                                                "^\\s*\\d+\\s+\\d+[ %sbn!]*\\s4\\s+org\\.netconsole\\.app\\.QuickCompilationTest::hot .*")))
                .isEmpty();
    }

    @Test
    void onlyProcessAsksForIt() {
        assertThat(Launcher.quickCompilationFor(new String[] {"process", "x.uart"}))
                .isTrue();
        assertThat(Launcher.quickCompilationFor(new String[] {"gui"})).isFalse();
        assertThat(Launcher.quickCompilationFor(new String[] {"gateway", "--source", "x"}))
                .isFalse();
        assertThat(Launcher.quickCompilationFor(new String[0])).isFalse();
    }

    private static String child() throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(
                        java,
                        "-XX:+PrintCompilation",
                        "-cp",
                        System.getProperty("java.class.path"),
                        QuickCompilationTest.class.getName())
                .redirectErrorStream(true)
                .start();
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        p.getInputStream().transferTo(buf);
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        return buf.toString(StandardCharsets.UTF_8);
    }
}
