package org.netconsole.app.gui;

import java.util.ArrayDeque;
import java.util.Deque;

/**
 * Undo/redo of knob edits as command objects (GpsPrune's way): each edit knows its inverse.
 * A slider drag is many small changes; while an edit is still {@code adjusting}, the next change
 * of the same kind folds into it, so one drag is one undo step. Used on the EDT only.
 */
public final class KnobHistory {

    /** Knob values before and after one edit named {@code what} ("K", "start"); the inverse swaps them. */
    public record Edit(String what, Knobs before, Knobs after) {
        public Edit inverse() {
            return new Edit(what, after, before);
        }
    }

    private final Deque<Edit> undo = new ArrayDeque<>();
    private final Deque<Edit> redo = new ArrayDeque<>();
    private Knobs current;
    private boolean open;

    public KnobHistory(Knobs initial) {
        current = initial;
    }

    public Knobs current() {
        return current;
    }

    /** Sets one knob. */
    public Knobs edit(Knobs.Knob knob, double value, boolean adjusting) {
        return edit(knob.label, current.with(knob, value), adjusting);
    }

    /**
     * Moves to {@code next} as edit {@code what}. While the previous edit of the same name is still
     * adjusting, this one folds into it; {@code adjusting == false} closes it.
     */
    public Knobs edit(String what, Knobs next, boolean adjusting) {
        Edit last = undo.peek();
        if (open && last != null && last.what().equals(what)) {
            undo.pop();
            if (!last.before().equals(next)) {
                undo.push(new Edit(what, last.before(), next));
            }
        } else if (!next.equals(current)) {
            undo.push(new Edit(what, current, next));
        } else {
            open = false;
            return current;
        }
        redo.clear();
        open = adjusting;
        current = next;
        return current;
    }

    /** Replaces everything without history (a new session's defaults, settings restored). */
    public void reset(Knobs k) {
        undo.clear();
        redo.clear();
        open = false;
        current = k;
    }

    public boolean canUndo() {
        return !undo.isEmpty();
    }

    public boolean canRedo() {
        return !redo.isEmpty();
    }

    public Knobs undo() {
        open = false;
        if (!undo.isEmpty()) {
            Edit e = undo.pop();
            current = e.before();
            redo.push(e);
        }
        return current;
    }

    public Knobs redo() {
        open = false;
        if (!redo.isEmpty()) {
            Edit e = redo.pop();
            current = e.after();
            undo.push(e);
        }
        return current;
    }
}
