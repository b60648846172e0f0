package org.netconsole.app.session;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import org.netconsole.core.step.Weinberg;
import org.netconsole.maps.matching.ControlPoint;

/**
 * The session on screen as the operator has set it ({@link SessionState}), changed only through
 * {@link SessionCommand}s. Operator edits are recorded for undo / redo, with a bounded history; a
 * slider or marker drag is many small edits, and while an edit is still {@code adjusting} the next
 * one of the same gesture folds into it, so one drag is one undo step. No Swing: the GUI changes it
 * on the EDT, tests on their own thread.
 *
 * <p>Threads: not thread-safe; use it from one thread (the EDT in the GUI). Listeners are called on
 * that thread, after the change.
 */
public final class SessionDocument {
    /** How many edits Undo can take back. */
    public static final int DEFAULT_HISTORY = 100;

    /** Which part of the document changed. */
    public enum Aspect {
        KNOBS,
        CONTROL_POINTS,
        MAP,
        EXPORT,
        /** A session was opened or grew: new computed defaults (and a new history when opened). */
        SESSION
    }

    /** Why it changed. */
    public enum Cause {
        EDIT,
        UNDO,
        REDO,
        /** Not the operator's edit (a session opened, a saved setting restored); not in the history. */
        SYSTEM
    }

    /** One change; {@code adjusting} while a drag goes on (the final change of a drag has it false). */
    public record Change(Aspect aspect, Cause cause, boolean adjusting) {}

    /** Called on the thread that changed the document (the EDT in the GUI), after the change. */
    @FunctionalInterface
    public interface Listener {
        void changed(SessionDocument doc, Change change);
    }

    private static final Knobs NO_SESSION = new Knobs(0, 0, Weinberg.DEFAULT_K, 0, 0, 0, 0);
    /** Start E and N knobs span this far either side of the computed start. */
    private static final double START_SPAN_M = 500;

    private final int limit;
    private final Deque<SessionCommand> undo = new ArrayDeque<>();
    private final Deque<SessionCommand> redo = new ArrayDeque<>();
    private final List<Listener> listeners = new ArrayList<>();
    private SessionState state;
    private Knobs defaults = NO_SESSION;
    private boolean open;

    public SessionDocument() {
        this(DEFAULT_HISTORY);
    }

    /** @param limit how many edits Undo can take back (the oldest are forgotten) */
    public SessionDocument(int limit) {
        if (limit < 1) {
            throw new IllegalArgumentException("history limit must be at least 1, not " + limit);
        }
        this.limit = limit;
        this.state = new SessionState(NO_SESSION, List.of(), "", ExportSettings.DEFAULT);
    }

    public void addListener(Listener l) {
        listeners.add(l);
    }

    public SessionState state() {
        return state;
    }

    public Knobs knobs() {
        return state.knobs();
    }

    public List<ControlPoint> controlPoints() {
        return state.controlPoints();
    }

    public String mapId() {
        return state.mapId();
    }

    public ExportSettings export() {
        return state.export();
    }

    /** The knobs' computed defaults for the session open (header start, K {@link Weinberg#DEFAULT_K}, the calibration's offsets). */
    public Knobs defaults() {
        return defaults;
    }

    /** A knob's range: start E and N 500 m either side of the computed start, the others their fixed span. */
    public double[] range(Knobs.Knob k) {
        return switch (k) {
            case START_E -> new double[] {defaults.startEast() - START_SPAN_M, defaults.startEast() + START_SPAN_M};
            case START_N -> new double[] {defaults.startNorth() - START_SPAN_M, defaults.startNorth() + START_SPAN_M};
            default -> new double[] {k.min, k.max};
        };
    }

    /** The span of a knob's slider: the range, or the usual values where the range is wider (K). */
    public double[] sliderRange(Knobs.Knob k) {
        return switch (k) {
            case START_E, START_N -> range(k);
            default -> new double[] {k.sliderMin, k.sliderMax};
        };
    }

    public double clamp(Knobs.Knob k, double v) {
        double[] r = range(k);
        return Math.max(r[0], Math.min(r[1], v));
    }

    private Knobs clamped(Knobs next) {
        Knobs c = next;
        for (Knobs.Knob k : Knobs.Knob.values()) {
            c = c.with(k, clamp(k, next.get(k)));
        }
        return c;
    }

    // ---------------------------------------------------------------- sessions (not edits)

    /** A new session: its computed defaults and knob values, no control points, a new history. */
    public void open(Knobs computedDefaults, Knobs values) {
        defaults = computedDefaults;
        undo.clear();
        redo.clear();
        open = false;
        state = new SessionState(values, List.of(), state.mapId(), state.export());
        fire(new Change(Aspect.SESSION, Cause.SYSTEM, false));
    }

    /** The same session grew: new computed defaults (so new start ranges); values and history kept. */
    public void regrow(Knobs computedDefaults) {
        defaults = computedDefaults;
        fire(new Change(Aspect.SESSION, Cause.SYSTEM, false));
    }

