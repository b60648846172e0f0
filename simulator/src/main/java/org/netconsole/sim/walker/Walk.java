package org.netconsole.sim.walker;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.sim.Rng;
import org.netconsole.sim.site.Path;
import org.netconsole.sim.site.Vec2;

/**
 * The subject's motion over time, generated from a {@link WalkPlan}: standing periods and walking
 * bouts made of steps. Within a step, the distance along the path follows a quintic Hermite curve
 * between heel strikes (continuous position, speed and acceleration, speed fastest at heel strike),
 * and the gait phase (0 at a heel strike, +1 per step) is likewise smooth, so that finite
 * differences of the position give bounded, physical accelerations.
 */
public final class Walk {
    /**
     * A true step: from heel strike {@code tStart} for {@code duration} s, from sStart along the path;
     * {@code closing} marks a bout's closing step (see {@link #CLOSING_FRACTION}).
     */
    public record Step(
            int index,
            double tStart,
            double duration,
            double sStart,
            double length,
            double pace,
            boolean calibration,
            int bout,
            boolean closing) {
        public double tEnd() {
            return tStart + duration;
        }

        public double sEnd() {
            return sStart + length;
        }
    }

    /**
     * Gait initiation: from standing over both feet, the first swing leg's toe-off starts the body moving; at the
     * first heel strike the pelvis lies midway between the feet, so it has travelled half the first step before
     * that heel strike, and it is already moving (docs/SIMULATOR.md "Bout start"). That travel belongs to the
     * bout's first step's record (its start point is where the pelvis stood), which keeps the true step count one
     * per heel strike as before.
     */
    static final double INITIATION_FRACTION = 0.5;

    /** A stand-still period (the start, a stop, the end). */
    public record Stand(double tStart, double tEnd, double s, String reason) {}

    private static final int STAND = 0;
    private static final int LEAD_IN = 1;
    private static final int STEP = 2;
    private static final int LEAD_OUT = 3;
    /** Gait initiation and termination: the sway starts before the first heel strike (fraction of a step). */
    private static final double LEAD = 0.25;
    /**
     * The first step of a bout is shorter than steady ones (gait initiation: it reaches roughly 80 % of
     * the steady step length, steady state follows within a step or two).
     */
    private static final double END_STEP_FRACTION = 0.8;
    /**
     * The last regular step of a bout is near steady: on 4 straight real lower-back walks that end standing (mobgap
     * HA001/MS001 Test5) its extremum pair swings 0.67-0.94 of the walk's median (median 0.81), which Weinberg reads
     * as 0.90-0.98 of a step (docs/SIMULATOR.md "Bout end").
     */
    static final double LAST_STEP_FRACTION = 0.95;
    /**
     * Gait termination ends with a closing step: after the last heel strike of a bout the trailing
     * foot is brought alongside the leading one, so the pelvis, midway between the feet at that heel
     * strike, moves forward half the last step's length and comes to rest over both feet. It is a
     * true step (a hand labeller counts its heel strike). Its extremum pair, the last heel strike's impact and the
     * pelvis's rise over both feet, does not follow Weinberg: it swings {@link #CLOSING_SWING} of the bout's median
     * (Weinberg would give a half step (1/2)^4 = 1/16 of it, flatter than any real bout end).
     */
    static final double CLOSING_FRACTION = 0.5;
    /**
     * The closing pair's swing, share of the bout's median: on 18 real lower-back bout ends (mobgap, standing after)
     * 0.11-2.34, median 0.66; on the 4 straight walks 0.56-0.78 (its maximum 0.11-0.44, its minimum 0.65-1.19 step
     * periods after the last heel strike), its minimum as far below the standing level after the walk as a walking
     * step's (0.33-0.89 of its swing in 9 of 15 ends; walking 0.4-0.6).
     */
    public static final double CLOSING_SWING = 0.65;
    /**
     * The first heel strike's pair swing, share of the bout's median: at gait initiation the body falls forward off
     * the stance leg during the first swing and the first heel strike arrests that fall, so its impact is nearly a
     * walking step's, not Weinberg's for the shorter first step ((0.8)^4 = 0.41). Real lower backs
     * (tools/realgait/bout_ends.py): mobgap, 14 bouts from standing, 0.10-1.09, median 0.69 (straight walks
     * 0.59-1.00), its maximum 0.46-0.92 of the walk's over standing (median 0.70, +49..+113 mg); UNISS-UNIGE, 18
     * walks, swing median 0.66, rise median 0.76.
     */
    public static final double FIRST_SWING = 0.7;

