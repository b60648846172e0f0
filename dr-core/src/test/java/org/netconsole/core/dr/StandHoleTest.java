package org.netconsole.core.dr;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectorSettings;

/**
 * Issue 12 section 2 on made-up lines: a single line lost where a short stand inside a walk (a door: 1.6 s, under the
 * bout split's three periods) meets the walk is no step. The survivor on the stand's side is a standing line, the one
 * on the walk's side half of a received step: the lost line alone cannot be a step's maximum and minimum.
 */
class StandHoleTest {
    private static final int STAND = 48;

    @Test
    void aLineLostBetweenADoorStandAndTheFirstHeelStrikeIsNoStep() {
        List<Line> lines = doorWalk();
        int firstStrike = firstWalkLineAfter(lines, 180 + 600 + STAND - 1);
        assertLosingIsLossless(lines, firstStrike - 1); // the stand's last line, a minimum
    }

    @Test
    void aLineLostBetweenTheLastStepAndADoorStandIsNoStep() {
        List<Line> lines = doorWalk();
        int lastMin = firstWalkLineAfter(lines, 180 + 600 + STAND - 1) - 2 * (STAND / 4) - 1;
        assertThat(lines.get(lastMin).tick()).isLessThan(180 + 600);
        assertLosingIsLossless(lines, lastMin + 1); // the stand's first line, a maximum
    }

    @Test
    void aLostMinimumBesideAnOrphanMaximumIsStillAStep() {
        // the walk's last minimum lost: its maximum is left an orphan, and with it the lost line is a step
        List<Line> lines = doorWalk();
        int lastMin = firstWalkLineAfter(lines, 180 + 600 + STAND - 1) - 2 * (STAND / 4) - 1;
        assertLosingIsLossless(lines, lastMin);
    }

    @Test
    void theWeightShiftsDipIsNoHalfOfAStepLostAfterTheFirstHeelStrike() {
        // after the door stand the weight shift's dip (an orphan: its maximum at the standing level), then the first
        // heel strike, whose minimum and the next step's maximum are lost: the pair across the hole is one received
        // step, the two lost lines one more; the dip beside received lines on both sides is no half of a third
        List<Line> lines = new ArrayList<>();
        lines.add(new Line.Header(0, 0x8001, 3000, 0, 0, 1000));
        int t = stand(lines, 0, 180);
        t = walk(lines, t, 600);
        t = stand(lines, t, STAND - 12);
        // the dip 12 ticks after the standing maximum before it (too far to pair), 11 before the first heel strike
        lines.add(new Line.Sample(Line.SampleKind.MAX, t, -90, -30, 1001, 2000, 0, 4000));
        lines.add(new Line.Sample(Line.SampleKind.MIN, t + 12, -300, 100, 850, 2000, 0, 4000));
        int firstStrike = lines.size();
        t = walk(lines, t + 19, 600);
        stand(lines, t, 360);
        assertThat(lines.get(firstStrike).tick()).isEqualTo(180 + 600 + STAND - 12 + 23);
        PreparedSession full = prepare(lines, -1, -1);
        PreparedSession holed = prepare(lines, firstStrike + 1, firstStrike + 2);
        assertThat(holed.report().missing()).isEqualTo(2);
        assertThat(holed.table().size())
                .as("steps, lossless %d", full.table().size())
                .isEqualTo(full.table().size());
    }

    @Test
    void theBodySettlingAfterTheClosingStepIsNoStepLostBeforeIt() {
        // the walk's last step's lines lost, then the body settling (a 28 mg bump over the stand, its minimum lost)
        // and the stand: the lost lines before the bump are the last step, the bump and its lost minimum no second
        List<Line> lines = new ArrayList<>();
        lines.add(new Line.Header(0, 0x8001, 3000, 0, 0, 1000));
        int t = stand(lines, 0, 180);
        t = walk(lines, t, 600);
        int lastStep = lines.size() - 2;
        lines.add(new Line.Sample(Line.SampleKind.MAX, t + 8, -90, -30, 1028, 2000, 0, 4000));
        lines.add(new Line.Sample(Line.SampleKind.MIN, t + 12, -90, -30, 1000, 2000, 0, 4000));
        stand(lines, t + 16, 360);
        PreparedSession full = prepare(lines, -1, -1);
        PreparedSession holed = prepare(lines, lastStep, lastStep + 1);
        PreparedSession settled = prepare(lines, lastStep, lastStep + 1, lastStep + 3);
        assertThat(holed.table().size())
                .as("the last step's lines lost")
                .isEqualTo(full.table().size());
        assertThat(settled.report().missing()).isEqualTo(3);
        assertThat(settled.table().size())
                .as("the settling's minimum lost too, lossless %d", full.table().size())
                .isEqualTo(full.table().size());
    }

