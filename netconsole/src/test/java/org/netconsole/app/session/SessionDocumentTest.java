package org.netconsole.app.session;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.matching.ControlPoint;

/** The session document and its command history, without a display. */
class SessionDocumentTest {
    private static final Knobs START = new Knobs(0, 0, 0.55, 0, 0, 0, 0);
    private static final ControlPoint A = ControlPoint.at(10, 5, 5);
    private static final ControlPoint B = ControlPoint.at(20, -5, 7);

    private static SessionDocument opened() {
        SessionDocument d = new SessionDocument();
        d.open(START, START);
        return d;
    }

    @Test
    void aDragIsOneUndoStepAndUndoRedoRestoreExactly() {
        SessionDocument d = opened();
        for (double k = 0.56; k <= 0.60; k += 0.01) {
            d.editKnob(Knobs.Knob.K, k, true); // slider dragging
        }
        d.editKnob(Knobs.Knob.K, 0.61, false); // released
        d.editKnob(Knobs.Knob.X_OFF, -1.7, false); // spinner
        assertThat(d.knobs().k()).isEqualTo(0.61);
        assertThat(d.undoDepth()).isEqualTo(2);
        assertThat(d.undoName()).isEqualTo("Xoff");
        d.undo();
        assertThat(d.knobs().xOff()).isZero();
        assertThat(d.knobs().k()).isEqualTo(0.61);
        d.undo();
        assertThat(d.knobs()).isEqualTo(START); // the whole drag at once
        assertThat(d.canUndo()).isFalse();
        d.redo();
        d.redo();
        assertThat(d.knobs()).isEqualTo(START.with(Knobs.Knob.K, 0.61).with(Knobs.Knob.X_OFF, -1.7));
        assertThat(d.canRedo()).isFalse();
    }

    @Test
    void aSecondDragOfTheSameKnobIsItsOwnStepAndANewEditClearsRedo() {
        SessionDocument d = opened();
        d.editKnob(Knobs.Knob.K, 0.60, true);
        d.editKnob(Knobs.Knob.K, 0.60, false);
        d.editKnob(Knobs.Knob.K, 0.50, true);
        d.editKnob(Knobs.Knob.K, 0.50, false);
        d.undo();
        assertThat(d.knobs().k()).isEqualTo(0.60);
        d.editStart(12, -3, false);
        assertThat(d.canRedo()).isFalse();
        d.undo();
        assertThat(d.knobs().startEast()).isZero();
        assertThat(d.knobs().k()).isEqualTo(0.60);
    }

    @Test
    void settingAKnobToItsValueRecordsNothingButListenersHearTheEndOfTheDrag() {
        SessionDocument d = opened();
        List<SessionDocument.Change> heard = new ArrayList<>();
        d.addListener((doc, c) -> heard.add(c));
        d.editKnob(Knobs.Knob.K, 0.55, false);
        assertThat(d.canUndo()).isFalse();
        // the final, unchanged value of a drag is still heard, not adjusting (a full repaint after the drafts)
        assertThat(heard)
                .containsExactly(
                        new SessionDocument.Change(SessionDocument.Aspect.KNOBS, SessionDocument.Cause.EDIT, false));
        d.editKnob(Knobs.Knob.K, 0.57, true);
        d.editKnob(Knobs.Knob.K, 0.55, true); // dragged back to where it started
        d.editKnob(Knobs.Knob.K, 0.55, false);
        assertThat(d.canUndo()).isFalse();
    }

