package org.netconsole.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.sensor.BodyIron;
import org.netconsole.sim.sensor.BodyMotion;
import org.netconsole.sim.sensor.Mounting;
import org.netconsole.sim.walker.GaitShape;
import org.netconsole.sim.walker.Walk;

/** The simulated signals obey the physics the PC side relies on. */
class PhysicsTest {
    private static final double G = 9.80665;

    @Test
    void theTrunkDoesNotSpinWhereThePathAfterTheCalibrationCircleRestartsItsHeading() {
        // the circle ends at 90 + 720 deg and the walk starts at 90: the same attitude. The sensor's lever arm
        // (omega^2 r, alpha r) stays that of the gait's pelvic rotation, under half a g (2.3 m/s^2 at most as the
        // rotation relaxes in the lead-out), through the junction (seed 4's sample beside it read 2.9e5 m/s^2, clipped
        // to 2 g: a 129 mg extremum pair in the stand, one step too many)
        for (long seed = 1; seed <= 8; seed++) {
            ScenarioSpec spec = ScenarioSpec.building();
            spec = spec.withCircle(Scenarios.drawCircle(spec, Rng.stream(seed, "calibration-circle")));
            GaitShape shape = GaitShape.typical(spec.subject().placement(), Rng.stream(seed, "shape"));
            Walk walk = Walk.generate(Scenarios.layout(spec).plan(), spec.subject(), shape, Rng.stream(seed, "gait"));
            double lever = spec.subject().placement().leverArmM();
            double worst = 0;
            for (double t = walk.calibrationEndT() - 2; t < walk.calibrationEndT() + 1; t += 1.0 / 960) {
                double a = BodyMotion.leverArmNed(walk, t, lever, BodyMotion.bodyToNed(walk, t))
                        .norm();
                worst = Math.max(worst, a);
            }
            assertThat(worst).as("seed %d: %.3f", seed, worst).isLessThan(0.5 * G);
        }
    }

    /** All lines of a clean run by lineSeq (the clean profile delivers every line). */
    static TreeMap<Integer, Line> lines(SimulationResult r) {
        TreeMap<Integer, Line> m = new TreeMap<>();
        for (Message.Exfil x : CaptureDecoding.of(r.relayCapture()).of(Message.Exfil.class)) {
            m.put(x.lineSeq(), x.line());
        }
        return m;
    }

    static List<Line.Sample> extrema(SimulationResult r, Line.SampleKind kind) {
        List<Line.Sample> out = new ArrayList<>();
        for (Line l : lines(r).values()) {
            if (l instanceof Line.Sample s && s.sampleKind() == kind) {
                out.add(s);
            }
        }
        return out;
    }

    /**
     * A true step's extremum pair (mg): the highest maximum in its first half, the lowest minimum after its first
     * quarter (the moving average lags by 3.5 samples); MIN_VALUE / MAX_VALUE where none.
     */
    static int[] pair(GroundTruth.StepTruth st, List<Line.Sample> max, List<Line.Sample> min) {
        int dur = st.endTick() - st.tick();
        int a0 = st.tick() - 2;
        int a1 = st.tick() + dur / 2 + 4;
        int m0 = st.tick() + dur / 4 + 2;
        int m1 = st.endTick() + 4;
        return new int[] {
            max.stream()
                    .filter(s -> s.tick() >= a0 && s.tick() <= a1)
                    .mapToInt(Line.Sample::az)
                    .max()
                    .orElse(Integer.MIN_VALUE),
            min.stream()
                    .filter(s -> s.tick() >= m0 && s.tick() <= m1)
                    .mapToInt(Line.Sample::az)
                    .min()
                    .orElse(Integer.MAX_VALUE)
        };
    }

