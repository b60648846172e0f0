package org.netconsole.app.gui;

import java.util.ArrayDeque;
import java.util.Deque;

/**
 * Undo/redo of knob edits as command objects (GpsPrune's way): each edit knows its inverse.
 * A slider drag is many small changes; {@link #edit} merges a change into the previous edit of
 * the same knob while {@code merge} is set, so one drag is one undo step. Used on the EDT only.
 */
public final class KnobHistory {

    /** Setting {@code knob} from {@code before} to {@code after}; its inverse swaps them. */
    public record Edit(Knobs.Knob knob, double before, double after) {
        public Knobs apply(Knobs k) {
            return k.with(knob, after);
        }

        public Edit inverse() {
            return new Edit(knob, after, before);
        }
    }

    private final Deque<Edit> undo = new ArrayDeque<>();
    private final Deque<Edit> redo = new ArrayDeque<>();
    private Knobs current;

    public KnobHistory(Knobs initial) {
        current = initial;
    }

    public Knobs current() {
        return current;
    }

    /** Sets {@code knob} to {@code value}; {@code merge} folds it into a running edit of the same knob. */
    public Knobs edit(Knobs.Knob knob, double value, boolean merge) {
        double before = current.get(knob);
        if (before == value) {
            return current;
        }
        Edit last = undo.peek();
        if (merge && last != null && last.knob() == knob) {
            undo.pop();
            undo.push(new Edit(knob, last.before(), value));
        } else {
            undo.push(new Edit(knob, before, value));
        }
        redo.clear();
        current = current.with(knob, value);
        return current;
    }

    /** Replaces everything without history (a new session's defaults, settings restored). */
    public void reset(Knobs k) {
        undo.clear();
        redo.clear();
        current = k;
    }

    public boolean canUndo() {
        return !undo.isEmpty();
    }

    public boolean canRedo() {
        return !redo.isEmpty();
    }

    public Knobs undo() {
        if (!undo.isEmpty()) {
            Edit e = undo.pop();
            current = e.inverse().apply(current);
            redo.push(e);
        }
        return current;
    }

    public Knobs redo() {
        if (!redo.isEmpty()) {
            Edit e = redo.pop();
            current = e.apply(current);
            undo.push(e);
        }
        return current;
    }
}
