package org.netconsole.app.gui;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.InterruptedIOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import javax.imageio.ImageIO;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JMenuItem;
import javax.swing.JPopupMenu;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.SessionSummary;
import org.netconsole.app.report.HtmlReport;
import org.netconsole.app.report.SessionClock;
import org.netconsole.app.report.SessionReports;
import org.netconsole.app.session.ExportSettings;
import org.netconsole.app.session.Format;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.SessionCommand;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.app.session.Settings;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.maps.export.ExportFormat;
import org.netconsole.maps.export.ExportTrack;

/**
 * Exports of the walk shown (closed when the loop is closed): CSV, GeoJSON, GPX and KML (these two
 * over a georeferenced map only), a PNG of the view, and the field-test report (HTML, also File >
 * Export report), one action each, behind the Trajectory tab's Export button. What they need is taken
 * on the EDT (the analysis' arrays are the EDT's); the file is written in a background task that Cancel
 * stops, leaving no partial file. EDT only.
 */
final class ExportPresenter {
    private final Map<ExportFormat, UiAction> formats = new EnumMap<>(ExportFormat.class);
    private final UiAction png;
    /** File > Export report and the Export menu's last item: the session's field-test report. */
    final UiAction report;

    private final Supplier<AppController.SourceInfo> source;
    private final Supplier<org.netconsole.app.io.CompareReportJson.Report> compare;
    private final JButton button = new JButton("Export \u25BE");
    private final SessionDocument doc;
    private final Settings settings;
    private final Supplier<SessionAnalysis> analysis;
    private final Supplier<ModelSnapshot> snapshot;
    private final TrajectoryView trajectory;
    private final StatusBar status;
    private final TaskStrip tasks;
    private final Component parent;

    ExportPresenter(
            SessionDocument doc,
            Settings settings,
            Supplier<SessionAnalysis> analysis,
            Supplier<ModelSnapshot> snapshot,
            Supplier<AppController.SourceInfo> source,
            Supplier<org.netconsole.app.io.CompareReportJson.Report> compare,
            TrajectoryView trajectory,
            StatusBar status,
            TaskStrip tasks,
            Component parent) {
        this.doc = doc;
        this.settings = settings;
        this.analysis = analysis;
        this.snapshot = snapshot;
        this.source = source;
        this.compare = compare;
        this.trajectory = trajectory;
        this.status = status;
        this.tasks = tasks;
        this.parent = parent;
        for (ExportFormat f : ExportFormat.values()) {
            formats.put(f, UiAction.of(label(f) + " (." + f.extension() + ")", () -> exportTrack(f)));
        }
        png = UiAction.of("PNG of the view (.png)", this::exportPng);
        report = UiAction.of("Field-test report (.html)...", this::exportReport)
                .tip(
                        "one HTML file: the walk over the map, the paper's plots, reassembly per NetMote, calibration, knobs,"
                                + " fit and loop closure");
        button.setName("export");
        button.addActionListener(e -> menu().show(button, 0, button.getHeight())); // EDT
        doc.apply(new SessionCommand.SetExport(doc.export(), new ExportSettings(settings.exportFolder())));
    }

    /** A format as people write it: CSV, GeoJSON, GPX, KML. */
    static String label(ExportFormat f) {
        return f == ExportFormat.GEOJSON ? "GeoJSON" : f.name();
    }

    JButton button() {
        return button;
    }

    private JPopupMenu menu() {
        boolean geo =
                trajectory.map() != null && trajectory.map().map().definition().hasAnchor();
        JPopupMenu menu = new JPopupMenu();
        for (Map.Entry<ExportFormat, UiAction> e : formats.entrySet()) {
            boolean needs = e.getKey().needsAnchor();
            e.getValue().setEnabled(analysis.get() != null && (!needs || geo));
            e.getValue().tip(needs && !geo ? "needs a georeferenced map (one with a lat/lon anchor)" : null);
            menu.add(new JMenuItem(e.getValue()));
        }
        menu.add(new JMenuItem(png));
        menu.addSeparator();
        report.setEnabled(analysis.get() != null);
        menu.add(new JMenuItem(report));
        return menu;
    }

    private Path chooseSaveFile(String suggested) {
        Path folder = doc.export().folder();
        JFileChooser fc = new JFileChooser(folder == null ? null : folder.toFile());
        fc.setSelectedFile(
                folder == null
                        ? new java.io.File(suggested)
                        : folder.resolve(suggested).toFile());
        return fc.showSaveDialog(parent) == JFileChooser.APPROVE_OPTION
                ? fc.getSelectedFile().toPath()
                : null;
    }

    private void exportTrack(ExportFormat f) {
        SessionAnalysis a = analysis.get();
        if (a == null) {
            return;
        }
        Path file = chooseSaveFile(doc.export().fileName(a.key().label(), f.extension()));
        if (file != null) {
            ExportTrack track = exportTrack();
            write("Exporting " + file.getFileName(), file, (out, p) -> f.write(track, out));
        }
    }

    private void exportPng() {
        Path file = chooseSaveFile("trajectory.png");
        if (file != null) {
            BufferedImage img = trajectory.image(); // painted on the EDT, written off it
            write("Saving " + file.getFileName(), file, (out, p) -> {
                if (!ImageIO.write(img, "png", out)) {
                    throw new IOException("no PNG writer");
                }
            });
        }
    }