    @Test
    void closingTheLoopIsOneEditUndoneInOrderWithKnobEditsAndAFit() {
        SessionDocument d = opened();
        d.editKnob(Knobs.Knob.K, 0.58, false);
        d.setLoopClosed(true);
        d.editKnob(Knobs.Knob.ROTATION, 4, true); // a drag on the closed walk
        d.editKnob(Knobs.Knob.ROTATION, 5, false);
        d.editKnobs("fit", d.knobs().with(Knobs.Knob.START_E, 3).with(Knobs.Knob.K, 0.54), false);
        assertThat(d.knobs().loopClosed()).isTrue(); // knob edits keep the closure
        assertThat(d.undoName()).isEqualTo("fit");
        d.undo();
        assertThat(d.knobs())
                .isEqualTo(START.with(Knobs.Knob.K, 0.58).withLoopClosed(true).with(Knobs.Knob.ROTATION, 5));
        d.undo();
        assertThat(d.knobs().rotationDeg()).isZero();
        assertThat(d.knobs().loopClosed()).isTrue();
        assertThat(d.undoName()).isEqualTo("close loop");
        d.undo();
        assertThat(d.knobs().loopClosed()).isFalse();
        assertThat(d.knobs().k()).isEqualTo(0.58);
        d.redo();
        assertThat(d.knobs().loopClosed()).isTrue();
        d.redo();
        d.redo();
        assertThat(d.knobs().startEast()).isEqualTo(3);
        // closing a closed loop again records nothing
        d.setLoopClosed(true);
        d.undo();
        assertThat(d.knobs().startEast()).isZero();
    }

    @Test
    void controlPointsAreAddedMovedAndRemovedUndoably() {
        SessionDocument d = opened();
        d.addControlPoint(A);
        d.addControlPoint(B);
        assertThat(d.controlPoints()).containsExactly(A, B);
        // a drag of point 0 is one step
        d.moveControlPoint(0, ControlPoint.at(10, 6, 6), true);
        d.moveControlPoint(0, ControlPoint.at(10, 8, 8), false);
        assertThat(d.undoDepth()).isEqualTo(3);
        d.removeControlPoint(1);
        assertThat(d.controlPoints()).containsExactly(ControlPoint.at(10, 8, 8));
        d.undo();
        assertThat(d.controlPoints()).containsExactly(ControlPoint.at(10, 8, 8), B);
        d.undo();
        assertThat(d.controlPoints()).containsExactly(A, B);
        d.clearControlPoints();
        assertThat(d.controlPoints()).isEmpty();
        assertThat(d.undoName()).isEqualTo("clear points");
        d.undo();
        assertThat(d.controlPoints()).containsExactly(A, B);
        d.undo();
        d.undo();
        assertThat(d.controlPoints()).isEmpty();
        d.redo();
        d.redo();
        assertThat(d.controlPoints()).containsExactly(A, B);
        d.redo();
        assertThat(d.controlPoints()).isEmpty(); // the clear again
        assertThat(d.canRedo()).isFalse(); // the clear replaced the undone move and remove
    }

    @Test
    void theMapChoiceIsAnEditAndAnOpenedSessionKeepsIt() {
        SessionDocument d = opened();
        List<SessionDocument.Change> heard = new ArrayList<>();
        d.addListener((doc, c) -> heard.add(c));
        d.chooseMap("stadium");
        d.chooseMap("file:/maps/campus.map.json");
        d.undo();
        assertThat(d.mapId()).isEqualTo("stadium");
        d.undo();
        assertThat(d.mapId()).isEmpty();
        d.redo();
        assertThat(d.mapId()).isEqualTo("stadium");
        assertThat(heard)
                .extracting(SessionDocument.Change::cause)
                .containsExactly(
                        SessionDocument.Cause.EDIT,
                        SessionDocument.Cause.EDIT,
                        SessionDocument.Cause.UNDO,
                        SessionDocument.Cause.UNDO,
                        SessionDocument.Cause.REDO);
        assertThat(heard).extracting(SessionDocument.Change::aspect).containsOnly(SessionDocument.Aspect.MAP);
        d.addControlPoint(A);
        // another session: new knobs, no points, no history; the map stays
        Knobs other = new Knobs(40, 20, 0.55, -1, 1, 0, 0);
        d.open(other, other);
        assertThat(d.mapId()).isEqualTo("stadium");
        assertThat(d.controlPoints()).isEmpty();
        assertThat(d.canUndo()).isFalse();
        assertThat(d.canRedo()).isFalse();
    }