    @Test
    void weinbergHoldsOnAverageOverTheTrueSteps() {
        ScenarioSpec spec = ScenarioSpec.straight(100);
        SimulationResult r = FieldTest.run(spec, 5, LossProfile.CLEAN, Dialect.TINYOS1);
        GroundTruth t = r.truth();
        List<Line.Sample> max = extrema(r, Line.SampleKind.MAX);
        List<Line.Sample> min = extrema(r, Line.SampleKind.MIN);
        double sum = 0;
        double dist = 0;
        int matched = 0;
        for (GroundTruth.StepTruth st : t.steps()) {
            if (st.calibration()) {
                continue;
            }
            int[] pair = pair(st, max, min);
            double amax = pair[0];
            double amin = pair[1];
            dist += st.lengthM();
            if (amax > Integer.MIN_VALUE && amin < Integer.MAX_VALUE && amax > amin) {
                sum += t.subject().k() * Math.pow((amax - amin) * G / 1000, 0.25);
                matched++;
            }
        }
        long walkSteps = t.steps().stream().filter(s -> !s.calibration()).count();
        assertThat(matched).isGreaterThan((int) (walkSteps * 8 / 10));
        // steps whose extrema were not found contribute nothing: compare per matched step
        assertThat(sum / matched)
                .isCloseTo(
                        dist / t.steps().stream().filter(s -> !s.calibration()).count(),
                        org.assertj.core.data.Percentage.withPercentage(3));
        // the truth's own noise-free amplitudes satisfy it closely
        double truthSum = t.steps().stream()
                .filter(s -> !s.calibration())
                .mapToDouble(s -> t.subject().k() * Math.pow(s.amplitudeMs2(), 0.25))
                .sum();
        assertThat(truthSum).isCloseTo(dist, org.assertj.core.data.Percentage.withPercentage(2));
    }

    /**
     * Every bout ends with a closing step: half the last step's length, the last step's duration,
     * ending where the plan puts the stop, swinging {@code Walk.CLOSING_SWING} of the bout's median step (not the
     * 1/16 Weinberg gives a half step: real bout ends swing 0.56-0.78 of the walk's median).
     */
    @Test
    void everyBoutEndsWithAHalfStepClosingStepAtItsStop() {
        GroundTruth t = FieldTest.run(ScenarioSpec.straight(75), 3, LossProfile.CLEAN, Dialect.TINYOS1)
                .truth();
        List<GroundTruth.StepTruth> st = t.steps();
        int closing = 0;
        for (int i = 0; i < st.size(); i++) {
            GroundTruth.StepTruth c = st.get(i);
            boolean boutEnd = i == st.size() - 1 || st.get(i + 1).tStartS() > c.tEndS() + 1e-6;
            assertThat(c.closing()).as("step %d", i).isEqualTo(boutEnd);
            if (!boutEnd) {
                continue;
            }
            closing++;
            GroundTruth.StepTruth last = st.get(i - 1);
            assertThat(c.tStartS()).isEqualTo(last.tEndS());
            assertThat(c.lengthM()).isCloseTo(0.5 * last.lengthM(), offset(1e-3));
            assertThat(c.tEndS() - c.tStartS()).isCloseTo(last.tEndS() - last.tStartS(), offset(1e-3));
            // the bout still ends at its stop
            GroundTruth.StopTruth stop = t.stops().get(closing);
            assertThat(Math.hypot(c.east() - stop.east(), c.north() - stop.north()))
                    .isLessThan(1e-3);
            assertThat(stop.tStartS()).isGreaterThan(c.tEndS());
            int from = i - 1;
            while (from > 0 && !st.get(from - 1).closing()) {
                from--;
            }
            double[] own = st.subList(from, i).stream()
                    .mapToDouble(GroundTruth.StepTruth::amplitudeMs2)
                    .sorted()
                    .toArray();
            double median = own[own.length / 2];
            assertThat(c.amplitudeMs2() / median).isCloseTo(Walk.CLOSING_SWING, offset(0.05));
        }
        assertThat(closing).isEqualTo(2); // the calibration circle and the walk
        assertThat(t.stepCount()).isEqualTo(st.size());
    }

    /**
     * The bout's end as real lower backs show it (mobgap HA001/MS001 Test5, docs/SIMULATOR.md "Bout end"): the pair
     * after the last regular heel strike and the closing step's pair swing 0.67-0.94 and 0.56-0.78 of the walk's
     * median pair, not the (0.8)^4 and (1/2)^4 that Weinberg gives a shortened last step and a half step.
     */
    @Test
    void theLastStepsSwingLikeARealBoutEnd() {
        SimulationResult r = FieldTest.run(ScenarioSpec.straight(75), 3, LossProfile.CLEAN, Dialect.TINYOS1);
        List<GroundTruth.StepTruth> st = r.truth().steps();
        List<Line.Sample> max = extrema(r, Line.SampleKind.MAX);
        List<Line.Sample> min = extrema(r, Line.SampleKind.MIN);
        double[] swing = new double[st.size()];
        for (int i = 0; i < st.size(); i++) {
            int[] pair = pair(st.get(i), max, min);
            swing[i] = pair[0] > Integer.MIN_VALUE && pair[1] < Integer.MAX_VALUE ? pair[0] - pair[1] : 0;
        }
        int last = st.size() - 1;
        assertThat(st.get(last).closing()).isTrue();
        double median = Arrays.stream(swing, last - 20, last - 2).sorted().toArray()[9];
        assertThat(swing[last - 1] / median).isBetween(0.6, 1.1);
        assertThat(swing[last] / median).isBetween(0.5, 0.85);
    }

