package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class KnobHistoryTest {
    private static final Knobs START = new Knobs(0, 0, 0.55, 0, 0, 0, 0);

    @Test
    void aDragIsOneUndoStepAndUndoRedoRestoreExactly() {
        KnobHistory h = new KnobHistory(START);
        for (double k = 0.56; k <= 0.60; k += 0.01) {
            h.edit(Knobs.Knob.K, k, true); // slider dragging
        }
        h.edit(Knobs.Knob.K, 0.61, false); // released
        h.edit(Knobs.Knob.X_OFF, -1.7, false); // spinner
        assertThat(h.current().k()).isEqualTo(0.61);
        assertThat(h.current().xOff()).isEqualTo(-1.7);
        assertThat(h.undo().xOff()).isZero();
        assertThat(h.current().k()).isEqualTo(0.61);
        assertThat(h.undo().k()).isEqualTo(0.55); // the whole drag at once
        assertThat(h.canUndo()).isFalse();
        assertThat(h.redo().k()).isEqualTo(0.61);
        assertThat(h.redo().xOff()).isEqualTo(-1.7);
        assertThat(h.canRedo()).isFalse();
    }

    @Test
    void aSecondDragOfTheSameKnobIsItsOwnStepAndANewEditClearsRedo() {
        KnobHistory h = new KnobHistory(START);
        h.edit(Knobs.Knob.K, 0.60, true);
        h.edit(Knobs.Knob.K, 0.60, false);
        h.edit(Knobs.Knob.K, 0.50, true);
        h.edit(Knobs.Knob.K, 0.50, false);
        assertThat(h.undo().k()).isEqualTo(0.60);
        h.edit("start", h.current().with(Knobs.Knob.START_E, 12).with(Knobs.Knob.START_N, -3), false);
        assertThat(h.canRedo()).isFalse();
        Knobs k = h.undo();
        assertThat(k.startEast()).isZero();
        assertThat(k.startNorth()).isZero();
        assertThat(k.k()).isEqualTo(0.60);
    }

    @Test
    void settingAKnobToItsValueRecordsNothing() {
        KnobHistory h = new KnobHistory(START);
        h.edit(Knobs.Knob.K, 0.55, false);
        assertThat(h.canUndo()).isFalse();
    }

    @Test
    void closingTheLoopIsOneEditUndoneInOrderWithKnobEditsAndAFit() {
        KnobHistory h = new KnobHistory(START);
        h.edit(Knobs.Knob.K, 0.58, false);
        h.edit("close loop", h.current().withLoopClosed(true), false);
        h.edit(Knobs.Knob.ROTATION, 4, true); // a drag on the closed walk
        h.edit(Knobs.Knob.ROTATION, 5, false);
        h.edit("fit", h.current().with(Knobs.Knob.START_E, 3).with(Knobs.Knob.K, 0.54), false);
        assertThat(h.current().loopClosed()).isTrue(); // knob edits keep the closure
        assertThat(h.undo()).isEqualTo(START.with(Knobs.Knob.K, 0.58).withLoopClosed(true).with(Knobs.Knob.ROTATION, 5));
        assertThat(h.undo().rotationDeg()).isZero();
        assertThat(h.current().loopClosed()).isTrue();
        Knobs open = h.undo();
        assertThat(open.loopClosed()).isFalse();
        assertThat(open.k()).isEqualTo(0.58);
        assertThat(h.redo().loopClosed()).isTrue();
        assertThat(h.redo().rotationDeg()).isEqualTo(5);
        assertThat(h.redo().startEast()).isEqualTo(3);
        assertThat(h.current().loopClosed()).isTrue();
        // closing a closed loop again records nothing
        h.edit("close loop", h.current().withLoopClosed(true), false);
        assertThat(h.undo().startEast()).isZero();
    }
}
