package org.netconsole.maps.matching;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

class LoopClosureBufferTest {

    private static final SyntheticWalk LAPS = SyntheticWalk.along(LoopClosureTest.stadiumLaps(3), 0.75, 0.55);

    /** A dr-core trajectory with these step positions (headings and lengths of the step vectors). */
    static Trajectory trajectory(List<TrackPoint> steps, LocalPoint start) {
        int n = steps.size();
        double[] t = new double[n], e = new double[n], no = new double[n], h = new double[n], len = new double[n];
        boolean[] interp = new boolean[n];
        double pe = start.east(), pn = start.north(), dist = 0;
        for (int i = 0; i < n; i++) {
            TrackPoint p = steps.get(i);
            t[i] = p.timeS();
            e[i] = p.east();
            no[i] = p.north();
            interp[i] = p.interpolated();
            len[i] = Math.hypot(e[i] - pe, no[i] - pn);
            h[i] = (Math.toDegrees(Math.atan2(e[i] - pe, no[i] - pn)) + 360) % 360;
            dist += len[i];
            pe = e[i];
            pn = no[i];
        }
        return new Trajectory(n, t, e, no, h, len, interp, start.east(), start.north(), dist);
    }

    private static void assertSamePositions(Trajectory closed, List<TrackPoint> expected) {
        assertThat(closed.count()).isEqualTo(expected.size());
        for (int i = 0; i < expected.size(); i++) {
            // the same rule (LoopClosure.compassRule) on the list and on the arrays
            assertThat(closed.east()[i])
                    .as("east of step %d", i)
                    .isCloseTo(expected.get(i).east(), within(1e-9));
            assertThat(closed.north()[i])
                    .as("north of step %d", i)
                    .isCloseTo(expected.get(i).north(), within(1e-9));
            assertThat(closed.timeS()[i]).isEqualTo(expected.get(i).timeS());
            assertThat(closed.interpolated()[i]).isEqualTo(expected.get(i).interpolated());
        }
    }

    @Test
    void theWholeWalkClosedIsLoopClosureApplyAndEndsAtTheStart() {
        List<TrackPoint> rec = LAPS.reconstruct(LAPS.start, 1.0, 0, 0.03, 1, 2, 30, new Random(4));
        Trajectory t = trajectory(rec, LAPS.start);
        LoopClosure lc = LoopClosureBuffer.wholeWalk(t);
        assertThat(lc).isEqualTo(LoopClosure.wholeWalk(rec));
        ClosedWalk c = new LoopClosureBuffer().close(t, lc);
        assertSamePositions(c.trajectory(), lc.apply(rec, LAPS.start));
        assertThat(c.misclosure()).isEqualTo(lc.misclosure(rec, LAPS.start));
        assertThat(c.misclosureM()).isGreaterThan(1);
        assertThat(c.spanM()).isCloseTo(lc.spanLength(rec, LAPS.start), within(1e-9));
        assertThat(c.openEnd()).isEqualTo(rec.get(rec.size() - 1).position());
        assertThat(c.misclosurePct()).isCloseTo(100 * c.misclosureM() / c.spanM(), within(1e-12));
        Trajectory closed = c.trajectory();
        assertThat(closed.endEast()).isCloseTo(LAPS.start.east(), within(1e-9));
        assertThat(closed.endNorth()).isCloseTo(LAPS.start.north(), within(1e-9));
        // the steps of the closed walk sum to its positions, and their lengths to its distance
        double e = closed.startEast(), n = closed.startNorth(), d = 0;
        for (int i = 0; i < closed.count(); i++) {
            e += closed.lengthM()[i] * Math.sin(Math.toRadians(closed.headingDeg()[i]));
            n += closed.lengthM()[i] * Math.cos(Math.toRadians(closed.headingDeg()[i]));
            d += closed.lengthM()[i];
            assertThat(e).isCloseTo(closed.east()[i], within(1e-6));
            assertThat(n).isCloseTo(closed.north()[i], within(1e-6));
        }
        assertThat(closed.distanceM()).isCloseTo(d, within(1e-9));
    }

    @Test
    void aSpanBetweenStepsInterpolatesLikeLoopClosureAndLeavesTheRestOutside() {
        List<TrackPoint> rec = LAPS.reconstruct(LAPS.start, 1.02, 3, 0.03, 1, 2, 30, new Random(7));
        Trajectory t = trajectory(rec, LAPS.start);
        double from = (rec.get(100).timeS() + rec.get(101).timeS()) / 2;
        double to = (rec.get(1200).timeS() + rec.get(1201).timeS()) / 2;
        LoopClosure lc = new LoopClosure(from, to);
        ClosedWalk c = new LoopClosureBuffer().close(t, lc);
        List<TrackPoint> expected = lc.apply(rec, LAPS.start);
        assertSamePositions(c.trajectory(), expected);
        assertThat(c.misclosure()).isEqualTo(lc.misclosure(rec, LAPS.start));
        assertThat(c.spanM()).isCloseTo(lc.spanLength(rec, LAPS.start), within(1e-9));
        // before the span nothing moves; after it every position moves by the whole misclosure
        assertThat(c.trajectory().east()[50]).isEqualTo(rec.get(50).east());
        int last = rec.size() - 1;
        assertThat(rec.get(last).east() - c.trajectory().east()[last])
                .isCloseTo(c.misclosure().east(), within(1e-9));
    }

    @Test
    void aReusedBufferGivesTheSameAnswerForAShorterWalkAndAZeroLengthStepKeepsItsHeading() {
        LoopClosureBuffer buffer = new LoopClosureBuffer();
        List<TrackPoint> longWalk = LAPS.reconstruct(LAPS.start, 0.95, -4, 0.03, 1, 2, 0, new Random(1));
        buffer.close(trajectory(longWalk, LAPS.start), LoopClosure.wholeWalk(longWalk));
        LocalPoint s = new LocalPoint(10, -5);
        List<TrackPoint> shortWalk = new ArrayList<>(List.of(
                new TrackPoint(1, 10, -4, false),
                new TrackPoint(2, 11, -4, true),
                new TrackPoint(3, 11, -4, false),
                new TrackPoint(4, 11.5, -5.5, false)));
        Trajectory t = trajectory(shortWalk, s);
        t.headingDeg()[2] = 123; // the dead-reckoning direction of a step the closure leaves at zero length
        ClosedWalk c = buffer.close(t, LoopClosureBuffer.wholeWalk(t));
        assertSamePositions(c.trajectory(), LoopClosure.wholeWalk(shortWalk).apply(shortWalk, s));
        assertThat(c.trajectory().lengthM()[2]).isZero();
        assertThat(c.trajectory().headingDeg()[2]).isEqualTo(123);
        assertThat(c.misclosure().east()).isCloseTo(1.5, within(1e-12));
        assertThat(c.misclosure().north()).isCloseTo(-0.5, within(1e-12));
    }

    @Test
    void aWalkWithoutStepsCannotBeClosed() {
        Trajectory empty = trajectory(List.of(), new LocalPoint(0, 0));
        assertThatThrownBy(() -> LoopClosureBuffer.wholeWalk(empty))
                .hasMessageContaining("needs a trajectory with steps");
    }
}
