package org.netconsole.app.report;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.app.Version;
import org.netconsole.app.io.CompareReportJson;
import org.netconsole.app.session.Extrema;
import org.netconsole.core.dr.Plausibility;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.msg.Message;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.matching.ClosedWalk;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosureBuffer;

/**
 * The report of the session on screen (File > Export report): the GUI's session as the operator left it
 * (knobs, loop closure, control points, map), read on the EDT into this request, then built on a worker
 * thread. Nothing here touches Swing or the session's reused arrays: the walk is recomputed into its own.
 *
 * @param session        the prepared session (immutable)
 * @param extrema        its candidate extrema and which were accepted
 * @param detector       the detector settings it was prepared with
 * @param params         the knobs as trajectory parameters
 * @param calibrationNote how the compass calibration was obtained
 * @param loopClosed     the operator closed the loop
 * @param points         the control points placed
 * @param map            the map shown, or null
 * @param messages       the messages received so far (an immutable view), for the per-NetMote origins
 * @param captures       the files the data was read from or is recorded in (empty: none)
 * @param start          wall-clock start of the session and where it comes from
 * @param producedBy     how the report was asked for
 * @param compare        the Listener's compare report opened in the Data view, or null
 */
public record SessionReports(
        PreparedSession session,
        Extrema extrema,
        DetectorSettings detector,
        TrajectoryParams params,
        String calibrationNote,
        boolean loopClosed,
        List<ControlPoint> points,
        GeoMap map,
        Iterable<? extends Message> messages,
        List<Path> captures,
        SessionClock.Start start,
        String producedBy,
        CompareReportJson.Report compare) {
    public SessionReports {
        points = List.copyOf(points);
        captures = List.copyOf(captures);
    }

    /** Builds the report's model; on a worker thread (digests the capture files). */
    public ReportModel model() throws IOException {
        Trajectory walk = session.trajectory(params);
        ClosedWalk closure = loopClosed && walk.count() > 0
                ? new LoopClosureBuffer().close(walk, LoopClosureBuffer.wholeWalk(walk))
                : null;
        Trajectory shown = closure == null ? walk : closure.trajectory();
        ReportModel.Fit fit = points.isEmpty() ? null : ReportModel.Fit.of(null, points, shown, -1, null);
        NetMoteOrigins origins = new NetMoteOrigins();
        for (Message m : messages) {
            if (m instanceof Message.Exfil e
                    && e.navmote() == session.key().navmote()
                    && e.session() == session.key().session()) {
                origins.add(e);
            }
        }
        List<ReportModel.Capture> files = new ArrayList<>();
        for (Path p : captures) {
            if (Files.isRegularFile(p)) {
                files.add(new ReportModel.Capture(p.toString(), Files.size(p), Digests.sha256(p)));
            }
        }
        List<String> warnings = new ArrayList<>();
        Plausibility.k(params.k()).ifPresent(f -> warnings.add(f.message()));
        if (shown.count() > 0) {
            Plausibility.meanStepLength(shown.distanceM() / shown.count())
                    .ifPresent(f -> warnings.add("the walk has " + f.message() + " (check K)"));
        }
        var id = new ReportModel.Identity(
                session.key(),
                start.time(),
                start.basis(),
                files,
                Digests.lines(session.lines()),
                Version.describe(),
                Instant.now(),
                producedBy);
        ReportModel.Listener listener = null;
        if (compare != null) {
            var key = session.key();
            listener = new ReportModel.Listener(
                    compare.listener(),
                    compare.relay(),
                    compare.sessions().stream()
                            .filter(x -> x.navmote() == key.navmote() && x.session() == key.session())
                            .findFirst()
                            .orElse(null));
        }
        return new ReportModel(
                id,
                session,
                extrema,
                params,
                calibrationNote,
                detector,
                walk,
                closure,
                fit,
                origins.rows(session.lines()),
                map,
                listener,
                session.table().disturbances(params),
                warnings);
    }
}