    private static final double G = 9.80665;
    /** Weight shift before a bout: the last 0.5 s of the stand, pelvis 70 mg down, 2 cm sideways (real: +27 / -75 mg). */
    static final double SHIFT_S = 0.5;

    static final double SHIFT_DIP_G = 0.07;
    static final double SHIFT_LATERAL_M = 0.02;
    /**
     * Settling after a bout: 30 mg amplitude at 2.5 Hz, time constant 0.25 s: 29 mg peak to peak, 13.5 mg in the
     * NavMote's 8-sample mean (real lower backs: 16-31 mg at the lines; issue 12: 10-20 mg).
     */
    static final double SETTLE_G = 0.03;

    static final double SETTLE_HZ = 2.5;
    static final double SETTLE_TAU_S = 0.25;

    private final Path path;
    private final WalkPlan plan;
    private final Subject subject;
    private final GaitShape shape;
    private final List<Step> steps;
    private final List<Stand> stands;
    private final double[] pieceT0;
    private final int[] pieceKind;
    private final int[] pieceStep;
    private final double[] pieceS;
    private final double[] piecePhase0;
    private final double[] pieceRate;
    private final double[] v0;
    private final double[] v1;
    private final double[] f0;
    private final double[] f1;
    private final int[] boutFirst;
    private final int[] boutLast;
    private final double end;
    private final double calibrationStartT;
    private final double calibrationEndT;
    private final double[] amplitude;
    /** Per step: the pelvis travel before its heel strike that its record holds (a bout's first step), m. */
    private final double[] initiation;
    /** Per step: when that travel starts (the first swing leg's toe-off), s. */
    private final double[] initiationT0;

