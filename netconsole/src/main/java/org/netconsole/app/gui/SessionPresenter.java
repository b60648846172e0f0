package org.netconsole.app.gui;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.function.BooleanSupplier;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import javax.swing.Timer;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.PacketRecord;
import org.netconsole.app.model.SessionSummary;
import org.netconsole.app.session.Format;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.SessionCommand;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.app.session.SessionIdentity;
import org.netconsole.app.session.Settings;
import org.netconsole.core.dr.Plausibility;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.maps.matching.ControlPoint;

/**
 * Session presentation: which NavMote session drives the Data, Trajectory and Plots tabs, its
 * reconstruction in a SwingWorker (again as its lines arrive: follow-live), and the walk for the
 * session document's knobs, redrawn on every change of the document. EDT only.
 */
final class SessionPresenter {

    /** Called on the EDT after the walk on the Trajectory tab was recomputed (null: no session yet). */
    @FunctionalInterface
    interface WalkListener {
        void walkShown(SessionAnalysis.Walk walk);
    }

    private final SessionDocument doc;
    private final Settings settings;
    private final DataView data;
    private final TrajectoryView trajectory;
    private final PlotsView plots;
    private final KnobPanel knobs;
    private final StatusBar status;
    private final BooleanSupplier plotsShown;
    private final List<WalkListener> walkListeners = new ArrayList<>();
    private final Timer followTimer;
    private ModelSnapshot snapshot = ModelSnapshot.EMPTY;
    private SessionKey selected;
    private SessionAnalysis analysis;
    private SwingWorker<SessionAnalysis, Void> worker;
    private SessionKey requestedKey;
    /** Counts the model's fresh starts; an analysis belongs to the epoch it was made in. */
    private int epoch;

    private int analysisEpoch;
    private long requestedLines = -1;
    private long lastReconstructNanos;
    private boolean plotsDirty;
    /** Whether the walk last drawn was closed (to say so when undo / redo toggles it). */
    private boolean shownClosed;
    /** The knobs restored for the session open (the notice shows while they are on), or null. */
    private SessionIdentity.Saved restored;
    /** The identity the session's knobs are saved under, or null. */
    private SessionIdentity savedUnder;
    /** While the restore is applied: an edit, but not one to save again (its date stays). */
    private boolean restoring;

    private Plausibility.Finding fitFinding;
    private Knobs fitKnobs;
    /** The operator's last edit is saved again once the session is prepared with its K (its computed offsets). */
    private boolean saveWhenPrepared;

    private java.util.Set<String> warned = new java.util.HashSet<>();
    /** The mean step of fewer steps says little (a calibration walk still arriving). */
    private static final int MIN_STEPS_FOR_STRIDE = 20;

    SessionPresenter(
            SessionDocument doc,
            Settings settings,
            DataView data,
            TrajectoryView trajectory,
            PlotsView plots,
            KnobPanel knobs,
            StatusBar status,
            BooleanSupplier plotsShown) {
        this.doc = doc;
        this.settings = settings;
        this.data = data;
        this.trajectory = trajectory;
        this.plots = plots;
        this.knobs = knobs;
        this.status = status;
        this.plotsShown = plotsShown;
        // follow-live: reconstruct again once the lines have stopped changing for a moment
        followTimer = new Timer(1500, e -> followLive());
        followTimer.setRepeats(false);
        doc.addListener(this::onDocument);
        data.setSelectionListener(this::select);
        data.setReconstructAction(this::reconstruct);
        trajectory.setStartDragListener(doc::editStart);
        trajectory.setControlPointListener(new TrajectoryView.ControlPointListener() {
            @Override
            public void added(ControlPoint p) {
                doc.addControlPoint(p);
            }

            @Override
            public void moved(int index, ControlPoint to, boolean adjusting) {
                doc.moveControlPoint(index, to, adjusting);
            }

            @Override
            public void removed(int index) {
                doc.removeControlPoint(index);
            }
        });
        plots.setCursorListener(trajectory::setCursorTime);
        trajectory.setCursorListener(t -> {
            plots.setCursorTime(t);
            status.setMessage(String.format("time cursor at %.1f s", t));
        });
    }

