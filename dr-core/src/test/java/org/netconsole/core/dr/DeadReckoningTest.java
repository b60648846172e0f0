package org.netconsole.core.dr;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.ExtremumExtractor;
import org.netconsole.core.testing.SyntheticWalk;
import org.netconsole.core.testing.SyntheticWalk.Gait;
import org.netconsole.core.testing.SyntheticWalk.Segment;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;

class DeadReckoningTest {
    @Test
    void linesLostBetweenTwoExtremaAreFoundFromTheReceivedSeqs() {
        List<Extremum> ext = new ArrayList<>();
        for (long seq : new long[] {10, 11, 14, 15, 19, 24, 40}) {
            ext.add(new Extremum(seq % 2 == 0, (int) seq * 8, seq, 0, 0, 9.8, 20, 0, 40));
        }
        // 12, 13: received candidates the detector rejected (no loss); 16, 17 received and 18 lost: a stand
        // that lost a line; 20-23 all lost: the radio; 25-39: 14 received, 1 lost (a stand)
        long[] received = {
            10, 11, 12, 13, 14, 15, 16, 17, 19, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 40
        };
        assertThat(DeadReckoning.lostBefore(ext, received))
                .containsExactly(false, false, false, false, false, true, false);
    }

    @Test
    void searchFromFindsWhatABinarySearchFinds() {
        java.util.Random r = new java.util.Random(5);
        for (int trial = 0; trial < 200; trial++) {
            long[] sorted =
                    r.longs(r.nextInt(300), 0, 2_000).distinct().sorted().toArray();
            for (int q = 0; q < 50; q++) {
                long key = r.nextInt(2_100) - 50;
                int from = r.nextInt(sorted.length + 2);
                int expected = java.util.Arrays.binarySearch(sorted, key);
                assertThat(DeadReckoning.searchFrom(sorted, key, from))
                        .as("key %d from %d", key, from)
                        .isEqualTo(expected);
            }
        }
    }

    private static PreparedSession prepare(List<Message> msgs) {
        List<SessionLines> s = DeadReckoning.reassemble(msgs);
        assertThat(s).hasSize(1);
        return DeadReckoning.prepare(s.get(0), DetectorSettings.DEFAULTS);
    }

    private static double kFromStraight(Gait g) {
        SyntheticWalk.Result cal = SyntheticWalk.straight(75, 30, g, 1);
        return DeadReckoning.calibrateK(prepare(cal.exfil(0x8001, 1)), cal.trueDistance());
    }

    @Test
    void aKOutsideTheUsualBandSizesTheTurnsCorrectionAtTheBandsEnd() {
        SyntheticWalk.Result w = SyntheticWalk.straight(60, 45, Gait.normal(), 3);
        SessionLines lines = DeadReckoning.reassemble(w.exfil(0x8001, 1)).get(0);
        TrajectoryParams p = TrajectoryParams.defaults();
        double[] atEnd = DeadReckoning.prepare(lines, DetectorSettings.DEFAULTS, Plausibility.K_USUAL_MAX)
                .trajectory(p)
                .headingDeg();
        double[] mistyped = DeadReckoning.prepare(lines, DetectorSettings.DEFAULTS, Plausibility.K_MAX)
                .trajectory(p)
                .headingDeg();
        double[] typical = DeadReckoning.prepare(lines, DetectorSettings.DEFAULTS, 0.55)
                .trajectory(p)
                .headingDeg();
        assertThat(mistyped).containsExactly(atEnd);
        assertThat(typical).as("inside the band K sizes it").isNotEqualTo(atEnd);
    }