    /**
     * Applies {@code c} without recording it: a change the operator did not make (the saved map restored,
     * the new defaults of a growing session nobody has tuned, the last export folder remembered).
     */
    public void apply(SessionCommand c) {
        SessionState next = c.applyTo(state);
        if (!next.equals(state)) {
            state = next;
            fire(new Change(c.aspect(), Cause.SYSTEM, false));
        }
    }

    // ---------------------------------------------------------------- edits

    /**
     * Applies the operator's edit {@code c} and records it. While the previous edit is still adjusting
     * and {@code c} folds into it, the two are one undo step; {@code adjusting == false} closes the step.
     * An edit that changes nothing is not recorded (listeners still hear the end of a drag).
     */
    public void execute(SessionCommand c, boolean adjusting) {
        SessionState next = c.applyTo(state);
        boolean changed = !next.equals(state);
        SessionCommand last = undo.peekLast();
        SessionCommand folded = open && last != null ? c.foldInto(last) : null;
        if (folded != null) {
            undo.removeLast();
            if (!folded.isNoOp()) {
                undo.addLast(folded);
            }
        } else if (changed) {
            undo.addLast(c);
            while (undo.size() > limit) {
                undo.removeFirst();
            }
        } else {
            open = false;
            if (!adjusting) {
                fire(new Change(c.aspect(), Cause.EDIT, false));
            }
            return;
        }
        redo.clear();
        open = adjusting;
        state = next;
        if (changed || !adjusting) {
            fire(new Change(c.aspect(), Cause.EDIT, adjusting));
        }
    }

    /** Sets one knob, clamped to its range. */
    public void editKnob(Knobs.Knob k, double v, boolean adjusting) {
        Knobs now = state.knobs();
        execute(new SessionCommand.SetKnobs(k.label, now, now.with(k, clamp(k, v))), adjusting);
    }

    /** Several knobs as one edit named {@code what} (a fit, a drift in a test), each clamped to its range. */
    public void editKnobs(String what, Knobs next, boolean adjusting) {
        execute(new SessionCommand.SetKnobs(what, state.knobs(), clamped(next)), adjusting);
    }

    /** The start marker dragged: start E and N together. */
    public void editStart(double east, double north, boolean adjusting) {
        Knobs now = state.knobs();
        execute(
                new SessionCommand.SetKnobs(
                        "start",
                        now,
                        now.with(Knobs.Knob.START_E, clamp(Knobs.Knob.START_E, east))
                                .with(Knobs.Knob.START_N, clamp(Knobs.Knob.START_N, north))),
                adjusting);
    }

    /** "This walk ended where it started", on or off: one edit among the knob edits. */
    public void setLoopClosed(boolean closed) {
        Knobs now = state.knobs();
        execute(
                new SessionCommand.SetKnobs(closed ? "close loop" : "open loop", now, now.withLoopClosed(closed)),
                false);
    }

    public void addControlPoint(ControlPoint p) {
        execute(new SessionCommand.AddControlPoint(state.controlPoints().size(), p), false);
    }

    public void moveControlPoint(int index, ControlPoint to, boolean adjusting) {
        execute(new SessionCommand.MoveControlPoint(index, state.controlPoints().get(index), to), adjusting);
    }

    public void removeControlPoint(int index) {
        execute(
                new SessionCommand.RemoveControlPoint(
                        index, state.controlPoints().get(index)),
                false);
    }

    public void clearControlPoints() {
        execute(new SessionCommand.ReplaceControlPoints("clear points", state.controlPoints(), List.of()), false);
    }

    public void chooseMap(String id) {
        execute(new SessionCommand.ChooseMap(state.mapId(), id), false);
    }

    // ---------------------------------------------------------------- history

    public boolean canUndo() {
        return !undo.isEmpty();
    }

    public boolean canRedo() {
        return !redo.isEmpty();
    }

    /** The name of the edit Undo would take back, or null. */
    public String undoName() {
        return undo.isEmpty() ? null : undo.peekLast().name();
    }

    public String redoName() {
        return redo.isEmpty() ? null : redo.peekLast().name();
    }

    /** How many edits Undo can take back now. */
    public int undoDepth() {
        return undo.size();
    }

    public int historyLimit() {
        return limit;
    }

    public void undo() {
        open = false;
        if (undo.isEmpty()) {
            return;
        }
        SessionCommand c = undo.removeLast();
        state = c.inverse().applyTo(state);
        redo.addLast(c);
        fire(new Change(c.aspect(), Cause.UNDO, false));
    }

    public void redo() {
        open = false;
        if (redo.isEmpty()) {
            return;
        }
        SessionCommand c = redo.removeLast();
        state = c.applyTo(state);
        undo.addLast(c);
        fire(new Change(c.aspect(), Cause.REDO, false));
    }

    private void fire(Change c) {
        for (Listener l : List.copyOf(listeners)) {
            l.changed(this, c);
        }
    }
}
