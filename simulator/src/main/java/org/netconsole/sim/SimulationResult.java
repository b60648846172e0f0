package org.netconsole.sim;

import java.io.IOException;
import java.nio.file.Path;
import org.netconsole.sim.output.CaptureTimeline;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.output.OutputFiles;

/**
 * One simulated field test: the RelayMote UART capture, the Listener UART capture, the truth, and
 * when each capture's frames were sent (for replaying at the field test's pace).
 */
public record SimulationResult(
        byte[] relayCapture,
        byte[] listenerCapture,
        GroundTruth truth,
        CaptureTimeline relayTimeline,
        CaptureTimeline listenerTimeline) {

    /** Writes DIR/capture.uart, DIR/listener.uart and DIR/truth.json. */
    public void writeTo(Path dir) throws IOException {
        OutputFiles.write(dir, relayCapture, listenerCapture, truth);
    }
}