    @Test
    void straightWalkGivesStepsDistanceAndHeading() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.straight(100, 60, g, 7);
        PreparedSession s = prepare(w.exfil(0x8001, 1));
        assertThat(s.steps().count()).isBetween(w.trueSteps() - 1, w.trueSteps() + 1);
        double k = kFromStraight(g);
        Trajectory t = s.trajectory(TrajectoryParams.defaults().withK(k));
        assertThat(t.distanceM()).isCloseTo(w.trueDistance(), within(0.01 * w.trueDistance()));
        double meanHeading = Math.toDegrees(Math.atan2(t.endEast(), t.endNorth()));
        assertThat(meanHeading).isCloseTo(60, within(1.0));
    }

    /** The walk's lines with the accelerometer X high byte flipped in {@code count} maxima (a NetMote EEPROM fault, good CRC). */
    private static List<Message> withCorruptedAx(SyntheticWalk.Result w, int count) {
        List<Line> lines = new ArrayList<>(w.lines());
        int done = 0;
        for (int i = lines.size() / 4; i < lines.size() && done < count; i++) {
            if (lines.get(i) instanceof Line.Sample x && x.sampleKind() == Line.SampleKind.MAX) {
                lines.set(
                        i,
                        new Line.Sample(
                                x.sampleKind(),
                                x.tick(),
                                (short) (x.ax() ^ 0x7F00),
                                x.ay(),
                                x.az(),
                                x.mx(),
                                x.my(),
                                x.mz()));
                done++;
                i += lines.size() / (2 * count);
            }
        }
        assertThat(done).isEqualTo(count);
        List<Message> out = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            out.add(new Message.Exfil(101, 0x8001, 1, 1, i & 0xFFFF, lines.get(i)));
        }
        return out;
    }

    /** EXFIL messages of {@code lines} (lineSeq = index), with the lines at {@code corrupt} replaced or, if {@code drop}, left out. */
    private static List<Message> exfil(List<Line> lines, Map<Integer, Line> corrupt, boolean drop) {
        List<Message> out = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            Line l = corrupt.containsKey(i) ? corrupt.get(i) : lines.get(i);
            if (!(drop && corrupt.containsKey(i))) {
                out.add(new Message.Exfil(101, 0x8001, 1, 1, i & 0xFFFF, l));
            }
        }
        return out;
    }

    /** The first sample line of {@code kind} at or after index {@code from}. */
    private static int nextSample(List<Line> lines, int from, Line.SampleKind kind) {
        for (int i = from; i < lines.size(); i++) {
            if (lines.get(i) instanceof Line.Sample x && x.sampleKind() == kind) {
                return i;
            }
        }
        throw new AssertionError("no " + kind + " line after " + from);
    }

    /** The sample with one channel (0..5: ax, ay, az, mx, my, mz) set to {@code value}. */
    private static Line.Sample with(Line l, int channel, int value) {
        Line.Sample x = (Line.Sample) l;
        int[] v = {x.ax(), x.ay(), x.az(), x.mx(), x.my(), x.mz()};
        v[channel] = value;
        return new Line.Sample(x.sampleKind(), x.tick(), v[0], v[1], v[2], v[3], v[4], v[5]);
    }

    /** Everything step detection, gap compensation and steps 3-6 produce, for an exact comparison. */
    private static void assertSameReconstruction(PreparedSession a, PreparedSession b) {
        assertThat(a.steps().maxima()).isEqualTo(b.steps().maxima());
        assertThat(a.steps().minima()).isEqualTo(b.steps().minima());
        assertThat(a.steps().candidates()).isEqualTo(b.steps().candidates());
        assertThat(a.steps().rejected()).isEqualTo(b.steps().rejected());
        assertThat(a.steps().orphans()).isEqualTo(b.steps().orphans());
        assertThat(a.table().size()).isEqualTo(b.table().size());
        assertThat(a.table().inferredSteps()).isEqualTo(b.table().inferredSteps());
        assertThat(a.table().stops()).isEqualTo(b.table().stops());
        assertThat(a.horizontalField()).isEqualTo(b.horizontalField());
        TrajectoryParams p = TrajectoryParams.defaults().withK(0.53);
        Trajectory ta = a.trajectory(p);
        Trajectory tb = b.trajectory(p);
        assertThat(ta.count()).isEqualTo(tb.count());
        for (int i = 0; i < ta.count(); i++) {
            assertThat(new double[] {ta.east()[i], ta.north()[i], ta.headingDeg()[i], ta.lengthM()[i], ta.timeS()[i]})
                    .as("step %d", i)
                    .containsExactly(tb.east()[i], tb.north()[i], tb.headingDeg()[i], tb.lengthM()[i], tb.timeS()[i]);
            assertThat(ta.interpolated()[i]).isEqualTo(tb.interpolated()[i]);
        }
    }

    @Test
    void aLineBeyondTheSensorRangeIsALostLine() {
        SyntheticWalk.Result w = SyntheticWalk.straight(40, 72, Gait.normal(), 5);
        List<Line> lines = w.lines();
        int n = lines.size();
        // NetMote EEPROM faults re-framed with a good CRC, in the middle of the walk: a maximum's az high byte
        // flipped, a -24 g minimum, another maximum just beyond the 2 g range
        int m1 = nextSample(lines, n / 4, Line.SampleKind.MAX);
        int m2 = nextSample(lines, n / 2, Line.SampleKind.MIN);
        int m3 = nextSample(lines, 3 * n / 4, Line.SampleKind.MAX);
        Map<Integer, Line> corrupt = Map.of(
                m1, with(lines.get(m1), 2, (short) (((Line.Sample) lines.get(m1)).az() ^ 0x7F00)),
                m2, with(lines.get(m2), 2, -24000),
                m3, with(lines.get(m3), 2, 2001));
        corrupt.values()
                .forEach(l ->
                        assertThat(((Line.Sample) l).readable()).as("%s", l).isFalse());
        PreparedSession clean = prepare(w.exfil(0x8001, 1));
        PreparedSession bad = prepare(exfil(lines, corrupt, false));
        PreparedSession lost = prepare(exfil(lines, corrupt, true));
        assertSameReconstruction(bad, lost);
        assertThat(bad.steps().candidates()).isEqualTo(clean.steps().candidates() - 3);
        assertThat(lost.table().inferredSteps()).isPositive(); // the lost-line rules did act
        // the count is reported; reassembly still says what the radio delivered
        assertThat(bad.implausibleLines()).containsExactly((long) m1, (long) m2, (long) m3);
        assertThat(lost.implausibleLines()).isEmpty();
        assertThat(bad.report().missing()).isZero();
        assertThat(bad.report().received()).isEqualTo(n);
        assertThat(lost.report().missing()).isEqualTo(3);
    }

    @Test
    void aHeaderWhoseRateNoNavMoteSamplesAtIsReadAtTheUsualRate() {
        SyntheticWalk.Result w = SyntheticWalk.straight(40, 72, Gait.normal(), 5);
        List<Line> lines = w.lines();
        Line.Header h = (Line.Header) lines.get(0);
        assertThat(h.sampleRateHz()).isEqualTo(PreparedSession.DEFAULT_RATE_HZ);
        PreparedSession clean = prepare(w.exfil(0x8001, 1));
        // the rate's high byte flipped in a NetMote's EEPROM (good CRC): 3000 -> 30136 centi-Hz
        Line.Header bad = new Line.Header(
                h.tick(), h.navmote(), h.rateCentiHz() ^ 0x7E00, h.startXDm(), h.startYDm(), h.sessionStartGlobalMs());
        assertThat(bad.plausibleRate()).isFalse();
        PreparedSession read = prepare(exfil(lines, Map.of(0, bad), false));
        assertThat(read.sampleRateHz()).isEqualTo(PreparedSession.DEFAULT_RATE_HZ);
        assertSameReconstruction(clean, read);
        // and said, for the CLI's warning and the GUI's badge
        assertThat(Plausibility.headerRate(read).orElseThrow().message())
                .isEqualTo("the header's sample rate 301.36 Hz is not one a NavMote samples at (24-60 Hz), a corrupted"
                        + " line: read at 30 Hz");
        assertThat(Plausibility.headerRate(clean)).isEmpty();
        // a rate the firmware can walk at is the NavMote's own
        Line.Header at50 =
                new Line.Header(h.tick(), h.navmote(), 5000, h.startXDm(), h.startYDm(), h.sessionStartGlobalMs());
        assertThat(at50.plausibleRate()).isTrue();
        assertThat(prepare(exfil(lines, Map.of(0, at50), false)).sampleRateHz()).isEqualTo(50.0);
    }

    /** A 20 m raw-mode walk (lossless). */
    private static SyntheticWalk.Result rawWalk() {
        List<Segment> segs = List.of(new Segment(1.0, 0, false), new Segment(20, 0, true), new Segment(1.0, 0, false));
        return SyntheticWalk.generate(segs, 72, Gait.normal(), true, 5, 0, 0, null);
    }

    /**
     * The raw walk with one mid-walk 'R' sample's {@code channel} set to {@code value}: reconstructed as if
     * that sample was lost, and reported as implausible. Returns the corrupted session.
     */
    private static PreparedSession rawSampleCorruptedIsLost(SyntheticWalk.Result w, int channel, int value) {
        List<Line> lines = w.lines();
        int r = nextSample(lines, lines.size() / 2, Line.SampleKind.RAW);
        Map<Integer, Line> corrupt = Map.of(r, with(lines.get(r), channel, value));
        PreparedSession bad = prepare(exfil(lines, corrupt, false));
        PreparedSession lost = prepare(exfil(lines, corrupt, true));
        assertSameReconstruction(bad, lost);
        assertThat(bad.implausibleLines()).containsExactly((long) r);
        return bad;
    }

    @Test
    void aRawSampleBeyondTheSensorRangeIsALostSample() {
        SyntheticWalk.Result w = rawWalk();
        PreparedSession bad = rawSampleCorruptedIsLost(w, 2, 2001); // az just beyond the 2 g range
        assertThat(bad.steps().candidates())
                .isLessThan(prepare(w.exfil(0x8001, 1)).steps().candidates()); // mean restarted
    }

    @Test
    void aRawSampleWithAnAxBeyondTheSensorRangeIsALostSampleToo() {
        // on the PC's own 8-sample mean the bad ax would stand at an eighth, inside the range
        rawSampleCorruptedIsLost(rawWalk(), 0, -8192);
    }

    @Test
    void valuesAtTheSensorsFullScaleAreReadings() {
        Line.Sample full = new Line.Sample(Line.SampleKind.MAX, 10, 2000, -2000, 2000, 10_000, -10_000, 10_000);
        assertThat(full.readable()).isTrue();
        assertThat(with(full, 2, -2001).readable()).isFalse();
        assertThat(with(full, 0, -2001).readable()).isTrue(); // ax, ay: the tilt compensation stands in for them
        assertThat(with(full, 5, 10_001).readable()).isTrue(); // the field is not tested (docs/DEAD_RECKONING.md 1b)
        Extremum e = ExtremumExtractor.extract(List.of(full), new long[] {1}).get(0);
        assertThat(e.accelerationPlausible()).isTrue(); // the same range after the conversion to m/s^2
        assertThat(ExtremumExtractor.extract(List.of(with(full, 0, -2001)), new long[] {1})
                        .get(0)
                        .accelerationPlausible())
                .isFalse();
    }

    @Test
    void anAxBeyondTheSensorRangeKeepsItsStepAndDoesNotTiltItsNeighbours() {
        SyntheticWalk.Result w = SyntheticWalk.straight(40, 72, Gait.normal(), 5);
        PreparedSession clean = prepare(w.exfil(0x8001, 1));
        PreparedSession bad = prepare(withCorruptedAx(w, 2));
        assertThat(bad.implausibleLines()).isEmpty();
        assertThat(bad.steps().maxima())
                .extracting(Extremum::tick)
                .isEqualTo(clean.steps().maxima().stream().map(Extremum::tick).toList()); // az intact: same steps
        var a = clean.horizontalField();
        var b = bad.horizontalField();
        for (int k = 0; k < a.size(); k++) {
            double d = Math.toDegrees(org.netconsole.core.heading.Angles.shortestArc(
                    Math.atan2(a.y(k), a.x(k)), Math.atan2(b.y(k), b.x(k))));
            assertThat(Math.abs(d)).as("extremum %d", k).isLessThan(1.0);
        }
    }

    @Test
    void rotationFromAStraightWalkIgnoresCorruptedLines() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.straight(75, 72, g, 11);
        PreparedSession clean = prepare(w.exfil(0x8001, 1));
        PreparedSession bad = prepare(withCorruptedAx(w, 3));
        TrajectoryParams p = TrajectoryParams.defaults().withK(DeadReckoning.calibrateK(clean, w.trueDistance()));
        RotationEstimate r0 = DeadReckoning.estimateRotation(clean, p, 72);
        RotationEstimate r1 = DeadReckoning.estimateRotation(bad, p, 72);
        assertThat(r0.rotationDeg()).isCloseTo(0, within(1.0)); // no mounting offset in the synthetic walk
        assertThat(r1.rotationDeg()).isCloseTo(r0.rotationDeg(), within(0.2));
        assertThat(r0.standardErrorDeg()).isBetween(0.0, 0.5);
        assertThat(r0.steps()).isBetween(w.trueSteps() - 2, w.trueSteps() + 1);
    }

    @Test
    void robustDirectionLeavesOutStepsPointingOffTheWalk() {
        java.util.Random rnd = new java.util.Random(3);
        int n = 100;
        double[] h = new double[n];
        double[] len = new double[n];
        double sx = 0;
        double sy = 0;
        for (int i = 0; i < n; i++) {
            // 1 deg scatter about 30 deg; twelve steps (six disturbed pairs) 50 deg off
            double deg = i % 16 == 5 || i % 16 == 6 ? 80 : 30 + rnd.nextGaussian();
            h[i] = Math.toRadians(deg);
            len[i] = 0.7 + 0.02 * rnd.nextGaussian();
            sx += len[i] * Math.cos(h[i]);
            sy += len[i] * Math.sin(h[i]);
        }
        double netDisplacement = Math.toDegrees(Math.atan2(sy, sx));
        assertThat(netDisplacement - 30)
                .as("what a net displacement would give")
                .isGreaterThan(2.0);
        DeadReckoning.RobustDirection d = DeadReckoning.robustDirection(h, len, n);
        assertThat(Math.toDegrees(d.direction())).isCloseTo(30, within(0.3));
        assertThat(d.outliers()).isEqualTo(12);
        assertThat(Math.toDegrees(d.scatter())).isBetween(0.7, 1.4);
        // independent 1 deg scatter over 88 steps: 0.11 deg
        assertThat(Math.toDegrees(d.standardError())).isBetween(0.05, 0.2);
    }

    @Test
    void tiltWithWalkingAccelerationsStaysOutOfTheHeading() {
        // strong forward acceleration in phase with the vertical one: the extremum's own mean would tilt w
        Gait g = Gait.normal().withAmplitude(3.0, 2.5, 1.2).withTilt(12, -8);
        for (double heading : new double[] {0, 45, 90, 135, 180, 225, 270, 315}) {
            SyntheticWalk.Result w = SyntheticWalk.straight(40, heading, g, 3);
            Trajectory t = prepare(w.exfil(0x8001, 1)).trajectory(TrajectoryParams.defaults());
            double h = Math.toDegrees(Math.atan2(t.endEast(), t.endNorth()));
            assertThat(Math.abs(Math.IEEEremainder(h - heading, 360)))
                    .as("heading %s", heading)
                    .isLessThan(1.0);
        }
    }

    /**
     * A bout's first and last steps have no whole stride around them: their own two extrema point 4-5 deg off with
     * the pelvis' stride-frequency roll. Taken with their contiguous neighbour (and the swing of the two steps on that
     * side out, as beside a hole) they point along the walk too.
     */
    @Test
    void aBoutsFirstAndLastStepsKeepTheStridesHeading() {
        Gait g = Gait.normal().withRollOscillation(3);
        for (long seed : new long[] {13, 14}) {
            SyntheticWalk.Result w = SyntheticWalk.straight(30, 30, g, seed);
            Trajectory t = prepare(w.exfil(0x8001, 1)).trajectory(TrajectoryParams.defaults());
            for (int i : new int[] {0, 1, t.count() - 2, t.count() - 1}) {
                assertThat(Math.abs(Math.IEEEremainder(t.headingDeg()[i] - 30, 360)))
                        .as("seed %d step %d of %d", seed, i, t.count())
                        .isLessThan(2.0);
            }
        }
    }

    /**
     * The pelvis rolls at the stride frequency (3 deg): each step's own two extrema point 4-5 deg to one side,
     * alternately left and right. A step beside a lost step has no stride around it; the two steps on its other
     * side give the swing, and the lost step's interpolated heading follows, instead of pointing off by the swing.
     */
    @Test
    void stepsBesideALostStepKeepTheStridesHeading() {
        Gait g = Gait.normal().withRollOscillation(3);
        SyntheticWalk.Result w = SyntheticWalk.straight(60, 30, g, 13);
        List<Message> all = w.exfil(0x8001, 1);
        org.netconsole.core.step.DetectedSteps st = prepare(all).steps();
        java.util.SortedSet<Long> drop = new java.util.TreeSet<>(java.util.Comparator.reverseOrder());
        for (int i = 10; i < st.count() - 10; i += 15) { // both extrema of single steps
            drop.add(st.maxima().get(i).seq());
            drop.add(st.minima().get(i).seq());
        }
        List<Message> lossy = new ArrayList<>(all);
        for (long q : drop) {
            lossy.remove((int) q);
        }
        for (List<Message> msgs : List.of(all, lossy)) {
            Trajectory t = prepare(msgs).trajectory(TrajectoryParams.defaults());
            double worst = 0;
            for (int i = 2; i < t.count() - 2; i++) { // a bout's first and last steps are no swing of the gait
                worst = Math.max(worst, Math.abs(Math.IEEEremainder(t.headingDeg()[i] - 30, 360)));
            }
            assertThat(worst)
                    .as("worst step heading error, %d steps inferred", t.interpolatedCount())
                    .isLessThan(2.5);
        }
    }

    @Test
    void lostLinesAreCompensatedAndMarked() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(new Segment(1, 0, false), new Segment(60, 3, true), new Segment(1, 0, false)),
                0,
                g,
                false,
                11,
                0,
                0,
                null);
        List<Message> all = w.exfil(0x8001, 1);
        List<Message> lossy = new ArrayList<>(all);
        // a 40-line contiguous gap in the middle and every 37th line elsewhere
        int mid = all.size() / 2;
        lossy.subList(mid, mid + 40).clear();
        for (int i = lossy.size() - 1; i > 0; i--) {
            if (i % 37 == 0) {
                lossy.remove(i);
            }
        }
        double k = kFromStraight(g);
        PreparedSession full = prepare(all);
        PreparedSession lost = prepare(lossy);
        Trajectory tf = full.trajectory(TrajectoryParams.defaults().withK(k));
        Trajectory tl = lost.trajectory(TrajectoryParams.defaults().withK(k));
        assertThat(lost.report().missing()).isGreaterThan(40);
        assertThat(tl.interpolatedCount()).isGreaterThan(20);
        assertThat(tl.count()).isCloseTo(tf.count(), within(3));
        assertThat(tl.distanceM()).isCloseTo(w.trueDistance(), within(0.02 * w.trueDistance()));
        double endErr = Math.hypot(
                tl.endEast() - w.east()[w.east().length - 1], tl.endNorth() - w.north()[w.north().length - 1]);
        assertThat(endErr).isLessThan(0.02 * w.trueDistance());
    }

    @Test
    void scatteredLossesWithSingleSurvivorsKeepTheStepCount() {
        // Bursty links lose runs of lines and let single lines through between them; a surviving
        // extremum whose partner is lost pairs with nothing, yet the subject walked across the holes.
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(new Segment(1, 0, false), new Segment(60, 2, true), new Segment(1, 0, false)),
                0,
                g,
                false,
                13,
                0,
                0,
                null);
        List<Message> all = w.exfil(0x8001, 1);
        int full = prepare(all).table().size();
        int[][] patterns = {{1, -2, 3, -1, 4}, {2, -1, 2, -1, 2, -1, 2}, {3, -1, 3, -1, 3}, {1, -1, 1, -1, 1, -1, 1}};
        for (int[] pattern : patterns) {
            for (double at : new double[] {15, 30.3, 45.6}) {
                PreparedSession lost = prepare(lose(all, w, at, pattern));
                assertThat(lost.table().size())
                        .as("pattern %s at %s s", java.util.Arrays.toString(pattern), at)
                        .isBetween(full - 1, full + 1);
            }
        }
    }

    /**
     * Holes walked through with a whole step and a lone extremum surviving between them (the independent
     * generator's field K walk: lines 164, 167-169 and 171-174 lost): fewer lines lost than a long hole, yet the
     * survivors' time is walked too; counting the holes' own time alone gave one step too few there (K +1%).
     */
    @Test
    void holesWithWalkingSurvivorsBetweenThemAreWalkedAcrossTheSurvivorsToo() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(new Segment(1, 0, false), new Segment(60, 2, true), new Segment(1, 0, false)),
                0,
                g,
                false,
                13,
                0,
                0,
                null);
        List<Message> all = w.exfil(0x8001, 1);
        int full = prepare(all).table().size();
        int[] pattern = {1, -2, 3, -1, 4};
        int shortBy = 0;
        for (double at : new double[] {15, 15.3, 30.3, 30.6, 45.6, 45.9}) {
            int n = prepare(lose(all, w, at, pattern)).table().size();
            assertThat(n).as("at %s s", at).isBetween(full - 1, full);
            shortBy += full - n;
        }
        // one phase of six still one short (the holes' edges: an orphan maximum before, a minimum after); the
        // holes' own time alone left four of six short
        assertThat(shortBy).as("phases one step short").isLessThanOrEqualTo(1);
    }

    /**
     * A 40-line hole in a circle walked at 20 deg/s (about 200 deg of it lost): the lost steps keep turning the way
     * the steps around the hole turn, so the walk after the circle starts where it should; along the shorter arc
     * they walked a chord across the circle and shifted all that followed by metres.
     */
    @Test
    void stepsLostInACircleKeepTurning() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(
                        new Segment(2, 0, false),
                        new Segment(36, 20, true),
                        new Segment(20, 0, true),
                        new Segment(2, 0, false)),
                0,
                g,
                false,
                9,
                0,
                0,
                null);
        List<Message> all = w.exfil(0x8001, 1);
        List<Message> lossy = new ArrayList<>(all);
        int at = new Gaps().firstLineAfter(w, 18);
        lossy.subList(at, at + 40).clear();
        Trajectory full = prepare(all).trajectory(TrajectoryParams.defaults());
        Trajectory lost = prepare(lossy).trajectory(TrajectoryParams.defaults());
        assertThat(lost.interpolatedCount()).isGreaterThan(15);
        assertThat(Math.hypot(lost.endEast() - full.endEast(), lost.endNorth() - full.endNorth()))
                .isLessThan(1.5);
    }

    /**
     * The default method: the calibration walk's stride means through a conic; what the percentile method refuses
     * as no circle (a third of a turn) it refuses too.
     */
    @Test
    void theCircleMethodFitsTheStrideMeansAndRefusesWhatPercentileRefuses() {
        PreparedSession s = prepare(markedCircleWalk(
                List.of(
                        new Segment(2, 0, false),
                        new Segment(36, 20, true),
                        new Segment(2, 0, false),
                        new Segment(20, 0, true),
                        new Segment(2, 0, false)),
                60,
                38 * 30,
                9));
        assertThat(s.calibrateFromWalk(CompassCalibrator.Method.CIRCLE).method())
                .isEqualTo("circle");
        assertThat(s.calibrateFromWalk(CompassCalibrator.Method.PERCENTILE).method())
                .isEqualTo("percentile");
        assertThat(s.calibrate(2, 20, CompassCalibrator.Method.CIRCLE).method()).isEqualTo("circle");
        assertThatThrownBy(() -> s.calibrate(2, 8.5, CompassCalibrator.Method.PERCENTILE))
                .isInstanceOf(org.netconsole.core.heading.CalibrationException.class);
        assertThatThrownBy(() -> s.calibrate(2, 8.5, CompassCalibrator.Method.CIRCLE))
                .isInstanceOf(org.netconsole.core.heading.CalibrationException.class);
    }

    @Test
    void standingMakesNoStepsAndNoDistance() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(new Segment(20, 0, true), new Segment(30, 0, false), new Segment(20, 0, true)),
                90,
                g,
                false,
                5,
                0,
                0,
                null);
        PreparedSession s = prepare(w.exfil(0x8001, 1));
        assertThat(s.steps().count()).isBetween(w.trueSteps() - 2, w.trueSteps() + 1);
        assertThat(s.steps().rejectedTotal()).isGreaterThan(0);
        assertThat(s.table().stops()).hasSize(1);
        assertThat(s.table().stops().get(0).durationS()).isGreaterThan(25);
    }

    @Test
    void rawModeDetectsTheSameStepsAsOnBoardExtrema() {
        Gait g = Gait.normal();
        List<Segment> segs = List.of(new Segment(1, 0, false), new Segment(30, 0, true), new Segment(1, 0, false));
        SyntheticWalk.Result ext = SyntheticWalk.generate(segs, 10, g, false, 9, 0, 0, null);
        SyntheticWalk.Result raw = SyntheticWalk.generate(segs, 10, g, true, 9, 0, 0, null);
        PreparedSession a = prepare(ext.exfil(0x8001, 1));
        PreparedSession b = prepare(raw.exfil(0x8001, 1));
        assertThat(b.steps().count()).isEqualTo(a.steps().count());
        assertThat(b.table().factorSum())
                .isCloseTo(a.table().factorSum(), within(0.01 * a.table().factorSum()));
    }

    @Test
    void knobsChangeOnlyWhatTheyShould() {
        SyntheticWalk.Result w = SyntheticWalk.straight(50, 0, Gait.normal(), 2);
        PreparedSession s = prepare(w.exfil(0x8001, 1));
        Trajectory a = s.trajectory(TrajectoryParams.defaults());
        Trajectory b = s.trajectory(TrajectoryParams.defaults().withK(0.55 * 2));
        assertThat(b.distanceM()).isCloseTo(2 * a.distanceM(), within(1e-9));
        Trajectory c = s.trajectory(TrajectoryParams.defaults().withAngles(10, 80));
        assertThat(c.headingDeg()[5])
                .isCloseTo(org.netconsole.core.heading.Angles.deg360(a.headingDeg()[5] + 90), within(1e-6));
        Trajectory d = s.trajectory(TrajectoryParams.defaults().withStart(100, -50));
        assertThat(d.east()[0] - a.east()[0]).isCloseTo(100, within(1e-9));
        assertThat(d.north()[0] - a.north()[0]).isCloseTo(-50, within(1e-9));
        assertThat(s.trajectory(TrajectoryParams.defaults().withCalibration(new CompassCalibration(1, 1, 0, 0, "x")))
                        .east())
                .containsExactly(a.east());
    }

    @Test
    void linesLostWhileStandingAreNotFilledWithSteps() {
        Gaps g = new Gaps();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(new Segment(20, 0, true), new Segment(30, 0, false), new Segment(20, 0, true)),
                0,
                Gait.normal(),
                false,
                5,
                0,
                0,
                null);
        List<Message> all = w.exfil(0x8001, 1);
        int standing = g.firstLineAfter(w, 35.0);
        List<Message> lossy = new ArrayList<>(all);
        lossy.subList(standing, standing + 30).clear(); // 30 noise extrema lost in the middle of the stand
        PreparedSession full = prepare(all);
        PreparedSession lost = prepare(lossy);
        assertThat(lost.report().missing()).isEqualTo(30);
        assertThat(lost.table().inferredSteps()).isZero();
        assertThat(lost.table().receivedSteps()).isEqualTo(full.table().receivedSteps());
        assertThat(lost.table().stops()).hasSize(1);
    }

    /** {@code all} from the first line after {@code at} s on: runs of lost (positive) and surviving (negative) lines. */
    private static List<Message> lose(List<Message> all, SyntheticWalk.Result w, double at, int[] pattern) {
        List<Message> lossy = new ArrayList<>(all);
        int i = new Gaps().firstLineAfter(w, at);
        List<Integer> drop = new ArrayList<>();
        for (int run : pattern) {
            for (int j = 0; j < Math.abs(run); j++, i++) {
                if (run > 0) {
                    drop.add(i);
                }
            }
        }
        for (int d = drop.size() - 1; d >= 0; d--) {
            lossy.remove((int) drop.get(d));
        }
        return lossy;
    }

    /** A walk of {@code segs} with 5/-3/1 uT of hard iron, its calibration marks at ticks {@code start} and {@code end}. */
    private static List<Message> markedCircleWalk(List<Segment> segs, int start, int end, long seed) {
        List<int[]> marks =
                List.of(new int[] {start, Line.Event.CALIBRATION_START}, new int[] {end, Line.Event.CALIBRATION_END});
        Gait g = Gait.normal().withHardIron(5, -3, 1, 1.0, 1.0);
        return new ArrayList<>(
                SyntheticWalk.generate(segs, 0, g, false, seed, 0, 0, marks).exfil(0x8001, 1));
    }

    /** Loses the 'E' lines of this code. */
    private static void dropMarks(List<Message> msgs, int code) {
        msgs.removeIf(m -> m instanceof Message.Exfil x && x.line() instanceof Line.Event e && e.code() == code);
    }

    /** Finds lines by time in a synthetic walk. */
    private static final class Gaps {
        int firstLineAfter(SyntheticWalk.Result w, double seconds) {
            for (int i = 0; i < w.lines().size(); i++) {
                if (w.lines().get(i).tick() >= seconds * SyntheticWalk.RATE) {
                    return i;
                }
            }
            throw new IllegalArgumentException("no line after " + seconds + " s");
        }
    }

    /**
     * A 40-line hole right after the start mark swallows the first 200 deg of the calibration circle with no received
     * step before it: the steps inferred there walked the circle, turning at its rate, not a 14 m straight line off
     * the first received step's heading.
     */
    @Test
    void stepsLostAtTheCalibrationCirclesStartKeepTurningWithIt() {
        List<Segment> segs = List.of(
                new Segment(3, 0, false),
                new Segment(36, 20, true),
                new Segment(3, 0, false),
                new Segment(20, 0, true),
                new Segment(2, 0, false));
        List<Message> all = markedCircleWalk(segs, 90, 39 * 30, 17);
        List<Message> lossy = new ArrayList<>(all);
        int mark = 0;
        while (!(lossy.get(mark) instanceof Message.Exfil x && x.line() instanceof Line.Event)) {
            mark++;
        }
        lossy.subList(mark + 1, mark + 41).clear();
        Trajectory full = prepare(all).trajectory(TrajectoryParams.defaults());
        PreparedSession holed = prepare(lossy);
        assertThat(holed.calibrationSpanS()).isPresent();
        Trajectory lost = holed.trajectory(TrajectoryParams.defaults());
        assertThat(lost.interpolatedCount()).isGreaterThan(15);
        assertThat(lost.timeS()[0])
                .isLessThan(5.0); // the hole's steps are on the circle, before its first received one
        // 2.2 m (the circle's calibration from the part that arrived); 22 m with the hole walked straight
        assertThat(Math.hypot(lost.endEast() - full.endEast(), lost.endNorth() - full.endNorth()))
                .isLessThan(3.0);
    }

    @Test
    void aLostCalibrationEndIsFoundFromTheTurn() {
        // a little more than one turn (390 degrees), as a walker closing the circle does
        List<Segment> segs = List.of(
                new Segment(2, 0, false),
                new Segment(26, 15, true),
                new Segment(1, 0, false),
                new Segment(30, 0, true),
                new Segment(2, 0, false));
        List<Message> msgs = markedCircleWalk(segs, 60, 28 * 30, 8);
        PreparedSession both = prepare(msgs);
        dropMarks(msgs, Line.Event.CALIBRATION_END);
        PreparedSession lone = prepare(msgs);
        TimeSpan a = both.calibrationSpanS().orElseThrow();
        TimeSpan b = lone.calibrationSpanS().orElseThrow();
        assertThat(b.fromS()).isEqualTo(a.fromS());
        assertThat(b.toS()).isBetween(a.fromS() + 23, a.toS()); // one full turn at 15 deg/s takes 24 s
        assertThat(lone.calibrateFromWalk(org.netconsole.core.heading.CompassCalibrator.Method.PERCENTILE)
                        .xoff())
                .isCloseTo(
                        both.calibrateFromWalk(org.netconsole.core.heading.CompassCalibrator.Method.PERCENTILE)
                                .xoff(),
                        within(0.5));
    }

    @Test
    void aLostEndOfACircleWalkedTwiceIsFoundAtThePauseAfterIt() {
        // two turns at 20 deg/s (36 s), a 3 s pause, then straight on: the first whole turn is not the end
        List<Segment> segs = List.of(
                new Segment(2, 0, false),
                new Segment(36, 20, true),
                new Segment(3, 0, false),
                new Segment(30, 0, true),
                new Segment(2, 0, false));
        List<Message> msgs = markedCircleWalk(segs, 60, 38 * 30, 9);
        dropMarks(msgs, Line.Event.CALIBRATION_END);
        TimeSpan b = prepare(msgs).calibrationSpanS().orElseThrow();
        assertThat(b.fromS()).isEqualTo(2.0);
        assertThat(b.toS()).isBetween(37.0, 39.0); // the bout's last extremum, not 20 s (the first whole turn)
    }

    /**
     * The circle walked once each way (400 deg at 20 deg/s, then 400 deg back), its end mark lost: the net turn comes
     * back to nought, and the span is still the whole figure of eight, not its first direction.
     */
    @Test
    void aLostEndOfACircleWalkedBothWaysIsFoundAtThePauseAfterIt() {
        TimeSpan b = bothWaysLostEnd(new Segment(3, 0, false));
        assertThat(b.fromS()).isEqualTo(2.0);
        assertThat(b.toS()).isBetween(41.0, 43.0);
    }

    /** As above, walked straight on from the second direction without a pause: its last whole turn ends it. */
    @Test
    void aLostEndOfACircleWalkedBothWaysAndOnIsTheSecondWaysLastWholeTurn() {
        TimeSpan b = bothWaysLostEnd(null);
        assertThat(b.fromS()).isEqualTo(2.0);
        assertThat(b.toS()).isBetween(39.0, 42.5); // one whole turn back: 18 s into the second direction's 20
    }

    /**
     * Two turns each way of a 3 m circle at 0.8 m/s (15.3 deg/s: 47 s a direction, 94 s in all, over the one-way
     * {@code MAX_CIRCLE_S}), its end mark lost, a pause after it: each direction gets the one-way limit, so the span
     * ends at the pause, not where the one-way limit cut it off (91 s) as walked on.
     */
    @Test
    void aLostEndOfALongCircleWalkedBothWaysIsFoundAtThePauseAfterIt() {
        List<Segment> segs = List.of(
                new Segment(2, 0, false),
                new Segment(47, 15.3, true),
                new Segment(47, -15.3, true),
                new Segment(3, 0, false),
                new Segment(30, 0, true),
                new Segment(2, 0, false));
        List<Message> msgs = markedCircleWalk(segs, 60, 96 * 30, 9);
        dropMarks(msgs, Line.Event.CALIBRATION_END);
        TimeSpan b = prepare(msgs).calibrationSpanS().orElseThrow();
        assertThat(b.fromS()).isEqualTo(2.0);
        assertThat(b.toS()).isBetween(95.0, 97.0);
    }

    /** The span found for a both-ways circle whose end mark was lost, {@code pause} (null: none) before the walk. */
    private static TimeSpan bothWaysLostEnd(Segment pause) {
        List<Segment> segs = new ArrayList<>(
                List.of(new Segment(2, 0, false), new Segment(20, 20, true), new Segment(20, -20, true)));
        if (pause != null) {
            segs.add(pause);
        }
        segs.add(new Segment(30, 0, true));
        segs.add(new Segment(2, 0, false));
        List<Message> msgs = markedCircleWalk(segs, 60, 42 * 30, 9);
        dropMarks(msgs, Line.Event.CALIBRATION_END);
        return prepare(msgs).calibrationSpanS().orElseThrow();
    }

    /**
     * A circle walked twice and the walk straight on from it without a pause, its end mark lost: the circle
     * ends where the heading last completed a whole turn, not at the first (half the circle) nor at the bout's
     * end (the straight walk in the circle).
     */
    @Test
    void aLostEndOfACircleWalkedOnWithoutAPauseIsItsLastWholeTurn() {
        List<Segment> segs = List.of(
                new Segment(2, 0, false),
                new Segment(36, 20, true),
                new Segment(30, 0, true),
                new Segment(2, 0, false));
        List<Message> msgs = markedCircleWalk(segs, 60, 38 * 30, 9);
        dropMarks(msgs, Line.Event.CALIBRATION_END);
        TimeSpan b = prepare(msgs).calibrationSpanS().orElseThrow();
        assertThat(b.fromS()).isEqualTo(2.0);
        assertThat(b.toS()).isBetween(36.5, 39.5);
    }

    /**
     * Issue 12 section 2: a 40-line hole took the start mark and the first seconds of a two-turn circle.
     * The calibration walk is still the whole bout up to the end mark, hole included (the start mark lies
     * in it), not the last full turn: the first turn's steps are no part of the K walk.
     */
    @Test
    void aStartMarkLostInAHoleKeepsTheWholeTwoTurnCircle() {
        // the hole: 40 consecutive lines from just before the start mark
        MarkHole h = MarkHole.of(circleStandWalk(30, 3), Line.Event.CALIBRATION_START, -5);
        assertThat(h.holed().toS()).isEqualTo(h.span().toS());
        assertThat(h.holed().fromS())
                .as("span start")
                .isLessThanOrEqualTo(h.span().fromS() + 0.1)
                .isGreaterThan(h.span().fromS() - 2);
        assertThat(h.kRatio(50)).isCloseTo(1, within(0.01));
    }

    /** A 24 s calibration circle turning at {@code turnDegS}, a stand, a 30 s straight walk, both marks. */
    private static List<Message> circleStandWalk(double turnDegS, double standS) {
        Gait g = Gait.normal().withHardIron(5, -3, 1, 1.0, 1.0);
        List<Segment> segs = List.of(
                new Segment(3, 0, false),
                new Segment(24, turnDegS, true),
                new Segment(standS, 0, false),
                new Segment(30, 0, true),
                new Segment(3, 0, false));
        List<int[]> marks =
                List.of(new int[] {90, Line.Event.CALIBRATION_START}, new int[] {27 * 30, Line.Event.CALIBRATION_END});
        return new ArrayList<>(
                SyntheticWalk.generate(segs, 0, g, false, 8, 0, 0, marks).exfil(0x8001, 1));
    }

    /** A session with both marks, and the same with a 40-line hole over the mark {@code code}; their spans. */
    private record MarkHole(PreparedSession both, PreparedSession lone, TimeSpan span, TimeSpan holed) {
        static MarkHole of(List<Message> msgs, int code, int from) {
            int at = -1;
            for (int i = 0; i < msgs.size(); i++) {
                if (msgs.get(i) instanceof Message.Exfil x && x.line() instanceof Line.Event e && e.code() == code) {
                    at = i;
                }
            }
            List<Message> lossy = new ArrayList<>(msgs);
            lossy.subList(at + from, at + from + 40).clear();
            PreparedSession both = prepare(msgs);
            PreparedSession lone = prepare(lossy);
            return new MarkHole(
                    both,
                    lone,
                    both.calibrationSpanS().orElseThrow(),
                    lone.calibrationSpanS().orElseThrow());
        }

        /** K of the holed session over K of the whole one, for a walk of {@code metres}. */
        double kRatio(double metres) {
            return DeadReckoning.calibrateK(lone, metres) / DeadReckoning.calibrateK(both, metres);
        }
    }

    /**
     * Issue 12 section 2: a 40-line hole took the circle's last steps, its end mark, the stand and the straight
     * walk's first steps. The mark lies inside the hole, not beyond it: the steps inferred at the walk's side of the
     * hole are the walk's (before, the span ran to the hole's far side and left them out of K).
     */
    @Test
    void anEndMarkLostInAHoleThatRunsIntoTheWalkEndsTheCircleInsideIt() {
        // a short stand (1.5 s), so that the hole runs into the walk
        MarkHole h = MarkHole.of(circleStandWalk(15, 1.5), Line.Event.CALIBRATION_END, -8);
        assertThat(h.holed().fromS()).isEqualTo(h.span().fromS());
        assertThat(h.holed().toS())
                .as("span end, the mark at %.2f s", h.span().toS())
                .isBetween(h.span().toS() - 1.5, h.span().toS() + 3.0);
        assertThat(h.kRatio(21)).isCloseTo(1, within(0.02));
    }

    /**
     * Issue 12 section 2: a 40-line hole swallowed the end of a stand and the first seconds of the walk
     * after it. Its lost lines are more than walking writes in that time and fewer than standing does, so
     * part of it was walked: those steps are inferred (before, lines lost before a bout's first received
     * step were all taken as standing, and the walk came out several steps short).
     */
    @Test
    void aHoleOverAStandAndAWalksStartHoldsTheStepsWalkedInIt() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(
                        new Segment(3, 0, false),
                        new Segment(20, 0, true),
                        new Segment(6, 0, false),
                        new Segment(25, 0, true),
                        new Segment(4, 0, false)),
                0,
                g,
                false,
                23,
                0,
                0,
                null);
        // the hole: from 2 s before the second walk starts (at 29 s), 40 lines
        PreparedSession holed = holedAsLossless(w.exfil(0x8001, 1), (int) (27 * SyntheticWalk.RATE));
        Trajectory t = holed.trajectory(TrajectoryParams.defaults());
        assertInferredOutside(t, 23.5, 28.5);
    }

    /**
     * Issue 12 section 2 on made-up lines: a stand writes noise extrema at 0.5 a tick in its middle, but only 0.25 in
     * the 1.5 s after a walk (the body settling) and before the next (the weight shift). A 40-line hole over a short
     * stand between two walks and the second walk's start holds those thin edges. Weighed at the middle's rate (the
     * session's standing rate) its lines would say three steps more were walked; the session's received bout edges
     * (before the first walk, after the last) say how thin a stand's edges are.
     */
    @Test
    void aHoleOverAStandsThinEdgesHoldsTheStepsWalkedInIt() {
        List<Line> lines = new ArrayList<>();
        lines.add(new Line.Header(0, 0x8001, 3000, 0, 0, 1000));
        int t = stand(lines, 0, 180, false, true);
        t = walk(lines, t, 600);
        t = stand(lines, t, 90, true, true);
        t = walk(lines, t, 600);
        stand(lines, t, 360, true, false);
        List<Message> all = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            all.add(new Message.Exfil(101, 0x8001, 1, 1, i, lines.get(i)));
        }
        holedAsLossless(all, 790);
    }

    /** {@code all} with 40 lines lost from tick {@code fromTick}: steps inferred, as many steps as without loss (+-1). */
    private static PreparedSession holedAsLossless(List<Message> all, int fromTick) {
        PreparedSession full = prepare(all);
        int from = -1;
        for (int i = 0; i < all.size() && from < 0; i++) {
            if (all.get(i) instanceof Message.Exfil x && x.line().tick() >= fromTick) {
                from = i;
            }
        }
        List<Message> lossy = new ArrayList<>(all);
        lossy.subList(from, from + 40).clear();
        PreparedSession holed = prepare(lossy);
        assertThat(holed.table().inferredSteps()).as("steps inferred").isPositive();
        assertThat(holed.table().size())
                .as("steps, lossless %d", full.table().size())
                .isBetween(full.table().size() - 1, full.table().size() + 1);
        return holed;
    }

    /** Standing noise from tick t for n ticks: pairs of small extrema, thinner in the 45 ticks beside a walk. */
    private static int stand(List<Line> out, int t, int n, boolean afterWalk, boolean beforeWalk) {
        int q = t;
        while (q + 4 <= t + n) {
            boolean thin = (afterWalk && q < t + 45) || (beforeWalk && q >= t + n - 45);
            out.add(new Line.Sample(Line.SampleKind.MAX, q, -90, -30, 1002 + q % 3, 2000, 0, 4000));
            out.add(new Line.Sample(Line.SampleKind.MIN, q + (thin ? 4 : 2), -90, -30, 998 - q % 2, 2000, 0, 4000));
            q += thin ? 8 : 4;
        }
        return t + n;
    }

    /** Walking from tick t for n ticks: a step every 16 ticks, its heel strike's maximum and the dip, swaying. */
    static int walk(List<Line> out, int t, int n) {
        for (int q = t, s = 0; q + 16 <= t + n; q += 16, s++) {
            int sway = s % 2 == 0 ? 60 : -60;
            out.add(new Line.Sample(Line.SampleKind.MAX, q + 4, -150, sway, 1250, 2000, 0, 4000));
            out.add(new Line.Sample(Line.SampleKind.MIN, q + 12, -60, -sway, 750, 2000, 0, 4000));
        }
        return t + n;
    }

    /**
     * Steps whose lines are lost at the edges of walking bouts (the last step's minimum before a
     * stop, the first step's minimum after it, the session's last) are inferred, and on their own side of
     * the stop: a calibration walk's end mark often falls in such a stop, and calibrate-k must not
     * count a step of the circle as one of the walk.
     */
    @Test
    void stepsLostAtTheEdgesOfWalkingBoutsAreInferredOnTheirOwnSide() {
        Gait g = Gait.normal();
        SyntheticWalk.Result w = SyntheticWalk.generate(
                List.of(
                        new Segment(2, 0, false),
                        new Segment(20, 0, true),
                        new Segment(6, 0, false),
                        new Segment(20, 0, true),
                        new Segment(4, 0, false)),
                0,
                g,
                false,
                21,
                0,
                0,
                null);
        List<Message> all = w.exfil(0x8001, 1);
        PreparedSession full = prepare(all);
        org.netconsole.core.step.DetectedSteps st = full.steps();
        int last = st.count() - 1;
        int endOfFirst = -1;
        for (int i = 0; i < last; i++) {
            if (st.minima().get(i + 1).tick() - st.minima().get(i).tick() > 3 * SyntheticWalk.RATE) {
                endOfFirst = i;
            }
        }
        assertThat(endOfFirst).isPositive();
        // lineSeq is the index in the list of lines
        java.util.SortedSet<Long> drop = new java.util.TreeSet<>(java.util.Comparator.reverseOrder());
        drop.add(st.minima().get(endOfFirst).seq());
        drop.add(st.minima().get(endOfFirst + 1).seq());
        for (int lostEnd = 0; lostEnd < 2; lostEnd++) { // the two around the stop, then also the last
            if (lostEnd == 1) {
                drop.add(st.minima().get(last).seq());
            }
            List<Message> lossy = new ArrayList<>(all);
            for (long q : drop) {
                lossy.remove((int) q);
            }
            Trajectory t = prepare(lossy).trajectory(TrajectoryParams.defaults());
            assertThat(t.count()).isEqualTo(full.table().size());
            assertThat(t.interpolatedCount()).isEqualTo(2 + lostEnd);
            assertInferredOutside(t, 22.5, 27.5);
            assertThat(t.timeS()[t.count() - 1]).isLessThan(48.0);
        }
    }

    private static void assertInferredOutside(Trajectory t, double fromS, double toS) {
        for (int i = 0; i < t.count(); i++) {
            if (t.interpolated()[i]) {
                double ts = t.timeS()[i];
                assertThat(ts < fromS || ts > toS)
                        .as("inferred step %d at %.2f s is not in the stop", i, ts)
                        .isTrue();
            }
        }
    }
}
