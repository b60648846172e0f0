package org.netconsole.app.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.output.GroundTruth;

/** One simulated stadium lap (field losses) written as a RelayMote capture, and its truth. */
record SimulatedLap(Path capture, GroundTruth truth) {
    static SimulatedLap write(Path dir, long seed) throws IOException {
        var sim = FieldTest.run(ScenarioSpec.track(1), seed, LossProfile.FIELD, Dialect.TINYOS1);
        Path cap = dir.resolve("track.uart");
        Files.write(cap, sim.relayCapture());
        return new SimulatedLap(cap, sim.truth());
    }

    /** The session's output file name without extension, as process writes it. */
    String label() {
        return String.format("%04x-%d", truth.navmote(), truth.session());
    }
}