    private Walk(WalkPlan plan, Subject subject, GaitShape shape, Rng rng) {
        this.path = plan.path();
        this.plan = plan;
        this.subject = subject;
        this.shape = shape;
        List<Step> st = new ArrayList<>();
        List<Stand> sd = new ArrayList<>();
        List<double[]> pieces = new ArrayList<>(); // t0, kind, step, s, phase0, rate
        List<int[]> bouts = new ArrayList<>();
        List<double[]> inits = new ArrayList<>(); // per bout: initiation travel, its start time
        double t = 0;
        double calStart = -1;
        double calEnd = -1;
        sd.add(new Stand(0, plan.initialStandS(), 0, "start"));
        pieces.add(new double[] {0, STAND, -1, 0, -LEAD, 0});
        t = plan.initialStandS();
        List<Double> ends = new ArrayList<>();
        List<Double> pauses = new ArrayList<>();
        List<String> reasons = new ArrayList<>();
        for (WalkPlan.Stop s : plan.stops()) {
            ends.add(s.atS());
            pauses.add(s.durationS());
            reasons.add(s.reason());
        }
        ends.add(path.length());
        pauses.add(plan.finalStandS());
        reasons.add("end");
        double sA = 0;
        for (int b = 0; b < ends.size(); b++) {
            double sB = ends.get(b);
            boolean calibration = plan.calibrationEndS() > 0 && sB <= plan.calibrationEndS() + 1e-9;
            int first = st.size();
            List<double[]> ls = stepLengths(sA, sB, rng);
            double init = ls.remove(0)[0];
            double leadDur = LEAD * ls.get(0)[1];
            // the first swing takes about a step; it starts inside the stand before (its weight shift), never
            // before the stand does
            Stand before = sd.get(sd.size() - 1);
            double initDur = Math.min(ls.get(0)[1], leadDur + 0.8 * (before.tEnd() - before.tStart()));
            inits.add(new double[] {init, t + leadDur - initDur});
            if (calibration && calStart < 0) {
                calStart = t + leadDur - initDur;
            }
            pieces.add(new double[] {t, LEAD_IN, first, sA, first - LEAD, 1 / ls.get(0)[1]});
            t += leadDur;
            double s = sA;
            for (int i = 0; i < ls.size(); i++) {
                double len = ls.get(i)[0] + (i == 0 ? init : 0);
                double dur = ls.get(i)[1];
                st.add(new Step(st.size(), t, dur, s, len, plan.paceAt(s), calibration, b, i == ls.size() - 1));
                pieces.add(new double[] {t, STEP, st.size() - 1, s, st.size() - 1, 0});
                t += dur;
                s += len;
            }
            int last = st.size() - 1;
            bouts.add(new int[] {first, last});
            double outDur = LEAD * st.get(last).duration();
            pieces.add(new double[] {
                t, LEAD_OUT, last, sB, last + 1, 1 / st.get(last).duration()
            });
            t += outDur;
            if (calibration) {
                calEnd = t;
            }
            double pause = Math.max(0.1, pauses.get(b) - outDur);
            sd.add(new Stand(t, t + pause, sB, reasons.get(b)));
            pieces.add(new double[] {t, STAND, -1, sB, last + 1 + LEAD, 0});
            t += pause;
            sA = sB;
        }
        end = t;
        steps = List.copyOf(st);
        stands = List.copyOf(sd);
        int n = pieces.size();
        pieceT0 = new double[n];
        pieceKind = new int[n];
        pieceStep = new int[n];
        pieceS = new double[n];
        piecePhase0 = new double[n];
        pieceRate = new double[n];
        for (int i = 0; i < n; i++) {
            double[] p = pieces.get(i);
            pieceT0[i] = p[0];
            pieceKind[i] = (int) p[1];
            pieceStep[i] = (int) p[2];
            pieceS[i] = p[3];
            piecePhase0[i] = p[4];
            pieceRate[i] = p[5];
        }
        boutFirst = new int[steps.size()];
        boutLast = new int[steps.size()];
        initiation = new double[steps.size()];
        initiationT0 = new double[steps.size()];
        for (int b = 0; b < bouts.size(); b++) {
            initiation[bouts.get(b)[0]] = inits.get(b)[0];
            initiationT0[bouts.get(b)[0]] = inits.get(b)[1];
        }
        for (int[] bt : bouts) {
            for (int i = bt[0]; i <= bt[1]; i++) {
                boutFirst[i] = bt[0];
                boutLast[i] = bt[1];
            }
        }
        // Per step: speed and phase rate at its start and end heel strikes. Speed is zero where a
        // bout ends, else the mean of both steps' speeds (at a bout's first heel strike the initiation's and
        // the first step's), raised because the body is fastest in double support. The phase rate is
        // continuous across heel strikes.
        int n2 = steps.size();
        v0 = new double[n2];
        v1 = new double[n2];
        f0 = new double[n2];
        f1 = new double[n2];
        for (int j = 0; j < n2; j++) {
            Step cur = steps.get(j);
            boolean boutStart = boutFirst[j] == j;
            boolean boutEnd = boutLast[j] == j;
            double speed = (cur.length() - initiation[j]) / cur.duration();
            v0[j] = boutStart
                    ? (1 + shape.speedFluctuation()) * 0.5 * (speed + initiation[j] / (cur.tStart() - initiationT0[j]))
                    : (1 + shape.speedFluctuation())
                            * 0.5
                            * (speed
                                    + (steps.get(j - 1).length() - initiation[j - 1])
                                            / steps.get(j - 1).duration());
            v1[j] = boutEnd
                    ? 0
                    : (1 + shape.speedFluctuation())
                            * 0.5
                            * (speed
                                    + (steps.get(j + 1).length() - initiation[j + 1])
                                            / steps.get(j + 1).duration());
            f0[j] = boutStart
                    ? 1 / cur.duration()
                    : 0.5 * (1 / cur.duration() + 1 / steps.get(j - 1).duration());
            f1[j] = boutEnd
                    ? 1 / cur.duration()
                    : 0.5 * (1 / cur.duration() + 1 / steps.get(j + 1).duration());
        }
        calibrationStartT = calStart;
        calibrationEndT = calEnd;
        amplitude = new double[steps.size()];
    }

