package org.netconsole.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.Callable;
import org.netconsole.app.io.OutputFolder;
import org.netconsole.core.disturbance.DisturbanceReport;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.Plausibility;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.reassembly.Conflict;
import org.netconsole.core.reassembly.ReassemblyReport;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.RejectReason;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.ControlPointArg;
import org.netconsole.link.cli.types.InputFile;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.cli.types.SessionId;
import org.netconsole.link.cli.types.TrajectoryFormat;
import org.netconsole.link.dump.PacketInput;
import org.netconsole.link.record.RecordingGap;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.export.ExportFormat;
import org.netconsole.maps.export.ExportTrack;
import org.netconsole.maps.matching.ClosedWalk;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.LoopClosureBuffer;
import org.netconsole.maps.matching.MapMatcher;
import org.netconsole.maps.matching.Trajectories;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code process CAPTURE... --out DIR}: headless reconstruction of every NavMote session in the inputs. */
@Command(
        name = "process",
        mixinStandardHelpOptions = true,
        description = {
            "Reconstructs the trajectory of every NavMote session in captures or dumps.",
            "Writes DIR/<navmote>-<session>.csv (the start, then one row per step), .geojson (local metres) and DIR/summary.json,",
            "and with --report a self-contained HTML field-test report of the session.",
            "Knobs out of range are refused; unusual K, mean steps and fits are warned about on stderr.",
            "Steps whose magnetic field departs from the session's are flagged (disturbed) and short straight",
            "stretches of them bridged (--no-bridge to keep their compass headings)."
        })
public final class ProcessCommand implements Callable<Integer> {
    static final String SUMMARY = "summary.json";

    /**
     * The summary's mapper, made on first use: making it loads some 400 classes, which {@link #call} has another
     * thread do while this one reads the capture.
     */
    /** The mapper of summary.json's gaps and of trees {@link PrettyJson} does not write: made on first use only. */
    static final class Json {
        static final ObjectMapper MAPPER = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

        private Json() {}
    }

    /** The summary's nodes: the mapper's own factory, without making the mapper ({@link PrettyJson} says why). */
    static ObjectNode objectNode() {
        return JsonNodeFactory.instance.objectNode();
    }

    @Parameters(arity = "1..*", paramLabel = "CAPTURE", description = "capture file(s) or JSON Lines dumps")
    List<Path> inputs;

    @Option(
            names = "--out",
            paramLabel = "DIR",
            description = "output directory (created if missing); needed unless --report is given")
    Path out;

    @Option(
            names = "--report",
            paramLabel = "FILE.html",
            description = {
                "write the field-test report: one HTML file with the walk over the map, the paper's plots,",
                "the reassembly per NetMote, calibration, knobs, fit and loop closure (one session: --session",
                "when the input has several)"
            })
    Path report;

    @Option(
            names = "--listener",
            paramLabel = "LISTENER_CAPTURE",
            converter = InputFile.Converter.class,
            description = {
                "with --report: the Listener's recording of the dump (capture or JSON Lines), compared with the",
                "one CAPTURE as the Listener's compare does (downloaded, received, missing, per NetMote)"
            })
    Path listener;

    @Option(
            names = "--map",
            paramLabel = "ID|FILE.map.json",
            description =
                    "the map the report draws the walk on: a bundled or user map id (stadium, building, test-area) or a sidecar")
    String map;

    @Option(
            names = "--format",
            split = ",",
            paramLabel = "csv,geojson",
            converter = TrajectoryFormat.Converter.class,
            description = "trajectory files to write (default csv,geojson)")
    List<TrajectoryFormat> formats = List.of(TrajectoryFormat.CSV, TrajectoryFormat.GEOJSON);

    @Mixin
    DrOptions dr;

    @Option(
            names = "--control-point",
            paramLabel = "T:E,N",
            converter = ControlPointArg.Converter.class,
            description = {
                "map matching: the subject certainly was at E,N (metres) at T (s since the session started);",
                "repeat: one point moves the start, two or more fit start, K and rotation (Umeyama). Needs one",
                "session (--session when the input has several); fitted knobs and residuals go to summary.json;",
                "T must fall inside the session, and a fit that moves K by more than 20 %% or the rotation by",
                "more than 30 deg is warned about on stderr"
            })
    List<ControlPointArg> controlPoints = List.of();

