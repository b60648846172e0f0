package org.netconsole.app.gui;

import java.awt.event.KeyEvent;
import java.util.function.Supplier;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JToggleButton;
import org.netconsole.app.session.Format;
import org.netconsole.app.session.Knobs;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.SessionDocument;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.link.cli.types.Plural;

/**
 * The map-matching commands as actions: Undo, Redo, Fit, Close loop (a toggle), Clear points, and the
 * loop readout under them. Each action is the one object behind its menu item, its button and its
 * shortcut. EDT only.
 */
final class MatchingPresenter {
    final UiAction undo;
    final UiAction redo;
    final UiAction fit;
    /** "This walk ended where it started" (issue 7): the right panel's toggle and Edit > Close loop. */
    final UiAction closeLoop;

    final UiAction clearPoints;
    /** What the closure removes (or would remove), under the map-matching actions. */
    private final JLabel loopReadout = new JLabel(" ");

    private final SessionDocument doc;
    private final Supplier<SessionAnalysis> analysis;
    private final StatusBar status;
    /** Told the knobs before and after each fit (the guard rail on how far a fit moves them). */
    private java.util.function.BiConsumer<Knobs, Knobs> fitListener = (b, a) -> {};

    MatchingPresenter(SessionDocument doc, Supplier<SessionAnalysis> analysis, StatusBar status) {
        this.doc = doc;
        this.analysis = analysis;
        this.status = status;
        undo = UiAction.of("Undo", doc::undo).ctrl(KeyEvent.VK_Z);
        redo = UiAction.of("Redo", doc::redo).ctrl(KeyEvent.VK_Y);
        fit = UiAction.of("Fit", this::fitToControlPoints)
                .tip("Fit start, rotation and K to the control points (one point: start only);"
                        + " to the closed walk when the loop is closed; undoable");
        closeLoop = UiAction.toggle("Close loop", this::setLoopClosed)
                .ctrl(KeyEvent.VK_L)
                .tip("<html>This walk ended where it started: the misclosure (end minus start) is"
                        + "<br>removed along the walk by the compass rule, again after every knob change;"
                        + "<br>Fit then fits the knobs to the closed walk. Undoable (Ctrl+Z), Ctrl+L</html>");
        clearPoints = UiAction.of("Clear points", doc::clearControlPoints).tip("Remove every control point (undoable)");
        loopReadout.setName("loopReadout");
        doc.addListener((d, c) -> updateHistory()); // EDT
        updateHistory();
        walkShown(null); // nothing to close before a session is reconstructed
    }

    /** {@code l} is called on the EDT after each fit with the knobs before and after it. */
    void setFitListener(java.util.function.BiConsumer<Knobs, Knobs> l) {
        fitListener = l;
    }

    /** Fit, Close loop and Clear points under the knobs, and the loop readout. */
    void install(KnobPanel knobs) {
        knobs.addActions(
                UiAction.named(new JButton(fit), "fit"),
                UiAction.named(new JToggleButton(closeLoop), "closeLoop"),
                UiAction.named(new JButton(clearPoints), "clearPoints"));
        knobs.addReadout(loopReadout);
    }

    private void updateHistory() {
        undo.setEnabled(doc.canUndo());
        redo.setEnabled(doc.canRedo());
        undo.tip(doc.canUndo() ? "Undo " + doc.undoName() + " (Ctrl+Z)" : "Nothing to undo");
        redo.tip(doc.canRedo() ? "Redo " + doc.redoName() + " (Ctrl+Y)" : "Nothing to redo");
        closeLoop.setSelected(doc.knobs().loopClosed() && analysis.get() != null);
    }

    /**
     * Map matching from the control points with the maps module's matcher: the resulting start,
     * rotation and K become one undoable knob edit. With the loop closed the knobs are fitted to the
     * closed walk (as {@code process --close-loop --control-point}), and the residuals drawn are its.
     */
    void fitToControlPoints() {
        SessionAnalysis a = analysis.get();
        if (a == null) {
            return;
        }
        var pts = doc.controlPoints();
        try {
            Knobs k = doc.knobs();
            var r = a.fit(k, pts);
            var c = r.correction();
            Knobs after = SessionAnalysis.fitted(k, r);
            status.info(String.format(
                    "fit to %s%s (%s): K x%.3f, rotation %+.1f°, " + "RMS %.2f m%s",
                    Plural.of(pts.size(), "control point"),
                    r.closure() != null ? " on the closed walk" : "",
                    r.mode(),
                    c.kMultiplier(),
                    c.rotationDeg(),
                    r.rmsM(),
                    r.redundancy() > 0 ? "" : " (no redundancy: residuals are zero by construction)"));
            doc.editKnobs("fit", after, false);
            fitListener.accept(k, doc.knobs());
        } catch (IllegalArgumentException e) {
            status.error("cannot fit: " + e.getMessage());
        }
    }

    /**
     * Turns the constraint "this walk ended where it started" on or off for the selected session: one
     * undoable edit among the knob edits (the knobs carry it), so undo and redo take it in order with
     * slider moves and Fit. A refused toggle springs back.
     */
    void setLoopClosed(boolean closed) {
        SessionAnalysis a = analysis.get();
        Knobs k = doc.knobs();
        if (a == null) {
            if (closed) {
                status.warn("no walk to close: select a session and reconstruct it first");
            }
        } else if (closed != k.loopClosed()) {
            if (closed && a.compute(k).count() == 0) {
                status.warn("cannot close the loop: " + Format.session(a.key()) + " has no steps yet");
            } else {
                doc.setLoopClosed(closed);
            }
        }
        closeLoop.setSelected(doc.knobs().loopClosed() && a != null);
    }

    /** After a recomputation: the toggle's state and the readout ({@code w} null: no walk). */
    void walkShown(SessionAnalysis.Walk w) {
        boolean on = analysis.get() != null;
        closeLoop.setEnabled(on);
        closeLoop.setSelected(on && doc.knobs().loopClosed());
        if (w == null) {
            loopReadout.setText(" ");
            return;
        }
        var c = w.closure();
        Trajectory open = w.open();
        if (c != null) {
            loopReadout.setText(String.format(
                    "<html>loop closed: <b>%.2f m</b> misclosure removed " + "(%.2f %% of %s walked)</html>",
                    c.misclosureM(), c.misclosurePct(), Format.metres(c.spanM())));
        } else if (open.count() > 0) {
            loopReadout.setText(String.format(
                    "<html>loop open: the walk ends %.2f m from its start</html>",
                    Math.hypot(open.endEast() - open.startEast(), open.endNorth() - open.startNorth())));
        } else {
            loopReadout.setText("loop open (no steps yet)");
        }
    }
}
