package org.netconsole.app.report;

import java.time.Instant;
import java.util.List;
import org.netconsole.app.io.CompareReportJson;
import org.netconsole.app.session.Extrema;
import org.netconsole.core.disturbance.DisturbanceReport;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.matching.ClosedWalk;
import org.netconsole.maps.matching.ControlPoint;

/**
 * Everything a field-test report shows of one NavMote session, as `process --report` and the GUI's
 * File > Export report assemble it; immutable once built (its trajectories are not written to again).
 *
 * @param identity        which session, from what, when, by which software
 * @param session         the prepared session: reassembly report, steps, stops, calibration walk, field samples
 * @param extrema         the candidate extrema and which were accepted (Figs. 9-10)
 * @param params          the knobs the walk was drawn with (K, declination, rotation, start, calibration)
 * @param calibrationNote how the compass calibration was obtained
 * @param detector        the step detector's settings
 * @param walk            the dead-reckoning walk for {@code params} (the plots show its steps)
 * @param closure         the loop closure applied to {@code walk}, or null when the loop is open
 * @param fit             the control points and their residuals, or null when there are none
 * @param netMotes        per NetMote, what reached the PC from its EEPROM
 * @param map             the map drawn under the walk, or null
 * @param listener        the listener comparison of this session, or null when no listener capture was given
 * @param disturbances    the magnetically disturbed stretches of {@code walk} (docs/DEAD_RECKONING.md)
 * @param warnings        plausibility warnings about the knobs or the fit (empty: none)
 */
public record ReportModel(
        Identity identity,
        PreparedSession session,
        Extrema extrema,
        TrajectoryParams params,
        String calibrationNote,
        DetectorSettings detector,
        Trajectory walk,
        ClosedWalk closure,
        Fit fit,
        List<NetMoteOrigins.Row> netMotes,
        GeoMap map,
        Listener listener,
        DisturbanceReport disturbances,
        List<String> warnings) {
    public ReportModel {
        netMotes = List.copyOf(netMotes);
        warnings = List.copyOf(warnings);
    }

    /** The same report with the listener comparison {@code l}. */
    public ReportModel withListener(Listener l) {
        return new ReportModel(
                identity,
                session,
                extrema,
                params,
                calibrationNote,
                detector,
                walk,
                closure,
                fit,
                netMotes,
                map,
                l,
                disturbances,
                warnings);
    }

    /** The walk drawn on the map: closed when the loop is closed. */
    public Trajectory shown() {
        return closure == null ? walk : closure.trajectory();
    }

    /**
     * @param key        NavMote and session
     * @param start      wall-clock start of the session
     * @param startBasis where {@code start} comes from, in words
     * @param captures   the capture files read (empty: a live session with no recording)
     * @param linesSha256 SHA-256 of the session's lines (lineSeq and the 16 line bytes, in order): the same
     *                   for the same data whether read from a capture, a dump or live
     * @param software   the software and its version
     * @param generated  when the report was made
     * @param producedBy how it was made (the command line, or the GUI)
     */
    public record Identity(
            SessionKey key,
            Instant start,
            String startBasis,
            List<Capture> captures,
            String linesSha256,
            String software,
            Instant generated,
            String producedBy) {
        public Identity {
            captures = List.copyOf(captures);
        }
    }

    /** A capture file read: its name as given, its size, and the SHA-256 of its bytes. */
    public record Capture(String name, long bytes, String sha256) {}

    /**
     * Map matching to control points.
     *
     * @param mode       how the fit was made ("start", "start_rotation_k", ...), or null when the knobs were set by
     *                   hand after placing the points (the GUI)
     * @param points     the control points
     * @param residualsM per point, metres from the walk drawn at its time to the point
     * @param rmsM       root mean square of the residuals
     * @param redundancy equations minus unknowns of the fit (-1: not fitted)
     * @param before     the knobs before the fit, or null when not known
     */
    public record Fit(
            String mode,
            List<ControlPoint> points,
            double[] residualsM,
            double rmsM,
            int redundancy,
            TrajectoryParams before) {
        public Fit {
            points = List.copyOf(points);
            residualsM = residualsM.clone();
        }

        /** The residuals of {@code points} against {@code shown} (the walk as drawn). */
        public static Fit of(
                String mode, List<ControlPoint> points, Trajectory shown, int redundancy, TrajectoryParams before) {
            double[] r = new double[points.size()];
            double sum = 0;
            for (int i = 0; i < r.length; i++) {
                ControlPoint cp = points.get(i);
                r[i] = org.netconsole.app.gui.TrajectoryPainter.positionAt(shown, cp.timeS())
                        .distance(cp.position().east(), cp.position().north());
                sum += r[i] * r[i];
            }
            return new Fit(mode, points, r, r.length == 0 ? 0 : Math.sqrt(sum / r.length), redundancy, before);
        }
    }

    /** The Listener's compare of this session (docs/LISTENER.md), with the two recordings it read. */
    public record Listener(
            CompareReportJson.Input listenerInput,
            CompareReportJson.Input relayInput,
            CompareReportJson.Session session) {}
}
