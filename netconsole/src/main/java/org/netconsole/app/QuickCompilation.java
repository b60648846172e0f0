package org.netconsole.app;

import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.management.ObjectName;

/**
 * A batch run of a few seconds ({@code process} of a day's capture) spends more CPU in HotSpot's optimising
 * compiler (C2) than C2's code gives back before the run ends: measured, {@code process} of the 24-hour capture
 * took half the CPU time with the quick compiler (C1) alone. A jar cannot pass {@code -XX:TieredStopAtLevel=1},
 * so this asks the running JVM for it: a compiler directive that excludes C2 for every method, added through
 * {@link CompilerDirectives} (what {@code jcmd PID Compiler.directives_add FILE} does), or HotSpot's DiagnosticCommand
 * MBean where that is closed (about 150 ms of management classes and a NIO temp file). On a separate daemon thread,
 * so that the reading of the capture need not wait for it. On a JVM without either nothing happens: the run is only
 * slower. First of all it sets the flag itself where it can ({@link QuickTier}).
 */
final class QuickCompilation {
    private static final String DIRECTIVE = "[{ match: \"*.*\", c2: { Exclude: true } }]";

    private QuickCompilation() {}

    /** Starts asking for C1 only, in the background. */
    static void requestInBackground() {
        Thread t = new Thread(QuickCompilation::request, "quick-compilation");
        t.setDaemon(true);
        t.start();
    }

    /** @return true when the JVM took the flag ({@link QuickTier}) or, failing that, the directive */
    static boolean request() {
        // the flag itself first: C1 without its profiling tier, where the directive leaves C1 compiling each warm
        // method twice (with full profiling, then without once C2 refuses it)
        return QuickTier.request() || requestDirective();
    }

    /** @return true when the JVM took the directive */
    static boolean requestDirective() {
        // the JVM's own command entry first (a few ms, as java -jar opens it); the MBean server when that is closed
        return CompilerDirectives.add(DIRECTIVE) || throughMBeanServer();
    }

    private static boolean throughMBeanServer() {
        Path file = null;
        try {
            file = Files.createTempFile("netconsole-c1-", ".json");
            Files.writeString(file, DIRECTIVE, StandardCharsets.US_ASCII);
            Object answer = ManagementFactory.getPlatformMBeanServer()
                    .invoke(
                            new ObjectName("com.sun.management:type=DiagnosticCommand"),
                            "compilerDirectivesAdd",
                            new Object[] {new String[] {file.toString()}},
                            new String[] {String[].class.getName()});
            return CompilerDirectives.added(answer);
        } catch (Exception | LinkageError e) { // not HotSpot, no management module, no temp dir: only slower
            return false;
        } finally {
            if (file != null) {
                try {
                    Files.deleteIfExists(file);
                } catch (java.io.IOException ignored) {
                    // a temp file of 45 bytes left behind
                }
            }
        }
    }
}