    /** Generates the walk; {@code rng} draws the step-to-step variability. */
    public static Walk generate(WalkPlan plan, Subject subject, GaitShape shape, Rng rng) {
        return new Walk(plan, subject, shape, rng);
    }

    /**
     * The initiation's travel (first, duration 0) and the lengths and durations of the steps covering [sA, sB],
     * the closing step last: the initiation takes {@link #INITIATION_FRACTION} of the first step's length, the
     * closing step {@link #CLOSING_FRACTION} of the last regular step's and that step's duration (the trailing leg
     * swings at the same cadence), and the steps are scaled so that the bout, initiation and closing step
     * included, ends exactly at sB.
     */
    private List<double[]> stepLengths(double sA, double sB, Rng rng) {
        List<double[]> out = regularSteps(sA, sB, rng);
        double[] last = out.get(out.size() - 1);
        double sum = 0;
        for (double[] x : out) {
            sum += x[0];
        }
        double scale = (sB - sA) / (sum + CLOSING_FRACTION * last[0] + INITIATION_FRACTION * out.get(0)[0]);
        for (double[] x : out) {
            x[0] *= scale;
        }
        out.add(new double[] {CLOSING_FRACTION * last[0], last[1]});
        out.add(0, new double[] {INITIATION_FRACTION * out.get(0)[0], 0});
        return out;
    }

    /** Lengths and durations of the regular steps of a bout of length sB - sA (before the closing step's share). */
    private List<double[]> regularSteps(double sA, double sB, Rng rng) {
        double d = sB - sA;
        List<double[]> out = new ArrayList<>();
        double paceA = plan.paceAt(sA);
        double lA = subject.stepLengthM() * Math.sqrt(paceA);
        if (d <= END_STEP_FRACTION * lA * 1.5) {
            out.add(new double[] {d, duration(paceA, rng)});
            return out;
        }
        double sum = END_STEP_FRACTION * lA * (1 + subject.stepLengthCv() * rng.gaussian());
        out.add(new double[] {sum, duration(paceA, rng)});
        while (true) {
            double pace = plan.paceAt(sA + sum);
            double l = subject.stepLengthM() * Math.sqrt(pace);
            if (sum + l * (1 + LAST_STEP_FRACTION / 2) >= d) {
                double last = LAST_STEP_FRACTION * l * (1 + subject.stepLengthCv() * rng.gaussian());
                out.add(new double[] {last, duration(pace, rng)});
                sum += last;
                break;
            }
            double li = l * (1 + subject.stepLengthCv() * rng.gaussian());
            out.add(new double[] {li, duration(pace, rng)});
            sum += li;
        }
        double scale = d / sum;
        for (double[] x : out) {
            x[0] *= scale;
        }
        return out;
    }

    private double duration(double pace, Rng rng) {
        double f = subject.cadenceHz() * Math.sqrt(pace);
        return (1 + subject.stepTimeCv() * rng.gaussian()) / f;
    }

    public List<Step> steps() {
        return steps;
    }

    public List<Stand> stands() {
        return stands;
    }

    public Path path() {
        return path;
    }

    public Subject subject() {
        return subject;
    }

    public GaitShape shape() {
        return shape;
    }

    /** Time the walk (including the final stand) ends, s. */
    public double duration() {
        return end;
    }

    /** Time the calibration walk starts (-1 if none). */
    public double calibrationStartT() {
        return calibrationStartT;
    }

    /** Time the calibration walk ends (-1 if none). */
    public double calibrationEndT() {
        return calibrationEndT;
    }

    /** Per-step vertical acceleration amplitude scale (set by the sensor model's Weinberg calibration). */
    public double[] amplitudes() {
        return amplitude;
    }

    private int piece(double t) {
        int lo = 0;
        int hi = pieceT0.length - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (pieceT0[mid] <= t) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return lo;
    }

    private double pieceEnd(int i) {
        return i + 1 < pieceT0.length ? pieceT0[i + 1] : end;
    }

