package org.netconsole.app.session;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.maps.matching.ControlPoint;

/**
 * One edit of the {@link SessionDocument} as a command object with an inverse (GpsPrune's and JOSM's
 * way): applying a command and then its inverse gives back the state exactly. Commands are immutable.
 */
public sealed interface SessionCommand {

    /** What the edit is called in the Undo / Redo tooltips ("K", "fit", "add control point"). */
    String name();

    /** The state after this edit; {@code s} is the state it was made on. */
    SessionState applyTo(SessionState s);

    /** The command that takes this edit back. */
    SessionCommand inverse();

    /** What part of the document the edit changes (for listeners). */
    SessionDocument.Aspect aspect();

    /**
     * This edit folded into {@code earlier}, when both are steps of one gesture (a slider or marker
     * drag), as one command from the state before {@code earlier}; null when they do not fold.
     */
    default SessionCommand foldInto(SessionCommand earlier) {
        return null;
    }

    /** Whether applying this edit changes nothing (a drag that came back to where it started). */
    default boolean isNoOp() {
        return false;
    }

    /**
     * Knob values before and after (one knob, several at once as a fit does, or the loop closure). Only
     * the knobs that differ between the two are set, so undoing a K move made before a growing session
     * took new compass offsets leaves the new offsets alone.
     */
    record SetKnobs(String name, Knobs before, Knobs after) implements SessionCommand {
        @Override
        public SessionState applyTo(SessionState s) {
            Knobs k = s.knobs();
            for (Knobs.Knob knob : Knobs.Knob.values()) {
                if (before.get(knob) != after.get(knob)) {
                    k = k.with(knob, after.get(knob));
                }
            }
            if (before.loopClosed() != after.loopClosed()) {
                k = k.withLoopClosed(after.loopClosed());
            }
            return s.withKnobs(k);
        }

        @Override
        public SessionCommand inverse() {
            return new SetKnobs(name, after, before);
        }

        @Override
        public SessionDocument.Aspect aspect() {
            return SessionDocument.Aspect.KNOBS;
        }

        @Override
        public SessionCommand foldInto(SessionCommand earlier) {
            return earlier instanceof SetKnobs e && e.name.equals(name) ? new SetKnobs(name, e.before, after) : null;
        }

        @Override
        public boolean isNoOp() {
            return before.equals(after);
        }
    }

    /** A control point added at {@code index}. */
    record AddControlPoint(int index, ControlPoint point) implements SessionCommand {
        @Override
        public String name() {
            return "add control point";
        }

        @Override
        public SessionState applyTo(SessionState s) {
            List<ControlPoint> p = new ArrayList<>(s.controlPoints());
            p.add(index, point);
            return s.withControlPoints(p);
        }

        @Override
        public SessionCommand inverse() {
            return new RemoveControlPoint(index, point);
        }

        @Override
        public SessionDocument.Aspect aspect() {
            return SessionDocument.Aspect.CONTROL_POINTS;
        }
    }

    /** The control point at {@code index} (which is {@code point}) removed. */
    record RemoveControlPoint(int index, ControlPoint point) implements SessionCommand {
        @Override
        public String name() {
            return "remove control point";
        }

        @Override
        public SessionState applyTo(SessionState s) {
            List<ControlPoint> p = new ArrayList<>(s.controlPoints());
            p.remove(index);
            return s.withControlPoints(p);
        }

        @Override
        public SessionCommand inverse() {
            return new AddControlPoint(index, point);
        }

        @Override
        public SessionDocument.Aspect aspect() {
            return SessionDocument.Aspect.CONTROL_POINTS;
        }
    }

    /** The control point at {@code index} moved from {@code from} to {@code to}. */
    record MoveControlPoint(int index, ControlPoint from, ControlPoint to) implements SessionCommand {
        @Override
        public String name() {
            return "move control point";
        }

        @Override
        public SessionState applyTo(SessionState s) {
            List<ControlPoint> p = new ArrayList<>(s.controlPoints());
            p.set(index, to);
            return s.withControlPoints(p);
        }

        @Override
        public SessionCommand inverse() {
            return new MoveControlPoint(index, to, from);
        }

        @Override
        public SessionDocument.Aspect aspect() {
            return SessionDocument.Aspect.CONTROL_POINTS;
        }

        @Override
        public SessionCommand foldInto(SessionCommand earlier) {
            return earlier instanceof MoveControlPoint e && e.index == index
                    ? new MoveControlPoint(index, e.from, to)
                    : null;
        }

        @Override
        public boolean isNoOp() {
            return from.equals(to);
        }
    }

    /** Every control point replaced at once (Clear points). */
    record ReplaceControlPoints(String name, List<ControlPoint> before, List<ControlPoint> after)
            implements SessionCommand {
        public ReplaceControlPoints {
            before = List.copyOf(before);
            after = List.copyOf(after);
        }

        @Override
        public SessionState applyTo(SessionState s) {
            return s.withControlPoints(after);
        }

        @Override
        public SessionCommand inverse() {
            return new ReplaceControlPoints(name, after, before);
        }

        @Override
        public SessionDocument.Aspect aspect() {
            return SessionDocument.Aspect.CONTROL_POINTS;
        }

        @Override
        public boolean isNoOp() {
            return before.equals(after);
        }
    }

    /** The map under the walk changed ("" is no map). */
    record ChooseMap(String before, String after) implements SessionCommand {
        @Override
        public String name() {
            return "map";
        }

        @Override
        public SessionState applyTo(SessionState s) {
            return s.withMap(after);
        }

        @Override
        public SessionCommand inverse() {
            return new ChooseMap(after, before);
        }

        @Override
        public SessionDocument.Aspect aspect() {
            return SessionDocument.Aspect.MAP;
        }

        @Override
        public boolean isNoOp() {
            return before.equals(after);
        }
    }

    /** Export settings changed. */
    record SetExport(ExportSettings before, ExportSettings after) implements SessionCommand {
        @Override
        public String name() {
            return "export settings";
        }

        @Override
        public SessionState applyTo(SessionState s) {
            return s.withExport(after);
        }

        @Override
        public SessionCommand inverse() {
            return new SetExport(after, before);
        }

        @Override
        public SessionDocument.Aspect aspect() {
            return SessionDocument.Aspect.EXPORT;
        }

        @Override
        public boolean isNoOp() {
            return before.equals(after);
        }
    }
}