    /**
     * Gait initiation as real lower backs show it (mobgap, 14 bouts from standing, tools/realgait/bout_ends.py; the
     * clean straight walks in brackets): the first heel strike arrests the fall of the first swing, its maximum rising
     * 0.46-0.92 of the walk's maxima over standing (median 0.70) and its pair swinging 0.59-1.00 of the walk's
     * (median 0.69), not the (0.8)^4 = 0.41 Weinberg gives the shorter first step (before: rise 0.13-0.47, swing
     * 0.30-0.58, so step detection took it for a weight shift); the fall before it reaches 0.47-0.52 of a walking dip.
     */
    @Test
    void theFirstHeelStrikeLandsLikeARealGaitInitiation() {
        SimulationResult r = FieldTest.run(ScenarioSpec.straight(75), 3, LossProfile.CLEAN, Dialect.TINYOS1);
        List<GroundTruth.StepTruth> st = r.truth().steps();
        List<Line.Sample> max = extrema(r, Line.SampleKind.MAX);
        List<Line.Sample> min = extrema(r, Line.SampleKind.MIN);
        List<Line.Sample> all = new ArrayList<>(max);
        all.addAll(min);
        int bouts = 0;
        for (int first = 0; first < st.size(); first++) {
            if (first > 0 && !st.get(first - 1).closing()) {
                continue;
            }
            int end = first;
            while (!st.get(end).closing()) {
                end++;
            }
            int tick = st.get(first).tick();
            // standing: the lines 2.5-0.7 s before the first heel strike (before the weight shift and the first swing)
            double standing = median(all.stream()
                    .filter(s -> s.tick() >= tick - 75 && s.tick() <= tick - 21)
                    .mapToDouble(Line.Sample::az)
                    .toArray());
            double[] rise = new double[end - first - 3];
            double[] swing = new double[rise.length];
            for (int i = first + 2; i < end - 1; i++) {
                int[] p = pair(st.get(i), max, min);
                rise[i - first - 2] = p[0] - standing;
                swing[i - first - 2] = p[0] - p[1];
            }
            int[] p = pair(st.get(first), max, min);
            assertThat((p[0] - standing) / median(rise))
                    .as("bout %d's first rise", bouts)
                    .isBetween(0.45, 1.0);
            assertThat((p[0] - p[1]) / median(swing))
                    .as("bout %d's first swing", bouts)
                    .isBetween(0.55, 1.05);
            bouts++;
            first = end;
        }
        assertThat(bouts).isEqualTo(2); // the calibration circle and the walk
    }

    @Test
    void verticalExcursionIsPhysical() {
        // Waist-worn accelerometers show about 0.1..0.4 g peak-to-peak of filtered vertical
        // acceleration in normal walking; cadence 1.6..2.1 steps/s.
        GroundTruth t = FieldTest.run(ScenarioSpec.straight(75), 3, LossProfile.CLEAN, Dialect.TINYOS1)
                .truth();
        double[] amps = t.steps().stream()
                .filter(s -> !s.calibration() && s.lengthM() > 0.6)
                .mapToDouble(GroundTruth.StepTruth::amplitudeMs2)
                .sorted()
                .toArray();
        double median = amps[amps.length / 2] / G;
        assertThat(median).isBetween(0.1, 0.4);
        double cadence = 1
                / t.steps().stream()
                        .filter(s -> !s.calibration())
                        .mapToDouble(s -> s.tEndS() - s.tStartS())
                        .average()
                        .orElseThrow();
        assertThat(cadence).isBetween(1.6, 2.1);
    }