    private void exportReport() {
        SessionAnalysis a = analysis.get();
        if (a == null) {
            status.setMessage("no session to report on: select one in the Sessions list");
            return;
        }
        Path file = chooseSaveFile(doc.export().fileName(a.key().label() + "-report", "html"));
        if (file != null) {
            exportReport(file);
        }
    }

    /**
     * Writes the field-test report of the session shown, as the operator left it (knobs, loop closure, control
     * points, map; the Listener's compare when one was opened in the Data view), to {@code file} in a background
     * task with progress. EDT only.
     */
    void exportReport(Path file) {
        SessionAnalysis a = analysis.get();
        AppController.SourceInfo src = source.get();
        List<Path> captures = new ArrayList<>();
        if (src.replay() != null) {
            src.replay().timeline().file().ifPresent(captures::add);
        }
        if (src.recordingFolder() != null) {
            captures.add(src.recordingFolder().resolve("capture.uart"));
        }
        List<org.netconsole.app.model.PacketRecord> log = snapshot.get().packets(); // an O(1) view, read off the EDT
        Iterable<org.netconsole.core.msg.Message> messages = () ->
                log.stream().map(org.netconsole.app.model.PacketRecord::message).iterator();
        var request = new SessionReports(
                a.prepared(),
                a.extrema(),
                DetectorSettings.DEFAULTS,
                a.params(doc.knobs()),
                a.calibrationNote(),
                doc.knobs().loopClosed(),
                doc.controlPoints(),
                trajectory.map() == null ? null : trajectory.map().map(),
                messages,
                captures,
                sessionStartAndBasis(a.key()),
                "NetConsole GUI, File > Export report (source: " + src.description() + ")",
                compare.get());
        write("Writing report " + file.getFileName(), file, (out, p) -> {
            p.percent(10);
            var model = request.model();
            p.percent(40);
            var w = new java.io.OutputStreamWriter(out, java.nio.charset.StandardCharsets.UTF_8);
            HtmlReport.write(model, w);
            w.flush();
            p.percent(100);
        });
    }

    /** What a task writes into the file; {@code p} takes its progress. */
    @FunctionalInterface
    private interface Writer {
        void write(OutputStream out, BackgroundTask.Progress p) throws IOException;
    }

    private void write(String title, Path file, Writer w) {
        new BackgroundTask<Path>(title, p -> {
                    try (OutputStream out = new CancellableStream(Files.newOutputStream(file), p)) {
                        w.write(out, p);
                    } catch (IOException | RuntimeException e) {
                        Files.deleteIfExists(file); // no half-written file
                        throw e;
                    }
                    return file;
                })
                .onSuccess(f -> {
                    status.info("exported " + f);
                    Path folder = f.toAbsolutePath().getParent();
                    doc.apply(new SessionCommand.SetExport(doc.export(), new ExportSettings(folder)));
                    settings.setExportFolder(folder);
                })
                .onFailure(e -> status.error("export failed: " + e.getMessage()))
                .onCancel(() -> status.setMessage("export of " + file.getFileName() + " cancelled"))
                .start(tasks);
    }

    /** Stops a write once the task is cancelled (the interrupt alone does not stop a plain stream). */
    private static final class CancellableStream extends FilterOutputStream {
        private final BackgroundTask.Progress progress;

        CancellableStream(OutputStream out, BackgroundTask.Progress progress) {
            super(out);
            this.progress = progress;
        }

        @Override
        public void write(byte[] b, int off, int len) throws IOException {
            if (progress.cancelled()) {
                throw new InterruptedIOException("cancelled");
            }
            out.write(b, off, len);
        }

        @Override
        public void write(int b) throws IOException {
            write(new byte[] {(byte) b}, 0, 1);
        }
    }

    /**
     * The current trajectory as the maps module exports it, timed from the session start: the walk shown,
     * so closed when the loop is closed, with its magnetic disturbance flags. EDT only.
     */
    ExportTrack exportTrack() {
        SessionAnalysis a = analysis.get();
        var anchor =
                trajectory.map() != null ? trajectory.map().map().definition().anchor() : null;
        return ExportTrack.of(
                        "NavMote " + Format.session(a.key()),
                        sessionStart(a.key()),
                        a.walk(doc.knobs()).shown(),
                        anchor)
                .detached(); // the walk's buffer is the next knob move's; the file is written off the EDT
    }

    /**
     * Wall-clock start of a session: its header's global start time moved by the network's global
     * clock offset (from telemetry); without either, the arrival of its first line.
     */
    Instant sessionStart(SessionKey key) {
        return sessionStartAndBasis(key).time();
    }

    private SessionClock.Start sessionStartAndBasis(SessionKey key) {
        ModelSnapshot snap = snapshot.get();
        SessionSummary s = snap.session(key);
        if (s != null && s.header() != null && snap.network().hasGlobalOffset()) {
            return new SessionClock.Start(
                    Instant.EPOCH.plus(
                            s.header().sessionStartGlobalMs() * 1000
                                    + snap.network().globalOffsetMicros(),
                            ChronoUnit.MICROS),
                    "session header on the network clock, offset from telemetry");
        }
        long first = s != null && s.firstMicros() > 0 ? s.firstMicros() : snap.nowMicros();
        return new SessionClock.Start(Instant.EPOCH.plus(first, ChronoUnit.MICROS), "arrival of its first line");
    }
}
