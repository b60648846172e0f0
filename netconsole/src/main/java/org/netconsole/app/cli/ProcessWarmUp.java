package org.netconsole.app.cli;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.maps.export.ExportFormat;
import org.netconsole.maps.export.ExportTrack;
import org.netconsole.maps.matching.MapMatcher;

/**
 * {@code process} of a day's capture in a fresh JVM spends much of its few seconds loading, linking and interpreting
 * code that runs for the first time. This runs the same stages, reading to the summary, on a bundled one-lap capture
 * ({@value #CAPTURE}: {@code simulate track --laps 1 --seed 3}, 58 kB) on a daemon thread, while the main thread parses
 * the command line and reads the real capture: the classes load and initialise, the call sites link and the small
 * hot methods compile there, on the second core. Nothing it computes is kept or written: the command's output is the
 * same with or without it, and it shares no state with the command. Only the jar's entry starts it, as it asks for
 * {@link org.netconsole.app.Launcher quick compilation}: tests and the GUI run {@code process} in their own JVM.
 */
public final class ProcessWarmUp {
    static final String CAPTURE = "warm-up.uart";

    private ProcessWarmUp() {}

    /**
     * Starts the warm-up on a daemon thread; it ends on its own, or with the JVM. Not on one core: there it would only
     * take turns with the main thread.
     */
    public static void startInBackground() {
        if (Runtime.getRuntime().availableProcessors() < 2) {
            return;
        }
        // not a lambda: the JVM's first lambda costs tens of ms to link, which this thread pays instead of main
        Thread t = new Thread(
                new Runnable() {
                    @Override
                    public void run() {
                        runQuietly();
                    }
                },
                "process-warm-up");
        t.setDaemon(true);
        t.start();
    }

    private static void runQuietly() {
        try {
            run(1); // one round loads and links it all; more only compile what main compiles anyway
        } catch (Throwable e) { // no temp dir, a small heap, a broken jar: the command is only slower
            // nothing to report: the command itself says what is wrong with its own input and output
        }
    }

    /** {@code rounds} runs over the bundled capture; the last one's results, for tests. */
    static List<SessionResult> run(int rounds) throws IOException {
        Path capture = Files.createTempFile("netconsole-warm-up-", ".uart");
        capture.toFile().deleteOnExit(); // the JVM may exit while this still runs
        try {
            try (InputStream in = ProcessWarmUp.class.getResourceAsStream(CAPTURE)) {
                if (in == null) {
                    throw new IOException(CAPTURE + " is not in the jar");
                }
                Files.copy(in, capture, StandardCopyOption.REPLACE_EXISTING);
            }
            List<SessionResult> results = List.of();
            for (int i = 0; i < rounds; i++) {
                results = round(capture);
            }
            return results;
        } finally {
            Files.deleteIfExists(capture);
        }
    }

    /** What {@code process --out} does for {@code capture}, written to nowhere. */
    private static List<SessionResult> round(Path capture) throws IOException {
        DrInputs.Loaded loaded = DrInputs.load(List.of(capture), null);
        DrParameters params = DrParameters.defaults();
        List<SessionResult> results = new ArrayList<>();
        List<MapMatcher.Result> fits = new ArrayList<>();
        List<ProcessCommand.Closed> closures = new ArrayList<>();
        for (SessionLines sl : loaded.sessions()) {
            SessionResult r = DeadReckoning.prepareAndReconstruct(sl, params, ProcessPrefetch.BESIDE);
            ExportTrack track = ExportTrack.of("warm-up", Instant.EPOCH, r.trajectory(), null);
            ExportFormat.CSV.write(track, OutputStream.nullOutputStream());
            ExportFormat.GEOJSON.write(track, OutputStream.nullOutputStream());
            results.add(r);
            fits.add(null);
            closures.add(null);
        }
        ObjectNode summary = ProcessCommand.summary(loaded, params, results, fits, closures);
        for (SessionResult r : results) {
            DisturbanceJson.line(r.disturbances()); // process prints one line per session
        }
        PrettyJson.write(OutputStream.nullOutputStream(), summary);
        return results;
    }
}
