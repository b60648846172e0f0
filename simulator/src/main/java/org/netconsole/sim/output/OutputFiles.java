package org.netconsole.sim.output;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/** Writes a simulation to DIR/capture.uart, DIR/listener.uart and DIR/truth.json. */
public final class OutputFiles {
    public static final String RELAY_CAPTURE = "capture.uart";
    public static final String LISTENER_CAPTURE = "listener.uart";
    public static final String TRUTH = "truth.json";

    private OutputFiles() {}

    public static void write(Path dir, byte[] relayCapture, byte[] listenerCapture, GroundTruth truth)
            throws IOException {
        Files.createDirectories(dir);
        Files.write(dir.resolve(RELAY_CAPTURE), relayCapture);
        Files.write(dir.resolve(LISTENER_CAPTURE), listenerCapture);
        Files.write(dir.resolve(TRUTH), TruthJson.toBytes(truth));
    }
}
