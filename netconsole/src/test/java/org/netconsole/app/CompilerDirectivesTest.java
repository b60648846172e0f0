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
 * Directives are added in child JVMs (in this one they would hold for every later test of the fork): opened as the
 * jar's manifest opens them, HotSpot takes decode's directive and a directive's inlining rule shows in C2's
 * inlining decisions; not opened, nothing is added and nothing is printed.
 */
class CompilerDirectivesTest {
    /** What the jar's manifest says ({@code Add-Opens}), as command-line options. */
    static final List<String> MANIFEST_OPENS = List.of(
            "--add-opens", "java.management/sun.management=ALL-UNNAMED",
            "--add-opens", "jdk.management/com.sun.management.internal=ALL-UNNAMED");

    /** The child: adds decode's directive and one that keeps {@link #callee} out of {@link #caller}, then heats it. */
    public static void main(String[] args) {
        System.out.println("decode directive taken: " + CompilerDirectives.add(Launcher.DECODE_DIRECTIVE));
        System.out.println("test directive taken: "
                + CompilerDirectives.add("[{ match: \"org/netconsole/app/CompilerDirectivesTest.*\", inline: "
                        + "[\"-org/netconsole/app/CompilerDirectivesTest.callee\"] }]"));
        long x = 0;
        for (int i = 0; i < 200_000; i++) {
            x += caller(i);
        }
        System.out.println("sum " + x);
    }

    static long caller(int n) {
        return callee(n) + 1;
    }

    static long callee(int n) {
        return (long) n * n;
    }

    @Test
    void openedAsTheJarOpensItTheJvmTakesTheDirectivesAndC2FollowsThem() throws Exception {
        String out = child(MANIFEST_OPENS);
        assertThat(out).contains("decode directive taken: true").contains("test directive taken: true");
        // PrintInlining: C2's compile of caller names callee as refused by the directive
        assertThat(out)
                .containsPattern("CompilerDirectivesTest::callee \\(\\d+ bytes\\)\\s+disallowed by CompileCommand");
    }

    @Test
    void notOpenedNothingIsAddedAndNothingSaid() throws Exception {
        String out = child(List.of());
        assertThat(out).contains("decode directive taken: false").contains("test directive taken: false");
        assertThat(out).doesNotContain("Exception").doesNotContain("disallowed by CompileCommand");
    }

    private static String child(List<String> opens) throws Exception {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.addAll(opens);
        cmd.addAll(List.of(
                "-XX:+UnlockDiagnosticVMOptions",
                "-XX:+PrintInlining",
                "-XX:-TieredCompilation", // C2 only: its inlining decisions are the ones printed for caller
                "-cp",
                System.getProperty("java.class.path"),
                CompilerDirectivesTest.class.getName()));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        p.getInputStream().transferTo(buf);
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        return buf.toString(StandardCharsets.UTF_8);
    }

    @Test
    void everyMethodDecodesDirectiveNamesExists() throws Exception {
        // HotSpot takes a directive naming a class or method that does not exist (after a rename) and does nothing
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("\"-([\\w/$]+)\\.(\\w+)(\\([^\"]*)?\"")
                .matcher(Launcher.DECODE_DIRECTIVE);
        int named = 0;
        while (m.find()) {
            Class<?> c = Class.forName(m.group(1).replace('/', '.'));
            String signature = m.group(3);
            boolean found = false;
            for (java.lang.reflect.Method method : c.getDeclaredMethods()) {
                found |= method.getName().equals(m.group(2))
                        && (signature == null || signature.equals(descriptor(method)));
            }
            assertThat(found).as(m.group()).isTrue();
            named++;
        }
        assertThat(named).isEqualTo(13);
    }

    private static String descriptor(java.lang.reflect.Method method) {
        return java.lang.invoke.MethodType.methodType(method.getReturnType(), method.getParameterTypes())
                .toMethodDescriptorString();
    }
}