    static double tiltCompensatedHeading(Line.Sample s, GroundTruth t) {
        double ax = s.ax();
        double ay = s.ay();
        double az = s.az();
        double n = Math.sqrt(ax * ax + ay * ay + az * az);
        double wx = ax / n;
        double wy = ay / n;
        double wz = az / n;
        double hz = wx * s.mx() + wy * s.my() + wz * s.mz();
        double hy = wy * s.mz() - wz * s.my();
        double hx = s.mx() - wx * hz;
        double h = Math.toDegrees(Math.atan2(hy, hx))
                + t.magnetic().declinationDeg()
                + t.mounting().headingCorrectionDeg();
        return ((h % 360) + 360) % 360;
    }

    static double[] headingErrors(SimulationResult r) {
        GroundTruth t = r.truth();
        // extrema during the straight walk itself (after the calibration circle, away from the stops)
        GroundTruth.StepTruth first =
                t.steps().stream().filter(s -> !s.calibration()).findFirst().orElseThrow();
        GroundTruth.StepTruth last = t.steps().get(t.steps().size() - 1);
        List<Double> err = new ArrayList<>();
        for (Line l : lines(r).values()) {
            if (l instanceof Line.Sample s
                    && s.isExtremum()
                    && s.tick() > first.endTick() + 30
                    && s.tick() < last.tick() - 30) {
                double e = tiltCompensatedHeading(s, t) - 90; // the walk heads east
                err.add(((e + 540) % 360) - 180);
            }
        }
        return err.stream().mapToDouble(Double::doubleValue).toArray();
    }

    static double median(double[] v) {
        double[] c = v.clone();
        Arrays.sort(c);
        return c[c.length / 2];
    }

    @Test
    void tiltCompensationRecoversTheHeadingWithoutBodyIron() {
        ScenarioSpec spec = ScenarioSpec.straight(75).withIron(BodyIron.none());
        double[] err = headingErrors(FieldTest.run(spec, 9, LossProfile.CLEAN, Dialect.TINYOS1));
        // Per extremum the gait (pelvic yaw, walking accelerations in the 8-sample mean) moves the
        // heading by a few degrees, but it averages out over the walk.
        double mean = Arrays.stream(err).average().orElseThrow();
        assertThat(mean).isBetween(-1.5, 1.5);
        double[] abs = Arrays.stream(err).map(Math::abs).toArray();
        assertThat(median(abs)).isLessThan(6);
    }

    @Test
    void bodyIronBiasesTheUncalibratedHeadingAsTheDistortionPredicts() {
        // 2.5 uT of hard iron along the forward axis and 4 % soft iron: facing east, the forward axis
        // sees little of the Earth field, so this shifts the heading by several degrees.
        BodyIron iron = new BodyIron(
                new org.netconsole.sim.sensor.Vec3(2.5, -1.0, 0.5),
                new org.netconsole.sim.sensor.Mat3(1.04, 0.01, 0, 0.01, 0.98, 0, 0, 0, 1.0));
        ScenarioSpec spec =
                ScenarioSpec.straight(75).withMounting(new Mounting(0, 0, 0)).withIron(iron);
        SimulationResult r = FieldTest.run(spec, 9, LossProfile.CLEAN, Dialect.TINYOS1);
        GroundTruth t = r.truth();
        // A level sensor facing east sees softIron * field + hardIron; the tilt compensation then
        // yields this heading error.
        org.netconsole.sim.sensor.Mat3 soft =
                org.netconsole.sim.sensor.Mat3.of(t.magnetic().softIron());
        double[] hard = t.magnetic().hardIronUt();
        var field = new org.netconsole.sim.sensor.EarthField(
                        t.magnetic().declinationDeg(),
                        t.magnetic().inclinationDeg(),
                        t.magnetic().totalFieldUt())
                .ned();
        var body = org.netconsole.sim.sensor.Mat3.rotZ(Math.toRadians(90)).transposeTimes(field);
        var m = soft.times(body).plus(new org.netconsole.sim.sensor.Vec3(hard[0], hard[1], hard[2]));
        double predicted =
                Math.toDegrees(Math.atan2(-m.y(), m.x())) + t.magnetic().declinationDeg() - 90;
        double mean = Arrays.stream(headingErrors(r)).average().orElseThrow();
        assertThat(Math.abs(predicted)).as("this seed's iron must matter").isGreaterThan(3.0);
        assertThat(mean).isCloseTo(predicted, org.assertj.core.data.Offset.offset(1.5));
    }
}
