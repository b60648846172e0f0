package org.netconsole.app;

import org.netconsole.core.wire.Dialect;
import org.netconsole.link.replay.CaptureTimeline;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;

/**
 * The bundled demo field test: the simulator's stadium walk (three laps of the 400 m track, paper
 * Fig. 17) with field-like loss, as the RelayMote's UART would have carried it. Generated at start
 * (well under a second), replayed at the line rate like any capture.
 */
public final class Demo {
    /** Fixed, so every newcomer sees the same walk. */
    public static final long SEED = 1;

    public static final int LAPS = 3;
    public static final String NAME = "demo: simulated stadium walk, 3 laps";

    private Demo() {}

    /** Runs the simulator; off the EDT. */
    public static CaptureTimeline timeline(long startMicros) {
        SimulationResult r = FieldTest.run(ScenarioSpec.track(LAPS), SEED, LossProfile.FIELD, Dialect.TINYOS1);
        return new CaptureTimeline(NAME, r.relayCapture(), CaptureTimeline.BAUD_57600, startMicros);
    }
}