    @Option(
            names = "--close-loop",
            description = {
                "map matching: the walk ended where it started. The",
                "misclosure (end minus start) is removed along the",
                "walk in proportion to the distance walked (compass",
                "rule), in every session processed; the CSV/GeoJSON",
                "are the closed walk, summary.json has the misclosure.",
                "With --control-point: closed first, then the knobs",
                "are fitted to the closed walk"
            })
    boolean closeLoop;

    @Option(
            names = "--session",
            paramLabel = "NAVMOTE-SESSION",
            converter = SessionId.Converter.class,
            description = "process only this session (as in the output file names, e.g. 8001-1)")
    SessionId session;

    @Spec
    CommandSpec spec;

    /** The warnings printed, for the report. */
    private final List<String> warnings = new ArrayList<>();

    /** The plain run's work begun at the jar's entry ({@link ProcessPrefetch#handTo}); null: none. */
    ProcessPrefetch prefetch;

    /** Standard output and error when run without picocli ({@link PlainProcess}); null: the command line's. */
    PrintWriter plainOut;

    PrintWriter plainErr;

    @Override
    public Integer call() throws IOException {
        InputFile.checkAll(inputs);
        if (out == null && report == null) {
            throw new Cli.UserException("nothing to write: give --out DIR, --report FILE.html or both");
        }
        if (listener != null && (report == null || inputs.size() != 1)) {
            throw new Cli.UserException(
                    "--listener: compares the Listener's recording with one RelayMote CAPTURE for the"
                            + " report: give --report and one CAPTURE");
        }
        org.netconsole.maps.GeoMap reportMap = map == null ? null : ProcessReport.loadMap(map);
        ProcessReport reporter = report == null ? null : new ProcessReport();
        Set<TrajectoryFormat> fmt = EnumSet.copyOf(formats);
        // the plain form (PlainProcess) has no knobs: the defaults, as the prefetch's own object
        DrParameters params = plainOut != null && prefetch != null ? prefetch.params() : dr.parameters();
        PrintWriter err = stderr();
        for (String w : dr.warnings()) {
            warn(w);
        }
        // taken ahead only without a report's tap (and a progress bar: ProcessPrefetch.start)
        if (reporter == null && prefetch != null) {
            prefetch.expect(params); // the knobs compared while the thread still works
        }
        DrInputs.Loaded ahead = reporter == null && prefetch != null ? prefetch.loaded(inputs) : null;
        DrInputs.Loaded loaded = ahead != null
                ? ahead
                : DrInputs.load(inputs, Terminal.progressTo(err), reporter == null ? null : reporter.tap());
        for (int i = 0; i < loaded.paths().size(); i++) {
            for (RecordingGap g : loaded.summaries().get(i).gaps()) {
                String gap = loaded.paths().get(i) + ": RECORDING GAP: " + g.describe()
                        + "; lines in it were received but not recorded";
                err.println("process: " + gap);
                warnings.add(gap);
            }
        }
        Instant t0 = Files.getLastModifiedTime(inputs.get(0)).toInstant();
        List<ControlPoint> cps = ControlPoints.of(controlPoints);
        List<SessionLines> sessions = loaded.sessions();
        if (session != null || !cps.isEmpty() || report != null) {
            sessions = List.of(SessionOption.pick(session, sessions));
        }
        List<SessionResult> results = new ArrayList<>();
        List<MapMatcher.Result> fits = new ArrayList<>();
        List<Closed> closures = new ArrayList<>();
        List<TrajectoryParams> befores = new ArrayList<>();
        ProcessPrefetch pre = ahead != null && sessions == ahead.sessions() ? prefetch : null; // by all sessions
        // all sessions first, so a session that cannot be closed stops the run before any file is written
        for (int i = 0; i < sessions.size(); i++) {
            SessionLines sl = sessions.get(i);
            PreparedSession prepared = !dr.inclination.given()
                    ? ProcessPrefetch.prepare(pre, i, sl, params)
                    : DeadReckoning.prepare(sl, params.detector(), params.k(), dr.inclinationDeg());
            // dr-core reads a rate no NavMote samples at as the usual one: say so, it is a corrupted header
            Plausibility.headerRate(prepared).ifPresent(f -> warn(sl.key().label() + ": " + f.message()));
            ControlPoints.checkInside(cps, prepared);
            SessionResult r = ProcessPrefetch.reconstruct(pre, i, prepared, params);
            LoopClosure lc = null;
            if (closeLoop) {
                if (r.trajectory().count() == 0) {
                    throw new Cli.UserException(
                            "--close-loop: session " + sl.key().label()
                                    + " has no steps, there is no walk to close"
                                    + (sessions.size() > 1 ? " (pick the sessions to close with --session)" : ""));
                }
                lc = LoopClosure.wholeWalk(Trajectories.steps(r.trajectory()));
            }
            MapMatcher.Result fit = null;
            if (!cps.isEmpty()) {
                try {
                    fit = MapMatcher.fit(r.trajectory(), cps, lc);
                } catch (IllegalArgumentException e) {
                    throw new Cli.UserException("--control-point: " + e.getMessage());
                }
                TrajectoryParams fitted = fit.correction().applyTo(r.params());
                String label = sl.key().label();
                TrajectoryParams before = r.params();
                befores.add(before);
                Plausibility.fit(before.k(), fitted.k(), before.rotationDeg(), fitted.rotationDeg())
                        .ifPresent(f -> warn(label + ": " + f.message()));
                r = new SessionResult(r.session(), fitted, r.session().trajectory(fitted), r.calibrationNote());
            }
            // the closure is applied after the knobs (it commutes with them): on the re-run it removes the
            // misclosure the fit reports
            closures.add(lc == null ? null : Closed.of(r.trajectory(), lc));
            results.add(r);
            fits.add(fit);
            if (fit == null) {
                befores.add(null);
            }
        }
        List<DisturbanceReport> disturbances =
                results.stream().map(SessionResult::disturbances).toList();
        List<String> others = List.of();
        try {
            // no reader ever sees half a file: each is written aside and renamed, summary.json last
            OutputFolder folder = out == null ? null : new OutputFolder(out, SUMMARY);
            List<OutputFolder.Entry> files = new ArrayList<>();
            for (int i = 0; i < sessions.size(); i++) {
                String base = sessions.get(i).key().label();
                Trajectory t = closures.get(i) == null
                        ? results.get(i).trajectory()
                        : closures.get(i).trajectory();
                warnSteps(base, t, fits.get(i) != null);
                if (folder == null) {
                    continue;
                }
                // the GUI's export writers: one layout per format (docs/MAPS.md, "Trajectory files")
                ExportTrack track = ExportTrack.of("NavMote " + base, t0, t, null);
                if (fmt.contains(TrajectoryFormat.CSV)) {
                    files.add(new OutputFolder.Entry(base + ".csv", o -> ExportFormat.CSV.write(track, o)));
                }
                if (fmt.contains(TrajectoryFormat.GEOJSON)) {
                    files.add(new OutputFolder.Entry(base + ".geojson", o -> ExportFormat.GEOJSON.write(track, o)));
                }
            }
            if (folder != null) {
                OutputFolder.Writes writes = folder.start(files);
                // summary.json but for its file lists built and rendered here while the files are written beside
                ObjectNode summary;
                PrettyJson.Head head;
                try {
                    summary = summary(loaded, params, results, fits, closures);
                    if (dr.inclination.given()) {
                        ((ObjectNode) summary.get("parameters")).put("inclination_deg", dr.inclinationDeg());
                    }
                    head = PrettyJson.head(summary);
                } finally {
                    writes.await(); // no write left running, whatever happened here
                }
                others = folder.others();
                ObjectNode lists = objectNode();
                lists.putPOJO("files", folder.written());
                lists.putPOJO("other_files", others);
                folder.writeRecord(o -> PrettyJson.write(o, head, summary, lists));
            }
        } catch (OutputFolder.WriteException e) {
            throw new Cli.UserException(
                    e.getMessage() + "; " + out + " holds no complete run (no " + SUMMARY + ")", Cli.EXIT_WRITE_FAILED);
        }
        if (!others.isEmpty()) {
            err.println("process: " + out + ": " + others.size() + " file" + (others.size() == 1 ? "" : "s")
                    + " from an earlier run kept, not part of this one: " + String.join(", ", others));
        }
        if (reporter != null) {
            var model = reporter.model(
                    inputs,
                    results.get(0),
                    befores.get(0),
                    closures.get(0),
                    fits.get(0),
                    params.detector(),
                    reportMap,
                    warnings,
                    "netconsole "
                            + String.join(
                                    " ", spec.commandLine().getParseResult().originalArgs()));
            if (listener != null) {
                model = ProcessReport.withListener(model, listener, inputs.get(0));
            }
            ProcessReport.write(report, model);
        }
        PrintWriter o = plainOut != null ? plainOut : spec.commandLine().getOut();
        for (int i = 0; i < results.size(); i++) {
            SessionResult r = results.get(i);
            Trajectory t = r.trajectory();
            int implausible = r.session().implausibleLines().size();
            o.println(String.format(
                    Locale.ROOT,
                    "%s: %s (%d interpolated), %.1f m, %.1f%% lines lost%s, calibration %s",
                    r.session().key().label(),
                    Plural.of(t.count(), "step"),
                    t.interpolatedCount(),
                    t.distanceM(),
                    100 * r.session().report().shareLost(),
                    implausible == 0
                            ? ""
                            : String.format(Locale.ROOT, " (+%d implausible, taken as lost)", implausible),
                    r.calibration().method()));
            o.println(DisturbanceJson.line(disturbances.get(i), r.calibration()));
            Closed c = closures.get(i);
            if (c != null) {
                o.println(String.format(
                        Locale.ROOT,
                        "  loop closed: misclosure %.2f m (east %.2f, north %.2f), %.2f%% of" + " %.1f m walked",
                        c.misclosureM(),
                        c.misclosure().east(),
                        c.misclosure().north(),
                        c.misclosurePct(),
                        c.spanM()));
            }
            MapMatcher.Result f = fits.get(i);
            if (f != null) {
                o.println(String.format(
                        Locale.ROOT,
                        "  fitted to %s: start %.2f,%.2f, K %.4f, rotation %.2f deg," + " residual RMS %.2f m",
                        Plural.of(f.residuals().size(), "control point"),
                        r.params().startEast(),
                        r.params().startNorth(),
                        r.params().k(),
                        r.params().rotationDeg(),
                        f.rmsM()));
            }
        }
        o.flush();
        return 0;
    }