    void addWalkListener(WalkListener l) {
        walkListeners.add(l);
    }

    SessionAnalysis analysis() {
        return analysis;
    }

    /** No reconstruction running or due (the follow-live timer idle); EDT only. */
    boolean settled() {
        return worker == null && !followTimer.isRunning();
    }

    SessionKey selected() {
        return selected;
    }

    ModelSnapshot snapshot() {
        return snapshot;
    }

    /** Called on the EDT with each new snapshot: the first session is selected, a growing one followed. */
    void onSnapshot(ModelSnapshot s) {
        if (s.epoch() != snapshot.epoch()) {
            // the model started afresh (another capture, a new connection, a replay seeking back): the session
            // shown next is another capture's, even under the same NavMote and session number
            epoch++;
            requestedLines = -1;
        }
        snapshot = s;
        if (selected == null && !s.sessions().isEmpty()) {
            selected = s.sessions().get(0).key();
            SessionKey first = selected;
            SwingUtilities.invokeLater(() -> select(first));
        }
        maybeFollow(s);
    }

    /** The session that drives Data, Trajectory and Plots. */
    void select(SessionKey key) {
        selected = key;
        data.select(key, false);
        if (analysis == null || !analysis.key().equals(key) || analysisEpoch != epoch) {
            reconstruct(key);
        }
    }

    /** Stops the follow-live timer and a running reconstruction (the window closes). */
    void close() {
        followTimer.stop();
        if (worker != null) {
            worker.cancel(false);
        }
    }

