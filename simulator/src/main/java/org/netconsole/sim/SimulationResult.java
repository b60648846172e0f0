package org.netconsole.sim;

import java.io.IOException;
import java.nio.file.Path;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.output.OutputFiles;

/**
 * One simulated field test: the RelayMote UART capture, the Listener UART capture and the truth.
 * The arrays are the caller's to keep (fresh copies).
 */
public record SimulationResult(byte[] relayCapture, byte[] listenerCapture, GroundTruth truth) {

    /** Writes DIR/capture.uart, DIR/listener.uart and DIR/truth.json. */
    public void writeTo(Path dir) throws IOException {
        OutputFiles.write(dir, relayCapture, listenerCapture, truth);
    }
}
