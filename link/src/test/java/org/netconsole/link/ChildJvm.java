package org.netconsole.link;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * Runs our CLI in a child JVM, as an operator's shell does: real file descriptors (/dev/full, a pipe
 * closed by {@code head}), kill -9, and a small tmpfs in a private mount namespace for a full disk.
 */
public final class ChildJvm {
    private ChildJvm() {}

    /** What a child printed and how it ended. */
    public record Result(int code, String out, String err) {}

    /** The command line that runs {@code mainClass} with this test's classpath. */
    public static List<String> java(String mainClass, String... args) {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        cmd.add("-cp");
        cmd.add(System.getProperty("java.class.path"));
        cmd.add("-XX:TieredStopAtLevel=1"); // short runs: start fast
        cmd.add(mainClass);
        cmd.addAll(List.of(args));
        return cmd;
    }

    /** The same as one shell word list, for {@code sh -c}. */
    public static String shell(List<String> cmd) {
        StringBuilder b = new StringBuilder();
        for (String c : cmd) {
            b.append(b.length() == 0 ? "" : " ").append(quote(c));
        }
        return b.toString();
    }

    public static String quote(String s) {
        return "'" + s.replace("'", "'\\''") + "'";
    }

    /** Runs {@code cmd} to its end (at most {@code timeout}), collecting stdout and stderr. */
    public static Result run(List<String> cmd, Duration timeout) throws IOException, InterruptedException {
        Path out = Files.createTempFile("child", ".out");
        Path err = Files.createTempFile("child", ".err");
        try {
            Process p = new ProcessBuilder(cmd)
                    .redirectOutput(out.toFile())
                    .redirectError(err.toFile())
                    .start();
            if (!p.waitFor(timeout.toMillis(), TimeUnit.MILLISECONDS)) {
                p.destroyForcibly();
                throw new AssertionError("child did not end within " + timeout + ": " + cmd);
            }
            return new Result(
                    p.exitValue(),
                    Files.readString(out, StandardCharsets.UTF_8),
                    Files.readString(err, StandardCharsets.UTF_8));
        } finally {
            Files.deleteIfExists(out);
            Files.deleteIfExists(err);
        }
    }

    /** Runs a shell script ({@code sh -c}). */
    public static Result sh(String script, Duration timeout) throws IOException, InterruptedException {
        return run(List.of("sh", "-c", script), timeout);
    }

    /** Whether this machine lets us mount a tmpfs in a private mount namespace (root with unshare). */
    public static boolean canMountTmpfs() {
        try {
            Result r = sh(
                    "unshare -m sh -c 'd=$(mktemp -d) && mount -t tmpfs -o size=64k tmpfs \"$d\" && umount \"$d\""
                            + " && rmdir \"$d\" && echo ok'",
                    Duration.ofSeconds(20));
            return r.code() == 0 && r.out().contains("ok");
        } catch (IOException | InterruptedException | AssertionError e) {
            return false;
        }
    }

    /**
     * A script that mounts a tmpfs of {@code kib} KiB on {@code mountPoint} in a private mount namespace,
     * runs {@code body} there and prints its exit status as the last line of stdout ("exit N").
     */
    public static String inSmallTmpfs(Path mountPoint, int kib, String body) {
        String inner = "mount -t tmpfs -o size=" + kib + "k tmpfs " + quote(mountPoint.toString()) + " && { " + body
                + " ; echo \"exit $?\"; }";
        return "unshare -m sh -c " + quote(inner);
    }
}
