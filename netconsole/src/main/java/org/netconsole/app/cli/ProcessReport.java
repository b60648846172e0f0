package org.netconsole.app.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.BiConsumer;
import org.netconsole.app.Version;
import org.netconsole.app.io.CompareReportJson;
import org.netconsole.app.io.OutputFolder;
import org.netconsole.app.report.Digests;
import org.netconsole.app.report.HtmlReport;
import org.netconsole.app.report.NetMoteOrigins;
import org.netconsole.app.report.ReportModel;
import org.netconsole.app.report.SessionClock;
import org.netconsole.app.session.Extrema;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.link.BadInputException;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.compare.Compare;
import org.netconsole.link.compare.CompareReport;
import org.netconsole.link.compare.ReportJson;
import org.netconsole.link.replay.CaptureTimeline;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.MapException;
import org.netconsole.maps.MapLibrary;
import org.netconsole.maps.matching.ClosedWalk;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.MapMatcher;

/**
 * {@code process --report FILE}: the field-test report of the session processed, from what the
 * command computed (the same numbers as summary.json). Collects what reading the inputs shows
 * (per-NetMote origins, the session clock) through a tap on the packets.
 */
final class ProcessReport {
    private static final com.fasterxml.jackson.databind.ObjectMapper JSON =
            new com.fasterxml.jackson.databind.ObjectMapper();
    private final NetMoteOrigins origins = new NetMoteOrigins();
    private final SessionClock clock = new SessionClock();

    private final java.util.Map<Path, Long> captureStart = new java.util.HashMap<>();

    /**
     * Sees every packet read (reader thread = the command's). A raw capture carries no arrival times: its bytes are
     * timed as the GUI's replay times them, at 57600 baud back from the file's modification time.
     */
    BiConsumer<Path, ReceivedPacket> tap() {
        return (file, p) -> {
            if (p.timeMicros() == 0 && p.offset() >= 0) {
                long start = captureStart.computeIfAbsent(file, ProcessReport::captureStartMicros);
                p = new ReceivedPacket(
                        p.offset(),
                        start + CaptureTimeline.durationMicros(p.offset(), CaptureTimeline.BAUD_57600),
                        p.kind(),
                        p.token(),
                        p.packet(),
                        p.message());
            }
            clock.accept(p);
            if (p.message() instanceof Message.Exfil e) {
                origins.add(e);
            }
        };
    }

    private static long captureStartMicros(Path file) {
        try {
            return Files.getLastModifiedTime(file).toMillis() * 1000
                    - CaptureTimeline.durationMicros(Files.size(file), CaptureTimeline.BAUD_57600);
        } catch (IOException e) {
            return 0; // read a moment ago; without its time the session start falls back to the file's
        }
    }

    /** {@code --map ID|FILE.map.json}: a map of the library (bundled or ~/.netconsole/maps) or a sidecar file. */
    static GeoMap loadMap(String map) {
        try {
            return map.endsWith(".json")
                    ? MapLibrary.loadFile(Path.of(map))
                    : new MapLibrary(MapLibrary.defaultUserDir()).load(map);
        } catch (MapException e) {
            throw new Cli.UserException("--map: " + e.getMessage());
        }
    }

    /**
     * @param before   the knobs before a fit (null without control points)
     * @param closed   the loop closure (null when open): closed walk, misclosure, distance
     * @param warnings the warnings printed for this session
     */
    ReportModel model(
            List<Path> inputs,
            SessionResult r,
            TrajectoryParams before,
            ProcessCommand.Closed closed,
            MapMatcher.Result fit,
            DetectorSettings detector,
            GeoMap map,
            List<String> warnings,
            String commandLine)
            throws IOException {
        List<ReportModel.Capture> captures = new ArrayList<>();
        for (Path p : inputs) {
            captures.add(new ReportModel.Capture(p.toString(), Files.size(p), Digests.sha256(p)));
        }
        var session = r.session();
        var start = clock.start(session.key(), session.lines().header())
                .orElse(new SessionClock.Start(
                        Files.getLastModifiedTime(inputs.get(0)).toInstant(),
                        "capture file last modified: the capture holds no wall clock"));
        var id = new ReportModel.Identity(
                session.key(),
                start.time(),
                start.basis(),
                captures,
                Digests.lines(session.lines()),
                Version.describe(),
                Instant.now(),
                commandLine);
        ClosedWalk closure = closed == null
                ? null
                : new ClosedWalk(
                        closed.trajectory(),
                        new LocalPoint(r.trajectory().endEast(), r.trajectory().endNorth()),
                        closed.misclosure(),
                        closed.spanM());
        ReportModel.Fit f = null;
        if (fit != null) {
            List<ControlPoint> points = new ArrayList<>();
            double[] res = new double[fit.residuals().size()];
            for (int i = 0; i < res.length; i++) {
                points.add(fit.residuals().get(i).point());
                res[i] = fit.residuals().get(i).errorM();
            }
            f = new ReportModel.Fit(
                    fit.mode().name().toLowerCase(Locale.ROOT), points, res, fit.rmsM(), fit.redundancy(), before);
        }
        return new ReportModel(
                id,
                session,
                Extrema.of(session),
                r.params(),
                r.calibrationNote(),
                detector,
                r.trajectory(),
                closure,
                f,
                origins.rows(session.lines()),
                map,
                null,
                r.disturbances(),
                warnings);
    }

    /**
     * The report with the Listener's compare of {@code listenerCapture} against {@code relayCapture} (the Listener's
     * own code, docs/LISTENER.md), its session read through the compare's documented JSON as the GUI reads it.
     */
    static ReportModel withListener(ReportModel m, Path listenerCapture, Path relayCapture) throws IOException {
        CompareReport c;
        try {
            c = Compare.standard().run(listenerCapture, relayCapture);
        } catch (BadInputException e) {
            throw new Cli.UserException("--listener: " + e.getMessage());
        }
        CompareReportJson.Report r = CompareReportJson.report(JSON.readTree(ReportJson.toJson(c)));
        SessionKey key = m.identity().key();
        CompareReportJson.Session s = r.sessions().stream()
                .filter(x -> x.navmote() == key.navmote() && x.session() == key.session())
                .findFirst()
                .orElse(null);
        return m.withListener(new ReportModel.Listener(r.listener(), r.relay(), s));
    }

    /**
     * Writes the report as process writes its other outputs (aside, synced, renamed: a reader never sees half a
     * report); one that cannot be written is one line naming the file, exit {@link Cli#EXIT_WRITE_FAILED}.
     */
    static void write(Path file, ReportModel m) {
        try {
            OutputFolder.writeFile(file, o -> {
                java.io.Writer w = new java.io.OutputStreamWriter(o, java.nio.charset.StandardCharsets.UTF_8);
                HtmlReport.write(m, w);
                w.flush();
            });
        } catch (OutputFolder.WriteException e) {
            throw new Cli.UserException("--report: " + e.getMessage(), Cli.EXIT_WRITE_FAILED);
        }
    }
}