    /**
     * Reconstructs {@code key} from the packets received so far, in a SwingWorker (OpenRocket's way:
     * progress shown, a newer request cancels the running one).
     */
    void reconstruct(SessionKey key) {
        if (worker != null) {
            worker.cancel(false);
        }
        lastReconstructNanos = System.nanoTime();
        List<PacketRecord> log = snapshot.packets();
        SessionSummary summary = snapshot.session(key);
        requestedKey = key;
        requestedLines = summary == null ? 0 : summary.received();
        int requestEpoch = epoch;
        // the session shown keeps the operator's K for its turns' centripetal correction; a new one starts typical
        double speedK = sameSession(key) ? doc.knobs().k() : Weinberg.DEFAULT_K;
        data.setHint("reconstructing " + Format.session(key) + "...");
        SwingWorker<SessionAnalysis, Void> w = new SwingWorker<>() {
            @Override
            protected SessionAnalysis doInBackground() {
                return SessionAnalysis.prepare(
                        () -> log.stream().map(PacketRecord::message).iterator(),
                        key,
                        DetectorSettings.DEFAULTS,
                        speedK,
                        this::setProgress,
                        this::isCancelled);
            }

            @Override
            protected void done() {
                if (isCancelled() || worker != this) {
                    return;
                }
                worker = null;
                try {
                    SessionAnalysis a = get();
                    if (a != null && requestEpoch == epoch) {
                        show(a, requestEpoch);
                    }
                } catch (ExecutionException e) {
                    String m = e.getCause().getMessage();
                    data.setHint("cannot reconstruct: " + m);
                    trajectory.setMessage("Cannot reconstruct " + Format.session(key) + ": " + m);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        // called on the EDT
        w.addPropertyChangeListener(ev -> {
            if ("progress".equals(ev.getPropertyName()) && worker == w) {
                data.setHint("reconstructing " + Format.session(key) + ": " + ev.getNewValue() + " %");
            }
        });
        worker = w;
        w.execute();
    }

    private void show(SessionAnalysis a, int fromEpoch) {
        boolean newSession = analysis == null || !analysis.key().equals(a.key()) || fromEpoch != analysisEpoch;
        analysis = a;
        analysisEpoch = fromEpoch;
        if (newSession) {
            open(a);
        } else {
            grow(a);
        }
        var steps = a.prepared().steps();
        int implausible = a.prepared().implausibleLines().size();
        data.setHint(String.format(
                "%s: %s from %s (%d rejected)%s; %s",
                Format.session(a.key()),
                Plural.of(steps.count(), "step"),
                Plural.of(steps.candidates(), "candidate extremum", "candidate extrema"),
                steps.rejectedTotal(),
                implausible == 0 ? "" : ", " + Plural.of(implausible, "implausible line") + " taken as lost",
                a.calibrationNote()));
        plots.setAnalysis(a);
        recompute(doc.knobs(), false, newSession);
        showNotes(doc.knobs());
        prepareForK(doc.knobs());
    }

    private boolean sameSession(SessionKey key) {
        return analysis != null && analysis.key().equals(key) && analysisEpoch == epoch;
    }

    /**
     * The headings as {@code process --k} gives them: a turn's centripetal correction goes with the speed, so a
     * K other than the one the session was prepared with prepares it again (about 0.1 deg per 1 % of K on a circle
     * walked one way). A reconstruction running takes it up when it ends ({@link #show} asks again).
     */
    private void prepareForK(Knobs k) {
        // the selected session only: not one shown while the selected one's own reconstruction failed
        if (worker == null && sameSession(selected) && k.k() != analysis.speedK()) {
            reconstruct(selected);
        }
    }

    /**
     * A session opened: its computed knobs, or the knobs the operator saved for this capture (keyed by
     * its identity, so another day's session of the same number never inherits them), never silently:
     * the restore is an undoable edit, said in the status bar and the event log, and the knob panel
     * offers the computed values back with one click.
     */
    private void open(SessionAnalysis a) {
        saveWhenPrepared = false;
        doc.open(a.defaults(), a.defaults());
        restored = settings.savedKnobs(a.identity());
        savedUnder = restored == null ? null : a.identity();
        if (restored != null) {
            restoring = true;
            try {
                doc.editKnobs("restore saved knobs", restored.over(a.defaults()), false);
            } finally {
                restoring = false;
            }
            status.info(String.format(
                    "%s: knobs restored from %s (%s); the right panel's Use computed values "
                            + "(or Undo) gives the computed ones back",
                    Format.session(a.key()), when(restored), what(restored)));
        }
    }

    /**
     * The same session grew (lines still arriving): knobs the operator has not turned take the new computed
     * values (the compass offsets change while the calibration walk arrives), not recorded and not saved;
     * the operator's knobs and their undo stay.
     */
    private void grow(SessionAnalysis a) {
        Knobs old = doc.defaults();
        Knobs current = doc.knobs();
        Knobs next = current;
        for (Knobs.Knob k : Knobs.Knob.values()) {
            if (current.get(k) == old.get(k)) {
                next = next.with(k, a.defaults().get(k));
            }
        }
        doc.regrow(a.defaults());
        doc.apply(new SessionCommand.SetKnobs("new defaults", current, next));
        if (current.equals(fitKnobs)) {
            fitKnobs = next; // the fit's K and rotation are still on: its finding stays
        }
        if (saveWhenPrepared && next.k() == a.speedK()) {
            saveWhenPrepared = false;
            save(next);
        }
    }

    /** "13 Dec 2026 14:05". */
    private static String when(SessionIdentity.Saved s) {
        return java.time.format.DateTimeFormatter.ofPattern("d MMM yyyy HH:mm", java.util.Locale.ENGLISH)
                .withZone(java.time.ZoneId.systemDefault())
                .format(s.savedAt());
    }

    /** "K 0.5438, rotation 1.20°, loop closed". */
    private static String what(SessionIdentity.Saved s) {
        List<String> parts = new ArrayList<>();
        for (var e : s.values().entrySet()) {
            parts.add(e.getKey().label + " " + e.getKey().format(e.getValue()) + e.getKey().unit);
        }
        if (s.loopClosed()) {
            parts.add("loop closed");
        }
        return String.join(", ", parts);
    }

    /** The knob panel's notes: the restored notice while the restored knobs are on, the calibration note. */
    private void showNotes(Knobs k) {
        SessionAnalysis a = analysis;
        if (a == null) {
            return;
        }
        if (restored != null && !k.equals(doc.defaults())) {
            knobs.setRestored(
                    "Knobs restored from " + when(restored) + ": " + what(restored),
                    "<html>Saved for this capture: " + a.identity().describe() + "</html>",
                    () -> doc.editKnobs("computed values", doc.defaults(), false));
        } else {
            knobs.setRestored(null, null, null);
        }
        Knobs d = doc.defaults();
        String offsets = k.xOff() == d.xOff() && k.yOff() == d.yOff()
                ? ""
                : String.format(
                        java.util.Locale.ROOT,
                        "\noffsets set by hand: Xoff %.2f, Yoff %.2f µT (computed %.2f, %.2f)",
                        k.xOff(),
                        k.yOff(),
                        d.xOff(),
                        d.yOff());
        knobs.setNote(a.calibrationNote() + offsets);
    }

    /** Called by Fit: the fit's own guard rail (K moved more than 20 %, the rotation more than 30°). */
    void fitted(Knobs before, Knobs after) {
        fitFinding = Plausibility.fit(before.k(), after.k(), before.rotationDeg(), after.rotationDeg())
                .orElse(null);
        fitKnobs = after;
        checkPlausibility(doc.knobs(), null);
    }

    /**
     * The badge of implausible values (the CLI's warnings, from dr-core's Plausibility): K, the walk's mean
     * step, the last fit while its knobs are on, control points outside the session. A finding that was not
     * shown before also goes to the status bar and the event log.
     */
    private void checkPlausibility(Knobs k, SessionAnalysis.Walk w) {
        SessionAnalysis a = analysis;
        if (a == null) {
            return;
        }
        List<String> found = new ArrayList<>();
        Plausibility.k(k.k()).ifPresent(f -> found.add(f.message()));
        Plausibility.headerRate(a.prepared()).ifPresent(f -> found.add(f.message()));
        Trajectory t = w != null ? w.open() : a.compute(k);
        if (t.count() >= MIN_STEPS_FOR_STRIDE) {
            Plausibility.meanStepLength(t.distanceM() / t.count())
                    .ifPresent(f -> found.add("the walk has " + f.message()));
        }
        if (fitFinding != null && k.equals(fitKnobs)) {
            found.add(fitFinding.message());
        }
        double end = Plausibility.sessionEndS(a.prepared());
        List<ControlPoint> cps = doc.controlPoints();
        for (int i = 0; i < cps.size(); i++) {
            int n = i + 1;
            Plausibility.timeInSession(cps.get(i).timeS(), end)
                    .ifPresent(f -> found.add("control point " + n + ": " + f.message()));
        }
        knobs.setWarnings(found);
        for (String f : found) {
            if (!warned.contains(f)) {
                status.warn(Format.session(a.key()) + ": " + f);
            }
        }
        warned = new java.util.HashSet<>(found);
    }

    /** Called on the EDT after every change of the session document. */
    private void onDocument(SessionDocument d, SessionDocument.Change c) {
        switch (c.aspect()) {
            case KNOBS -> {
                if (c.cause() != SessionDocument.Cause.SYSTEM) {
                    onKnobs(d.knobs(), c.adjusting());
                }
            }
            case CONTROL_POINTS, SESSION -> {
                trajectory.setControlPoints(d.controlPoints());
                int n = d.controlPoints().size();
                if (c.aspect() == SessionDocument.Aspect.CONTROL_POINTS && !c.adjusting()) {
                    status.setMessage(
                            n == 0
                                    ? "no control points"
                                    : Plural.of(n, "control point")
                                            + "; press Fit (right panel) to match the walk to them");
                    checkPlausibility(d.knobs(), null);
                }
            }
            default -> {
                // the map and export settings have their own presenters
            }
        }
    }

    private void onKnobs(Knobs k, boolean adjusting) {
        if (analysis == null) {
            return;
        }
        boolean toggled = k.loopClosed() != shownClosed;
        SessionAnalysis.Walk w = recompute(k, adjusting, false);
        if (toggled) {
            // also after undo / redo: say what the walk on screen now is
            status.setMessage(
                    w.closure() != null
                            ? String.format(
                                    "loop closed: %.2f m misclosure removed (%.2f %% of %s walked)",
                                    w.closure().misclosureM(),
                                    w.closure().misclosurePct(),
                                    Format.metres(w.closure().spanM()))
                            : "loop open: the walk as dead reckoning gives it");
        }
        if (!adjusting) {
            showNotes(k);
            if (!restoring) {
                save(k);
                // a K the session is not prepared with moves the computed offsets: saved again against them
                saveWhenPrepared = k.k() != analysis.speedK();
            }
            prepareForK(k);
        }
    }

    /**
     * The operator's knobs for this capture: what differs from the computed values, under the capture's
     * identity (the entry under an earlier identity of a growing session is moved); nothing when nothing differs.
     */
    private void save(Knobs k) {
        SessionIdentity id = analysis.identity();
        if (savedUnder != null && !savedUnder.equals(id)) {
            settings.saveKnobs(savedUnder, null);
        }
        SessionIdentity.Saved s = SessionIdentity.Saved.diff(doc.defaults(), k, java.time.Instant.now());
        settings.saveKnobs(id, s);
        savedUnder = s == null ? null : id;
    }

    /**
     * Steps 3-6 for {@code k} and, with the loop closed, the closure; the Trajectory view draws the walk
     * shown (closed or open) with the misclosure mark. The plots keep the dead-reckoning steps (headings
     * and lengths as the NavMote's data gave them, not the closure's corrections).
     */
    private SessionAnalysis.Walk recompute(Knobs k, boolean adjusting, boolean newSession) {
        SessionAnalysis.Walk w = analysis.walk(k);
        var c = w.closure();
        trajectory.setLoopMark(
                c == null
                        ? null
                        : new TrajectoryPainter.LoopMark(
                                c.openEnd().east(), c.openEnd().north(), c.misclosureM()));
        String method = analysis.params(k).calibration().method();
        trajectory.setTrajectory(
                w.shown(),
                analysis.prepared().table().stops(),
                method.equals("none") ? "compass uncalibrated (magnetic field not judged)" : "compass " + method,
                newSession,
                adjusting);
        shownClosed = k.loopClosed();
        for (WalkListener l : walkListeners) {
            l.walkShown(w);
        }
        if (!adjusting) {
            checkPlausibility(k, w);
        }
        plotsDirty = true;
        if (!adjusting && plotsShown.getAsBoolean()) {
            updatePlots();
        }
        return w;
    }

    /** The Plots tab came into view, or the knobs changed while it is shown. */
    void updatePlots() {
        if (analysis != null && plotsDirty) {
            plots.setTrajectory(
                    analysis.compute(doc.knobs()),
                    analysis.prepared().table().stops(),
                    analysis.calibration(doc.knobs()));
            plotsDirty = false;
        }
    }

    /**
     * Snapshot hook: the selected session is reconstructed again as its lines arrive (follow-live),
     * and until a first reconstruction has succeeded (a session seen with too few lines fails).
     */
    private void maybeFollow(ModelSnapshot s) {
        SessionKey key = selected;
        if (key == null
                || !(trajectory.followLive()
                        || analysis == null
                        || !analysis.key().equals(key)
                        || analysisEpoch != epoch)) {
            return;
        }
        SessionSummary ss = s.session(key);
        if (ss == null || (key.equals(requestedKey) && ss.received() == requestedLines)) {
            return;
        }
        // while lines stream in, catch up every 2 s; the timer takes the final state once they stop
        if (worker == null && System.nanoTime() - lastReconstructNanos > 2_000_000_000L) {
            reconstruct(key);
        }
        followTimer.restart();
    }

    private void followLive() {
        if (selected != null && worker == null) {
            SessionSummary ss = snapshot.session(selected);
            if (ss != null && !(selected.equals(requestedKey) && ss.received() == requestedLines)) {
                reconstruct(selected);
            }
        }
    }
}