    @Test
    void theStandsLineLostAfterTheWalksStartMarkIsNoStep() {
        // the operator's start mark, then the stand's last maximum (lost), the weight shift's dip, the first heel
        // strike (independent circle walk seed 3, line 52): the lost line lies between the stand and the dip with only
        // the event line between it and the stand, so it is the stand's, not a heel strike before the dip
        List<Line> lines = new ArrayList<>();
        lines.add(new Line.Header(0, 0x8001, 3000, 0, 0, 1000));
        int t = stand(lines, 0, 180);
        lines.add(new Line.Event(t, 1));
        lines.add(new Line.Sample(Line.SampleKind.MAX, t + 2, -90, -30, 1001, 2000, 0, 4000));
        int lost = lines.size() - 1;
        lines.add(new Line.Sample(Line.SampleKind.MIN, t + 9, -300, 100, 850, 2000, 0, 4000));
        t = walk(lines, t + 14, 600);
        stand(lines, t, 360);
        assertLosingIsLossless(lines, lost);
    }

    private static void assertLosingIsLossless(List<Line> lines, int lost) {
        PreparedSession full = prepare(lines, -1);
        PreparedSession holed = prepare(lines, lost);
        assertThat(holed.report().missing()).isEqualTo(1);
        assertThat(holed.table().size())
                .as("steps, lossless %d", full.table().size())
                .isEqualTo(full.table().size());
    }

    /** Stand 6 s, walk 20 s, a door stand of {@link #STAND} ticks, walk 20 s, stand 12 s. */
    private static List<Line> doorWalk() {
        List<Line> lines = new ArrayList<>();
        lines.add(new Line.Header(0, 0x8001, 3000, 0, 0, 1000));
        int t = stand(lines, 0, 180);
        t = walk(lines, t, 600);
        t = stand(lines, t, STAND);
        t = walk(lines, t, 600);
        stand(lines, t, 360);
        return lines;
    }

    private static int firstWalkLineAfter(List<Line> lines, int tick) {
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).tick() > tick) {
                return i;
            }
        }
        throw new AssertionError("no line after " + tick);
    }

    private static PreparedSession prepare(List<Line> lines, int lost) {
        return prepare(lines, lost, lost);
    }

    /** The session of the lines, lines {@code from..to} lost (none when negative), and line {@code also}. */
    private static PreparedSession prepare(List<Line> lines, int from, int to, int... also) {
        List<Message> msgs = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            final int at = i;
            if ((i < from || i > to) && java.util.Arrays.stream(also).noneMatch(x -> x == at)) {
                msgs.add(new Message.Exfil(101, 0x8001, 1, 1, i, lines.get(i)));
            }
        }
        List<SessionLines> s = DeadReckoning.reassemble(msgs);
        assertThat(s).hasSize(1);
        return DeadReckoning.prepare(s.get(0), DetectorSettings.DEFAULTS);
    }

    /** Standing noise from tick t for n ticks: pairs of extrema 2-5 mg apart, a maximum first. */
    private static int stand(List<Line> out, int t, int n) {
        for (int q = t; q + 4 <= t + n; q += 4) {
            out.add(new Line.Sample(Line.SampleKind.MAX, q, -90, -30, 1002 + q % 3, 2000, 0, 4000));
            out.add(new Line.Sample(Line.SampleKind.MIN, q + 2, -90, -30, 998 - q % 2, 2000, 0, 4000));
        }
        return t + n;
    }

    /** Walking from tick t for n ticks: {@link DeadReckoningTest}'s steps. */
    private static int walk(List<Line> out, int t, int n) {
        return DeadReckoningTest.walk(out, t, n);
    }
}
