package org.netconsole.core.dr;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.core.testing.SyntheticWalk.Gait;
import org.netconsole.core.testing.SyntheticWalk.Segment;

/**
 * Issue 12 section 2: a 40-line EEPROM gap inside the calibration circle, and the end mark lost on its own after it
 * (the harsh K walk of seed 4: K 7 % low when the circle was taken to end at the gap). The walk after the gap turns
 * on as the circle did: the circle ends at the pause after the rest of it, not at the gap.
 */
class CircleHoleTest {
    @Test
    void aGapInsideTheCircleIsNotItsEndWhenTheWalkAfterItTurnsOn() {
        List<Segment> segs = List.of(
                new Segment(2, 0, false),
                new Segment(26, 30, true), // two turns and a sixth, 15 deg a step
                new Segment(3, 0, false),
                new Segment(30, 0, true),
                new Segment(2, 0, false));
        List<int[]> marks =
                List.of(new int[] {60, Line.Event.CALIBRATION_START}, new int[] {28 * 30, Line.Event.CALIBRATION_END});
        Gait g = Gait.normal().withHardIron(5, -3, 1, 1.0, 1.0);
        SyntheticWalk.Result w = SyntheticWalk.generate(segs, 0, g, false, 8, 0, 0, marks);
        List<Message> all = new ArrayList<>(w.exfil(0x8001, 1));
        TimeSpan marked = prepare(all).calibrationSpanS().orElseThrow();
        int from = -1;
        for (int i = 0; i < all.size() && from < 0; i++) {
            if (all.get(i) instanceof Message.Exfil x && x.line().tick() >= 12 * SyntheticWalk.RATE) {
                from = i;
            }
        }
        List<Message> lossy = new ArrayList<>(all);
        lossy.subList(from, from + 40).clear(); // the gap: 40 lines from 12 s, the circle walked on after it
        lossy.removeIf(m -> m instanceof Message.Exfil x
                && x.line() instanceof Line.Event e
                && e.code() == Line.Event.CALIBRATION_END);
        TimeSpan found = prepare(lossy).calibrationSpanS().orElseThrow();
        assertThat(found.fromS()).isEqualTo(marked.fromS());
        // the circle's last steps before the 3 s pause, not the far side of the gap (about 22 s)
        assertThat(found.toS()).isBetween(marked.toS() - 1.5, marked.toS() + 3);
    }

    private static PreparedSession prepare(List<Message> msgs) {
        List<SessionLines> s = DeadReckoning.reassemble(msgs);
        assertThat(s).hasSize(1);
        return DeadReckoning.prepare(s.get(0), DetectorSettings.DEFAULTS);
    }
}
