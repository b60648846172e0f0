package org.netconsole.link.source;

import static org.awaitility.Awaitility.await;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.TimeUnit;
import org.awaitility.core.ConditionTimeoutException;

/**
 * A socat pseudo-terminal pair standing in for a serial cable: whatever is written to one end
 * comes out of the other. {@link #unplug()} kills socat (both ends vanish, as a USB adapter does)
 * and {@link #replug()} starts it again on the same link names. Needs socat on the PATH.
 */
public final class SocatPty implements AutoCloseable {
    private final Path dir;
    private final Path a;
    private final Path b;
    private Process process;

    public SocatPty(Path dir) throws IOException {
        this.dir = dir;
        this.a = dir.resolve("ttyA");
        this.b = dir.resolve("ttyB");
        replug();
    }

    /** The end the code under test opens (the "PC" side). */
    public Path a() {
        return a;
    }

    /** The other end (the "mote" side). */
    public Path b() {
        return b;
    }

    public static boolean available() {
        for (String p : System.getenv().getOrDefault("PATH", "").split(":")) {
            if (Files.isExecutable(Path.of(p, "socat"))) {
                return true;
            }
        }
        return false;
    }

    public synchronized void replug() throws IOException {
        if (process != null && process.isAlive()) {
            throw new IllegalStateException("already plugged in");
        }
        process = new ProcessBuilder("socat", "pty,raw,echo=0,link=" + a, "pty,raw,echo=0,link=" + b)
                .redirectErrorStream(true)
                .redirectOutput(dir.resolve("socat.log").toFile())
                .start();
        // socat creates the links once both ptys exist; there is no event to wait on.
        Process p = process;
        try {
            await("socat's links " + a + " and " + b)
                    .atMost(Duration.ofSeconds(5))
                    .pollInterval(Duration.ofMillis(10))
                    .until(() -> !p.isAlive() || Files.exists(a) && Files.exists(b));
        } catch (ConditionTimeoutException e) {
            // reported below with socat's own words
        }
        if (!(Files.exists(a) && Files.exists(b))) {
            throw new IOException(
                    "socat did not create " + a + " and " + b + ": " + Files.readString(dir.resolve("socat.log")));
        }
    }

    public synchronized void unplug() throws InterruptedException {
        if (process != null) {
            process.destroy();
            if (!process.waitFor(5, TimeUnit.SECONDS)) {
                process.destroyForcibly().waitFor();
            }
        }
    }

    @Override
    public void close() throws InterruptedException {
        unplug();
    }
}
