package org.netconsole.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/**
 * The flag and the directive are asked for in a child JVM (in this one they would leave every later test of the fork
 * with C1 only): HotSpot must take them, and a method made hot afterwards must run C1 code: with the flag
 * ({@link QuickTier}) its quick tier alone, with the directive C2 refused.
 */
class QuickCompilationTest {

    /** The child: asks for C1 only ({@code flag}: as the jar does; {@code directive}: the directive alone), then makes {@link #hot} hot. */
    public static void main(String[] args) {
        boolean taken = args[0].equals("flag") ? QuickCompilation.request() : QuickCompilation.requestDirective();
        System.out.println("taken: " + taken);
        System.out.println("level: "
                + java.lang.management.ManagementFactory.getPlatformMXBean(
                                com.sun.management.HotSpotDiagnosticMXBean.class)
                        .getVMOption("TieredStopAtLevel")
                        .getValue());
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

    /** PrintCompilation's lines (time, id, flags, tier, method) compiling {@link #hot} at {@code tier}. */
    private static long compiles(String out, int tier) {
        return out.lines()
                .filter(l -> l.matches("^\\s*\\d+\\s+\\d+[ %sbn!]*\\s" + tier
                        + "\\s+org\\.netconsole\\.app\\.QuickCompilationTest::hot .*"))
                .count();
    }

    @Test
    void theJvmTakesTheFlagAndCompilesTheHotMethodAtTheQuickTierOnly() throws Exception {
        String out = child("flag");
        assertThat(out).contains("taken: true").contains("level: 1");
        assertThat(compiles(out, 1)).isPositive();
        assertThat(compiles(out, 3) + compiles(out, 4)).isZero(); // no profiling tier, no C2
    }

    @Test
    void aFlagGivenOnTheCommandLineIsLeftAsItIs() throws Exception {
        String out = child("flag", "-XX:TieredStopAtLevel=2");
        assertThat(out).contains("level: 2"); // the directive may still be taken: C2 is out either way
    }

    @Test
    void theOffSwitchLeavesTheFlagAloneAndTheDirectiveStillApplies() throws Exception {
        String out = child("flag", "-D" + QuickTier.OFF_SWITCH + "=false");
        assertThat(out).contains("taken: true").contains("level: 4");
        assertThat(compiles(out, 4)).isZero();
    }

    @Test
    void theJvmTakesTheDirectiveAndCompilesNothingWithC2Afterwards() throws Exception {
        String out = child("directive");
        assertThat(out).contains("taken: true").contains("level: 4");
        // HotSpot logs the refusal of tier 4 (C2) for the hot method, and no tier-4 compile of it
        assertThat(out)
                .containsPattern("made not compilable on level 4 +org\\.netconsole\\.app\\.QuickCompilationTest::hot");
        assertThat(compiles(out, 4)).isZero();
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

    private static String child(String mode, String... flags) throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> cmd = new ArrayList<>(List.of(java, "-XX:+PrintCompilation"));
        cmd.addAll(List.of(flags));
        cmd.addAll(List.of("-cp", System.getProperty("java.class.path"), QuickCompilationTest.class.getName(), mode));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        p.getInputStream().transferTo(buf);
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        return buf.toString(StandardCharsets.UTF_8);
    }
}