    /** The mean step of each written walk against the usual range (a K or a capture that does not fit the walk). */
    private void warnSteps(String label, Trajectory t, boolean fitted) {
        if (t.count() > 0) {
            Plausibility.meanStepLength(t.distanceM() / t.count())
                    .ifPresent(f -> warn(label + ": the walk has " + f.message()
                            + (fitted ? " (check the control points)" : " (check --k)")));
        }
    }

    private void warn(String message) {
        warnings.add(message);
        PrintWriter err = stderr();
        err.println("process: warning: " + message);
        err.flush();
    }

    private PrintWriter stderr() {
        return plainErr != null ? plainErr : spec.commandLine().getErr();
    }

    /**
     * A session's walk after {@code --close-loop}: the closed trajectory and the misclosure removed.
     *
     * @param trajectory the closed walk; each step's heading and length are those of the closed step
     *        vector (previous closed position to this one), so positions stay the sum of the steps
     * @param misclosure reconstructed end minus start, metres east/north, before the closure
     * @param spanM distance walked between start and end before the closure
     */
    record Closed(Trajectory trajectory, LocalPoint misclosure, double spanM) {
        static Closed of(Trajectory t, LoopClosure lc) {
            // a buffer per session: the closed walk's arrays must outlive the next session's closure
            ClosedWalk c = new LoopClosureBuffer().close(t, lc);
            return new Closed(c.trajectory(), c.misclosure(), c.spanM());
        }