    /** The pelvis travel before step j's heel strike that its record holds (a bout's first step; else 0), m. */
    public double initiationM(int j) {
        return initiation[j];
    }

    /** Distance along the path at time t. */
    public double sAt(double t) {
        int i = piece(t);
        if (pieceKind[i] == STAND && i + 1 < pieceT0.length && pieceKind[i + 1] == LEAD_IN) {
            return initiationS(pieceStep[i + 1], t);
        }
        if (pieceKind[i] == LEAD_IN) {
            return initiationS(pieceStep[i], t);
        }
        if (pieceKind[i] != STEP) {
            return pieceS[i];
        }
        Step st = steps.get(pieceStep[i]);
        double u = Math.max(0, Math.min(1, (t - st.tStart()) / st.duration()));
        int j = st.index();
        double h = initiation[j];
        return st.sStart() + h + Curves.quintic(0, v0[j] * st.duration(), st.length() - h, v1[j] * st.duration(), u);
    }

    /** The initiation of the bout whose first step is j: from rest at its start to v0[j] at the heel strike. */
    private double initiationS(int j, double t) {
        Step st = steps.get(j);
        double dur = st.tStart() - initiationT0[j];
        if (t <= initiationT0[j] || dur <= 0) {
            return st.sStart();
        }
        double u = Math.min(1, (t - initiationT0[j]) / dur);
        return st.sStart() + Curves.quintic(0, 0, initiation[j], v0[j] * dur, u);
    }

    /** Gait phase at t: 0 at the first heel strike, +1 per step, frozen while standing. */
    public double phaseAt(double t) {
        int i = piece(t);
        return switch (pieceKind[i]) {
            case STAND -> piecePhase0[i];
            case LEAD_IN, LEAD_OUT -> piecePhase0[i] + pieceRate[i] * (t - pieceT0[i]);
            default -> {
                Step st = steps.get(pieceStep[i]);
                double u = Math.max(0, Math.min(1, (t - st.tStart()) / st.duration()));
                int j = st.index();
                yield j + Curves.quintic(0, f0[j] * st.duration(), 1, f1[j] * st.duration(), u);
            }
        };
    }

    /** Gait envelope: 0 standing, 1 walking, smooth (C2) ramps at gait initiation and termination. */
    public double envelopeAt(double t) {
        int i = piece(t);
        return switch (pieceKind[i]) {
            case STAND -> 0;
            case STEP -> 1;
            case LEAD_IN -> Curves.smoother((t - pieceT0[i]) / (pieceEnd(i) - pieceT0[i]));
            default -> 1 - Curves.smoother((t - pieceT0[i]) / (pieceEnd(i) - pieceT0[i]));
        };
    }

    /** The step being walked at t (or the one just finished / about to start in a lead), -1 standing. */
    public int stepAt(double t) {
        int i = piece(t);
        return pieceKind[i] == STAND ? -1 : pieceStep[i];
    }

    /**
     * Vertical waveform of the body's upward acceleration for the step amplitudes, without the
     * envelope: fundamental at step frequency peaking {@code peakDelay} after heel strike, plus 2nd
     * and 3rd harmonics (the double/triple peaks of the paper's Fig. 9).
     */
    public double waveform(double phase) {
        double x = 2 * Math.PI * (phase - shape.peakDelay());
        return StrictMath.cos(x)
                + shape.second() * StrictMath.cos(2 * (x - 2 * Math.PI * shape.secondPhase()))
                + shape.third() * StrictMath.cos(3 * (x - 2 * Math.PI * shape.thirdPhase()));
    }

