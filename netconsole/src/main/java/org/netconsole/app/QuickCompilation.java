package org.netconsole.app;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import javax.management.ObjectName;

/**
 * A batch run of a few seconds ({@code process} of a day's capture) spends more CPU in HotSpot's optimising
 * compiler (C2) than C2's code gives back before the run ends: measured, {@code process} of the 24-hour capture
 * took half the CPU time with the quick compiler (C1) alone. A jar cannot pass {@code -XX:TieredStopAtLevel=1}, so
 * the command is run again in a child JVM started with it ({@link #relaunch}): the same java, the same arguments
 * after the flag, its standard streams and exit code. Where that cannot be done, the running JVM is asked instead
 * ({@link #requestInBackground}): a compiler directive that excludes C2 for every method. The directive costs
 * more than the flag: the management classes (about 0.2 s of CPU), C2 compiles begun before it lands, and every
 * hot method compiled twice by C1 (first with profiling, for the C2 compile the directive then refuses).
 */
final class QuickCompilation {
    private static final String DIRECTIVE = "[{ match: \"*.*\", c2: { Exclude: true } }]";
    /** Set in the child JVM of {@link #relaunch}: it runs the command itself. */
    static final String CHILD = "netconsole.c1";

    private QuickCompilation() {}

    /** Whether this JVM is the child {@link #relaunch} started (C1 only already). */
    static boolean isChild() {
        return Boolean.getBoolean(CHILD);
    }

    /**
     * Runs this JVM's command again in a child JVM with C1 alone and waits for it; returns its exit code, or empty
     * when it cannot be started (no command line to repeat, no process allowed): the caller then runs the command
     * here. The child is stopped if this JVM is (SIGTERM; Ctrl-C reaches both).
     */
    static Optional<Integer> relaunch() {
        ProcessHandle.Info self = ProcessHandle.current().info();
        if (isChild() || self.command().isEmpty() || self.arguments().isEmpty()) {
            return Optional.empty();
        }
        Process child;
        try {
            child = new ProcessBuilder(
                            command(self.command().get(), self.arguments().get()))
                    .inheritIO()
                    .start();
        } catch (IOException | RuntimeException e) {
            return Optional.empty();
        }
        Runtime.getRuntime().addShutdownHook(new Thread(child::destroy, "quick-compilation-child"));
        while (true) {
            try {
                return Optional.of(child.waitFor());
            } catch (InterruptedException e) {
                // nothing here interrupts this thread; the child's end is the answer
            }
        }
    }

    /**
     * The child's command line: this JVM's, with the flag and the child's mark before its own options (an option the
     * user gave, later on the line, still wins over ours).
     */
    static List<String> command(String java, String[] arguments) {
        List<String> cmd = new ArrayList<>(arguments.length + 3);
        cmd.add(java);
        cmd.add("-XX:TieredStopAtLevel=1");
        cmd.add("-D" + CHILD + "=true");
        cmd.addAll(List.of(arguments));
        return cmd;
    }

    /** Starts asking for C1 only, in the background. */
    static void requestInBackground() {
        Thread t = new Thread(QuickCompilation::request, "quick-compilation");
        t.setDaemon(true);
        t.start();
    }

    /** @return true when the JVM took the directive */
    static boolean request() {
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
            return String.valueOf(answer).contains("1 compiler directives added");
        } catch (Exception | LinkageError e) { // not HotSpot, no management module, no temp dir: only slower
            return false;
        } finally {
            if (file != null) {
                try {
                    Files.deleteIfExists(file);
                } catch (IOException ignored) {
                    // a temp file of 45 bytes left behind
                }
            }
        }
    }
}