        double misclosureM() {
            return Math.hypot(misclosure.east(), misclosure.north());
        }

        double misclosurePct() {
            return spanM > 0 ? 100 * misclosureM() / spanM : 0;
        }
    }

    /** summary.json but for its file lists: the knobs, and per session its lines, steps, fit, closure and disturbances. */
    static ObjectNode summary(
            DrInputs.Loaded loaded,
            DrParameters p,
            List<SessionResult> results,
            List<MapMatcher.Result> fits,
            List<Closed> closures) {
        ObjectNode root = objectNode();
        ArrayNode in = root.putArray("inputs");
        for (int i = 0; i < loaded.paths().size(); i++) {
            PacketInput.Summary s = loaded.summaries().get(i);
            ObjectNode n = in.addObject();
            n.put("path", loaded.paths().get(i).toString());
            n.put("format", s.format().name().toLowerCase(Locale.ROOT));
            n.put("bytes", s.bytes());
            n.put("packets", s.packets());
            n.put("bad_frames", s.frames().badFrames());
            n.put("crc_errors", s.frames().crcErrors());
            n.put("bad_dump_lines", s.badLines());
            ObjectNode why = n.putObject("bad_dump_line_reasons");
            s.badLineReasons().forEach(why::put);
            ArrayNode gaps = n.putArray("recording_gaps");
            for (RecordingGap g : s.gaps()) {
                try {
                    gaps.add(Json.MAPPER.readTree(g.toJsonLine()).get(RecordingGap.KEY));
                } catch (IOException e) {
                    throw new IllegalStateException("a gap's own JSON does not parse", e);
                }
            }
            n.put("malformed_messages", s.malformedMessages());
        }
        ObjectNode par = root.putObject("parameters");
        par.put("k", p.k());
        par.put("declination_deg", p.declinationDeg());
        par.put("rotation_deg", p.rotationDeg());
        if (!Double.isNaN(p.startEast())) {
            par.put("start_east_m", p.startEast());
            par.put("start_north_m", p.startNorth());
        }
        par.put("calibration", p.calibration().mode().name().toLowerCase(Locale.ROOT));
        par.put("calibration_method", p.calibration().method().name().toLowerCase(Locale.ROOT));
        par.put("bridge_disturbances", p.bridge());
        ObjectNode det = par.putObject("detector");
        det.put("min_delta_ms2", p.detector().minDelta());
        det.put("relative_threshold", p.detector().relativeThreshold());
        det.put("min_period_s", p.detector().minPeriodS());
        det.put("period_fraction", p.detector().periodFraction());
        det.put("max_half_step_s", p.detector().maxHalfStepS());
        det.put("stop_min_s", p.detector().stopMinS());
        det.put("stop_factor", p.detector().stopFactor());
        det.put("baseline_window", p.detector().baselineWindow());
        det.put("swing_window", p.detector().swingWindow());
        ArrayNode ss = root.putArray("sessions");
        for (int i = 0; i < results.size(); i++) {
            Closed c = closures.get(i);
            ObjectNode n =
                    sessionJson(results.get(i), c == null ? results.get(i).trajectory() : c.trajectory());
            if (c != null) {
                ObjectNode lc = n.putObject("loop_closure");
                lc.put("from", "start");
                lc.put("to_s", c.trajectory().timeS()[c.trajectory().count() - 1]);
                lc.put("misclosure_m", c.misclosureM());
                lc.put("misclosure_east_m", c.misclosure().east());
                lc.put("misclosure_north_m", c.misclosure().north());
                lc.put("walked_m", c.spanM());
                lc.put("misclosure_pct", c.misclosurePct());
                lc.put("distance_before_m", results.get(i).trajectory().distanceM());
            }
            MapMatcher.Result f = fits.get(i);
            if (f != null) {
                TrajectoryParams tp = results.get(i).params();
                ObjectNode fit = n.putObject("fit");
                fit.put("mode", f.mode().name().toLowerCase(Locale.ROOT));
                fit.put("k", tp.k());
                fit.put("rotation_deg", tp.rotationDeg());
                fit.put("start_east_m", tp.startEast());
                fit.put("start_north_m", tp.startNorth());
                fit.put("residual_rms_m", f.rmsM());
                fit.put("redundancy", f.redundancy());
                ArrayNode res = fit.putArray("residuals");
                for (MapMatcher.Residual r : f.residuals()) {
                    ObjectNode o = res.addObject();
                    o.put("t_s", r.point().timeS());
                    o.put("east_m", r.point().position().east());
                    o.put("north_m", r.point().position().north());
                    o.put("error_m", r.errorM());
                }
            }
            ss.add(n);
        }
        for (int i = 0; i < results.size(); i++) {
            DisturbanceJson.put((ObjectNode) ss.get(i), results.get(i).disturbances(), p.bridge());
        }
        return root;
    }

