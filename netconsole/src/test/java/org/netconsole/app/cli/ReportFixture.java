package org.netconsole.app.cli;

import java.nio.file.Path;

/** Field-test reports written by `process --report`, for the report's checks in other packages. */
public final class ReportFixture {
    private ReportFixture() {}

    /**
     * Four reports: a simulated stadium lap over the stadium map with control points fitted, the same with the loop
     * closed over no map, a harsh lap with the Listener's recording compared, a building walk past steel.
     */
    public static Path[] reports(Path dir) throws Exception {
        SimulatedLap lap = SimulatedLap.write(dir, 5);
        Path fitted = dir.resolve("fitted.html");
        Path closed = dir.resolve("closed.html");
        Path compared = dir.resolve("compared.html");
        run(
                "process",
                lap.capture().toString(),
                "--report",
                fitted.toString(),
                "--map",
                "stadium",
                "--control-point",
                "0:40,20",
                "--control-point",
                "200:99,93.6");
        run("process", lap.capture().toString(), "--report", closed.toString(), "--close-loop");
        Path[] harsh = harshLapWithListener(dir);
        run(
                "process",
                harsh[0].toString(),
                "--report",
                compared.toString(),
                "--listener",
                harsh[1].toString(),
                "--map",
                "stadium");
        Path steel = dir.resolve("steel.html");
        run("process", buildingPastSteel(dir).toString(), "--report", steel.toString(), "--map", "building");
        return new Path[] {fitted, closed, compared, steel};
    }

    /** A building walk past strong steel (disturbed stretches, some bridged): its RelayMote capture. */
    static Path buildingPastSteel(Path dir) throws Exception {
        var sim = org.netconsole.sim.FieldTest.run(
                org.netconsole.sim.ScenarioSpec.building(),
                3,
                org.netconsole.sim.LossProfile.FIELD,
                org.netconsole.core.wire.Dialect.TINYOS1,
                org.netconsole.sim.MagneticDisturbances.STRONG);
        Path relay = dir.resolve("building-steel.uart");
        java.nio.file.Files.write(relay, sim.relayCapture());
        return relay;
    }

    /** A stadium lap under harsh losses: the RelayMote's capture and the Listener's. */
    static Path[] harshLapWithListener(Path dir) throws Exception {
        var sim = org.netconsole.sim.FieldTest.run(
                org.netconsole.sim.ScenarioSpec.track(1),
                7,
                org.netconsole.sim.LossProfile.HARSH,
                org.netconsole.core.wire.Dialect.TINYOS1);
        Path relay = dir.resolve("harsh-relay.uart");
        Path listener = dir.resolve("harsh-listener.uart");
        java.nio.file.Files.write(relay, sim.relayCapture());
        java.nio.file.Files.write(listener, sim.listenerCapture());
        return new Path[] {relay, listener};
    }

    private static void run(String... args) {
        DrCommandsTest.Run r = DrCommandsTest.run(args);
        if (r.code() != 0) {
            throw new AssertionError("process failed: " + r.err());
        }
    }
}