    @Test
    void changesNotMadeByTheOperatorAreNotInTheHistory() {
        SessionDocument d = opened();
        d.editKnob(Knobs.Knob.K, 0.6, false);
        d.apply(new SessionCommand.ChooseMap(d.mapId(), "stadium")); // the saved map restored
        d.apply(new SessionCommand.SetExport(d.export(), new ExportSettings(java.nio.file.Path.of("/tmp/out"))));
        assertThat(d.mapId()).isEqualTo("stadium");
        assertThat(d.undoDepth()).isEqualTo(1);
        d.undo();
        assertThat(d.mapId()).isEqualTo("stadium");
        assertThat(d.knobs().k()).isEqualTo(0.55);
    }

    @Test
    void theHistoryIsBoundedTheOldestEditsAreForgotten() {
        SessionDocument d = new SessionDocument(3);
        d.open(START, START);
        for (int i = 1; i <= 5; i++) {
            d.editKnob(Knobs.Knob.ROTATION, i, false);
        }
        assertThat(d.undoDepth()).isEqualTo(3);
        d.undo();
        d.undo();
        d.undo();
        assertThat(d.canUndo()).isFalse();
        assertThat(d.knobs().rotationDeg()).isEqualTo(2); // edits 1 and 2 are beyond the limit
        d.redo();
        d.redo();
        d.redo();
        assertThat(d.knobs().rotationDeg()).isEqualTo(5);
        assertThat(new SessionDocument().historyLimit()).isEqualTo(SessionDocument.DEFAULT_HISTORY);
    }

    @Test
    void knobsAreClampedToTheirRangesAroundTheComputedStart() {
        SessionDocument d = new SessionDocument();
        Knobs defaults = new Knobs(40, 20, 0.55, 0, 0, 0, 0);
        d.open(defaults, defaults);
        d.editKnob(Knobs.Knob.K, 5, false);
        assertThat(d.knobs().k()).isEqualTo(Knobs.Knob.K.max);
        d.editStart(2000, -2000, false);
        assertThat(d.knobs().startEast()).isEqualTo(540);
        assertThat(d.knobs().startNorth()).isEqualTo(-480);
        // a growing session moves the ranges with its defaults and keeps the values and their undo
        d.regrow(new Knobs(60, 20, 0.55, 0, 0, 0, 0));
        assertThat(d.range(Knobs.Knob.START_E)).containsExactly(-440, 560);
        assertThat(d.knobs().startEast()).isEqualTo(540);
        assertThat(d.canUndo()).isTrue();
    }

    @Test
    void everyCommandsInverseTakesItBackExactly() {
        SessionState s = new SessionState(START, List.of(A, B), "stadium", ExportSettings.DEFAULT);
        List<SessionCommand> all = List.of(
                new SessionCommand.SetKnobs("K", START, START.with(Knobs.Knob.K, 0.6)),
                new SessionCommand.AddControlPoint(1, ControlPoint.at(5, 1, 1)),
                new SessionCommand.RemoveControlPoint(0, A),
                new SessionCommand.MoveControlPoint(1, B, ControlPoint.at(20, 0, 0)),
                new SessionCommand.ReplaceControlPoints("clear points", List.of(A, B), List.of()),
                new SessionCommand.ChooseMap("stadium", ""),
                new SessionCommand.SetExport(ExportSettings.DEFAULT, new ExportSettings(java.nio.file.Path.of("x"))));
        for (SessionCommand c : all) {
            SessionState after = c.applyTo(s);
            assertThat(after).as(c.name()).isNotEqualTo(s);
            assertThat(c.inverse().applyTo(after)).as(c.name()).isEqualTo(s);
            assertThat(c.inverse().inverse()).isEqualTo(c);
        }
    }
}