    /** {@code t}: the walk as written (the reconstruction, or its loop closure). */
    static ObjectNode sessionJson(SessionResult r, Trajectory t) {
        PreparedSession s = r.session();
        ObjectNode n = objectNode();
        n.put("navmote", String.format("0x%04x", s.key().navmote()));
        n.put("session", s.key().session());
        n.put("file", s.key().label());
        n.put("header_received", s.headerReceived());
        n.put("sample_rate_hz", s.sampleRateHz());
        ReassemblyReport rep = s.report();
        ObjectNode ra = n.putObject("reassembly");
        ra.put("copies", rep.copies());
        ra.put("received", rep.received());
        ra.put("expected", rep.expected());
        ra.put("missing", rep.missing());
        ra.put("share_lost", rep.shareLost());
        ra.put("duplicates", rep.duplicates());
        ArrayNode mr = ra.putArray("missing_ranges");
        for (SeqRange g : rep.missingRanges()) {
            mr.addArray().add(g.first()).add(g.last());
        }
        // received, but with values the sensor cannot report: lost lines for steps and gap compensation
        ra.put("implausible", s.implausibleLines().size());
        ArrayNode ip = ra.putArray("implausible_seq");
        s.implausibleLines().forEach(ip::add);
        ArrayNode cf = ra.putArray("conflicts");
        for (Conflict c : rep.conflicts()) {
            ObjectNode o = cf.addObject();
            o.put("seq", c.seq());
            o.put("copies", c.copies());
            o.put("variants", c.variants());
            o.put("kept", c.byMajority() ? "majority" : "first");
        }
        ObjectNode st = n.putObject("steps");
        st.put("total", t.count());
        st.put("received", s.table().receivedSteps());
        st.put("interpolated", t.interpolatedCount());
        st.put("candidate_extrema", s.steps().candidates());
        ObjectNode rej = st.putObject("rejected_extrema");
        for (Map.Entry<RejectReason, Long> e : s.steps().rejected().entrySet()) {
            rej.put(e.getKey().name().toLowerCase(Locale.ROOT), e.getValue());
        }
        n.put("distance_m", t.distanceM());
        n.put("duration_s", t.count() == 0 ? 0 : t.timeS()[t.count() - 1]);
        ArrayNode stops = n.putArray("stops");
        for (Stop stop : s.table().stops()) {
            stops.addArray().add(stop.startS()).add(stop.endS());
        }
        ObjectNode pos = n.putObject("start");
        pos.put("east_m", t.startEast());
        pos.put("north_m", t.startNorth());
        ObjectNode end = n.putObject("end");
        end.put("east_m", t.endEast());
        end.put("north_m", t.endNorth());
        ObjectNode cal = n.putObject("calibration");
        cal.setAll(CalibrationFiles.toJson(r.calibration()));
        cal.put("note", r.calibrationNote());
        s.calibrationSpanS()
                .ifPresent(sp -> cal.putArray("walk_s").add(sp.fromS()).add(sp.toS()));
        return n;
    }
}