    /**
     * Step amplitude at time t: step j's amplitude holds from just before its maximum to just after
     * its minimum, with a short cross-fade in between (at phase j + peakDelay - 0.25). Steps of the
     * bout being walked only: the lead-in and lead-out of a bout keep its own first and last steps'
     * amplitudes (phases of consecutive bouts overlap, so the phase alone cannot tell the bout).
     */
    public double amplitudeAtTime(double t) {
        int ref = stepAt(t);
        if (ref < 0) {
            return 0;
        }
        double x = phaseAt(t) - shape.peakDelay() + 0.25;
        int j = (int) Math.round(x);
        double d = x - j;
        int near = clampStep((int) Math.floor(x), ref);
        if (Math.abs(d) >= 0.15) {
            return ownAmplitude(near, x - near);
        }
        double w = Curves.smoother((d + 0.15) / 0.3);
        int before = clampStep(j - 1, ref);
        int after = clampStep(j, ref);
        return ownAmplitude(before, x - before) * (1 - w) + ownAmplitude(after, x - after) * w;
    }

    /**
     * Step j's amplitude at {@code u} = x - j of {@link #amplitudeAtTime} (its maximum in the first half, its minimum
     * in the second): after a closing step's minimum the body stands over both feet, so the lead-out carries no
     * further heel strike.
     */
    private double ownAmplitude(int j, double u) {
        if (!steps.get(j).closing()) {
            return amplitude[j];
        }
        return amplitude[j] * (1 - Curves.smoother((u - 0.85) / 0.3));
    }

    private int clampStep(int j, int ref) {
        return Math.max(boutFirst[ref], Math.min(boutLast[ref], j));
    }

    /** Upward kinematic acceleration of the trunk, m/s^2. */
    public double verticalAccel(double t) {
        double e = envelopeAt(t);
        if (e == 0) {
            return standingVertical(t);
        }
        double ph = phaseAt(t);
        return e * amplitudeAtTime(t) * waveform(ph);
    }

    /**
     * A stand's own vertical motion next to walking (issue 12 section 3, as real lower-back recordings show it:
     * docs/SIMULATOR.md): in the {@link #SHIFT_S} before a bout the pelvis drops as the weight goes onto the stance leg
     * ({@link #SHIFT_DIP_G}, no heel strike), and after a bout the body settles, a vertical oscillation of
     * {@link #SETTLE_G} amplitude at {@link #SETTLE_HZ} dying out in about half a second, without lateral sway.
     */
    private double standingVertical(double t) {
        int i = piece(t);
        if (pieceKind[i] != STAND) {
            return 0;
        }
        double out = 0;
        double before = pieceEnd(i) - t;
        if (i + 1 < pieceT0.length && before < SHIFT_S) {
            double w = StrictMath.sin(Math.PI * (SHIFT_S - before) / SHIFT_S);
            out -= SHIFT_DIP_G * G * w * w;
        }
        double after = t - pieceT0[i];
        if (i > 0) {
            out += SETTLE_G
                    * G
                    * StrictMath.exp(-after / SETTLE_TAU_S)
                    * StrictMath.sin(2 * Math.PI * SETTLE_HZ * after);
        }
        return out;
    }

    /** Lateral offset of the centre of mass from the path centre line (right positive), m. */
    public double lateralOffset(double t) {
        double e = envelopeAt(t);
        if (e == 0) {
            // the weight shift before a bout moves the pelvis over the stance foot
            int i = piece(t);
            double before = pieceEnd(i) - t;
            if (pieceKind[i] == STAND && i + 1 < pieceT0.length && before < SHIFT_S) {
                double w = StrictMath.sin(Math.PI * (SHIFT_S - before) / SHIFT_S);
                return SHIFT_LATERAL_M * w * w;
            }
            return 0;
        }
        return shape.lateralSwayM() * e * StrictMath.sin(Math.PI * phaseAt(t));
    }

    /** The centre-of-mass ground position at t, including the lateral sway. */
    public Vec2 comAt(double t) {
        double s = sAt(t);
        Vec2 p = path.pointAt(s);
        double lat = lateralOffset(t);
        if (lat == 0) {
            return p;
        }
        double h = Math.toRadians(path.headingAt(s));
        return p.plus(new Vec2(StrictMath.cos(h), -StrictMath.sin(h)).times(lat));
    }

    /** The true position at t (path centre line, no sway). */
    public Vec2 positionAt(double t) {
        return path.pointAt(sAt(t));
    }

    /** Direction of travel at t, degrees clockwise from north (the path tangent). */
    public double headingAt(double t) {
        return path.headingAt(sAt(t));
    }
}
