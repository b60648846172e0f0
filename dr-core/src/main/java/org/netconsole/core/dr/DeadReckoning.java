package org.netconsole.core.dr;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.Executor;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.netconsole.core.disturbance.FieldTrack;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.heading.CircleRefit;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.LeanIron;
import org.netconsole.core.heading.TiltCompensation;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.Reassembler;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.step.DetectedSteps;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.ExtremumColumns;
import org.netconsole.core.step.ExtremumExtractor;
import org.netconsole.core.step.StepDetector;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.trajectory.StepTable;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryBuffer;
import org.netconsole.core.trajectory.TrajectoryParams;

/**
 * The wireless-assisted dead-reckoning pipeline (ALGORITHM.md) as pure functions:
 * messages -> {@link #reassemble} -> per session {@link #prepare} (steps 1-2 and the per-extremum
 * tilt compensation, cached in a {@link PreparedSession}) -> {@link PreparedSession#trajectory}
 * (steps 3-6, cheap, re-run on every knob move). {@link #run} does it all in one call.
 */
public final class DeadReckoning {
    private DeadReckoning() {}

    /** Groups, unwraps and de-duplicates the EXFIL lines among {@code messages}; other messages are ignored. */
    public static List<SessionLines> reassemble(Iterable<? extends Message> messages) {
        Reassembler r = new Reassembler();
        for (Message m : messages) {
            if (m instanceof Message.Exfil x) {
                r.add(x);
            }
        }
        return r.finish();
    }

    /** {@link #prepare(SessionLines, DetectorSettings, double)} before K is known: the typical K. */
    public static PreparedSession prepare(SessionLines session, DetectorSettings settings) {
        return prepare(session, settings, Weinberg.DEFAULT_K);
    }

    /**
     * The expensive stages for one session. The tilt compensation's centripetal correction takes its speed from
     * Weinberg with {@code givenK}, the operator's calibrated K (held to Plausibility's usual band): a turn's centripetal acceleration goes with the
     * speed, and real walkers' K spreads by a fifth around the typical one, which on a circle walked one way is
     * about 0.1 deg of heading per 1 % of K (docs/DEAD_RECKONING.md). Steps 3-6 do not read it: a K that differs
     * from {@code givenK} changes the lengths at once and the headings only when prepared again.
     */
    public static PreparedSession prepare(SessionLines session, DetectorSettings settings, double givenK) {
        return prepare(session, settings, givenK, Double.NaN);
    }

    /**
     * {@link #prepare(SessionLines, DetectorSettings, double)} with the site's magnetic inclination (deg, the dip below
     * the horizontal; NaN: not known): the body's iron turned by the trunk's lean is then taken out of the calibration
     * circle ({@link LeanIron}), which on a circle walked one way is a sideways offset no fit of the circle can find.
     */
    public static PreparedSession prepare(
            SessionLines session, DetectorSettings settings, double givenK, double inclinationDeg) {
        return prepare(session, settings, givenK, inclinationDeg, null);
    }

    /**
     * {@link #reconstruct}{@code (}{@link #prepare}{@code (session, p.detector(), p.k()), p)}, the same result, with the
     * automatic calibration (when {@code p} asks for it) run on {@code beside} while this thread builds the step table:
     * it reads the steps and the per-extremum field, not the table, and it is the longest stage after step detection
     * (the walk's refinement: a day's walk has 270,000 extrema). Both only read what they share.
     */
    public static SessionResult prepareAndReconstruct(SessionLines session, DrParameters p, Executor beside) {
        if (p.calibration().mode() != CalibrationChoice.Mode.AUTO) {
            return reconstruct(prepare(session, p.detector(), p.k()), p);
        }
        List<CompletableFuture<PreparedSession.AutoCalibration>> auto = new ArrayList<>(1);
        // classes, not lambdas: a cold JVM links each lambda for milliseconds, here on the critical path
        PreparedSession s = prepare(session, p.detector(), p.k(), Double.NaN, new Consumer<>() {
            @Override
            public void accept(PreparedSession bare) {
                auto.add(CompletableFuture.supplyAsync(
                        new Supplier<>() {
                            @Override
                            public PreparedSession.AutoCalibration get() {
                                return bare.autoCalibration(
                                        p.calibration().method(),
                                        p.calibration().refine());
                            }
                        },
                        beside));
            }
        });
        try {
            return reconstruct(s, p, auto.get(0).join());
        } catch (CompletionException e) { // what the same call on this thread would have thrown
            if (e.getCause() instanceof RuntimeException r) {
                throw r;
            }
            if (e.getCause() instanceof Error r) {
                throw r;
            }
            throw e;
        }
    }

    /** {@code beforeTable} (null: none) is handed the session without its step table, just before that is built. */
    private static PreparedSession prepare(
            SessionLines session,
            DetectorSettings settings,
            double givenK,
            double inclinationDeg,
            Consumer<PreparedSession> beforeTable) {
        // a mistyped K (the knob and --k accept up to Plausibility.K_MAX, with a warning) must not size the turns'
        // correction (at K 3 a circle's headings turn by up to 177 deg): outside the usual band, the band's end
        double speedK = Double.isFinite(givenK)
                ? Math.max(Plausibility.K_USUAL_MIN, Math.min(Plausibility.K_USUAL_MAX, givenK))
                : givenK;
        Line.Header header = session.header().orElse(null);
        // a header's rate no NavMote samples at is a corrupted one: the usual rate, as for a lost header
        double rate =
                header != null && header.plausibleRate() ? header.sampleRateHz() : PreparedSession.DEFAULT_RATE_HZ;
        double startE = header != null ? header.startXDm() / 10.0 : 0;
        double startN = header != null ? header.startYDm() / 10.0 : 0;
        // corrupted lines (az beyond the sensor's range) are lost lines for steps and gap compensation
        List<Long> implausible = session.implausibleSeqs(); // a pass over the day's lines: once
        SessionLines seen = session.implausibleAsLost(implausible);
        // no local holds the candidates: their records would stay reachable for the rest of prepare
        DetectedSteps steps = new StepDetector(settings).detect(ExtremumExtractor.extractColumns(seen), rate);
        ExtremumColumns ext = ExtremumColumns.pairs(steps.maxima(), steps.minima()); // the steps' own columns
        double[] hx = new double[ext.size()];
        double[] hy = new double[ext.size()];
        double[] hz = new double[ext.size()];
        boolean[] lost = lostBefore(ext, seen.seq());
        double maxGap = settings.maxHalfStepS() * rate;
        // the calibration marks; a lone one needs the headings to find the circle's other end
        TimeSpan span = CalibrationSpan.findCalibrationSpan(seen, rate, steps, null, null);
        boolean compensated = false;
        if (!span.exists() && hasEvent(session)) {
            TiltCompensation.compensate(ext, maxGap, rate, speedK, lost, null, hx, hy, hz);
            compensated = true;
            span = CalibrationSpan.findCalibrationSpan(seen, rate, steps, hx, hy);
        }
        boolean[] strays = new boolean[ext.size()]; // the circle's extrema off its ring
        if (!CircleAttitude.selfConsistentTurns(ext, maxGap, rate, speedK, lost, span, hx, hy, hz, strays)
                && !compensated) {
            TiltCompensation.compensate(ext, maxGap, rate, speedK, lost, null, hx, hy, hz);
        }
        // before the stride means: the circle's ring and its pitch are read from the unleaned field
        LeanIron.Shift lean = Double.isNaN(inclinationDeg)
                ? null
                : CircleAttitude.unlean(ext, maxGap, lost, rate, span, inclinationDeg, hx, hy, hz, strays);
        // the walk's refinement fits its ellipse to stride means (TiltCompensation.strideMeans says why)
        double[] sx = TiltCompensation.strideMeans(ext, maxGap, lost, hx);
        double[] sy = TiltCompensation.strideMeans(ext, maxGap, lost, hy);
        double[] sz = TiltCompensation.strideMeans(ext, maxGap, lost, hz);
        CircleAttitude.dropStrays(strays, sx, sy, sz);
        CircleRefit.Pitch pitch = CircleAttitude.levelWithWalk(ext, rate, maxGap, span, hx, hy, hz, sx, sy, sz, strays);
        if (pitch.radians() != 0) {
            sx = TiltCompensation.strideMeans(ext, maxGap, lost, hx, sx); // the unlevelled ones are done with
            sz = TiltCompensation.strideMeans(ext, maxGap, lost, hz, sz);
            CircleAttitude.dropStrays(strays, sx, sz);
        }
        PreparedSession bare = new PreparedSession(
                session, implausible, steps, null, hx, hy, hz, sx, sy, rate, header != null, span, pitch, lean);
        if (beforeTable != null) {
            beforeTable.accept(bare);
        }
        StepTable table =
                StepTable.build(steps, hx, hy, seen, settings, rate, startE, startN, span.fromS(), span.toS());
        table = table.withFieldTrack(FieldTrack.of(ext, hz, maxGap, lost)); // magnetic disturbances, steps 3-6
        return new PreparedSession(
                session, implausible, steps, table, hx, hy, hz, sx, sy, rate, header != null, span, pitch, lean);
    }

    private static boolean hasEvent(SessionLines s) {
        return s.nextEvent(0) >= 0;
    }

    /**
     * For each extremum, whether the radio rather than a stop made the gap before it: at least as many
     * lines lost as received between the previous extremum and it ({@code seq}: the lines received,
     * sorted). A stand keeps sending its small extrema (tens of lines in a few seconds) and under loss
     * one or two of them are missing; a walk cut by the radio is mostly missing.
     */
    static boolean[] lostBefore(List<Extremum> extrema, long[] seq) {
        ExtremumColumns ext = ExtremumColumns.copyOf(extrema);
        boolean[] lost = new boolean[ext.size()];
        int ib = ext.size() == 0 ? -1 : Arrays.binarySearch(seq, ext.seq(0));
        int n = ext.size();
        for (int k = 1; k < n; k += CHUNK) {
            ib = lostBefore(ext, seq, k, Math.min(n, k + CHUNK), ib, lost);
        }
        return lost;
    }

    /** Extrema a method of {@link #lostBefore} takes at a time: compiled by invocation, not interpreted until OSR. */
    private static final int CHUNK = 64;

    /** {@link #lostBefore}'s extrema from..to-1, {@code ib} the search result of from's predecessor; to-1's. */
    private static int lostBefore(ExtremumColumns ext, long[] seq, int from, int to, int ib, boolean[] lost) {
        for (int k = from; k < to; k++) {
            ib = lostAt(ext, seq, k, ib, lost); // this extremum's predecessor was the last one's
        }
        return ib;
    }

    /**
     * {@link #lostBefore}'s extremum {@code k}, {@code ia} its predecessor's search result: sets {@code lost[k]},
     * returns its own. A method of its own, called once an extremum: a loop inside a method called once runs
     * interpreted for its first 60,000 or more iterations (until the JIT's on-stack replacement).
     */
    private static int lostAt(ExtremumColumns ext, long[] seq, int k, int ia, boolean[] lost) {
        long a = ext.seq(k - 1);
        long b = ext.seq(k);
        int ib = searchFrom(seq, b, ia >= 0 ? ia : -ia - 1);
        if (ia >= 0 && ib >= 0) {
            long received = ib - ia - 1;
            long missing = b - a - 1 - received;
            lost[k] = missing > 0 && missing >= received;
        }
        return ib;
    }

    /**
     * {@code Arrays.binarySearch(sorted, key)}, galloping forward from index {@code from} (the last search's place: the
     * next extremum's line is a few lines on, and a day's session has 262,000 of them).
     */
    static int searchFrom(long[] sorted, long key, int from) {
        int n = sorted.length;
        if (from >= n || sorted[from] > key) {
            return Arrays.binarySearch(sorted, key);
        }
        int step = 1;
        while (from + step < n && sorted[from + step] < key) {
            step *= 2;
        }
        return Arrays.binarySearch(sorted, from + step / 2, Math.min(n, from + step + 1), key);
    }

    /** Resolves the calibration choice and the start for one prepared session and runs steps 3-6. */
    public static SessionResult reconstruct(PreparedSession s, DrParameters p) {
        return reconstruct(s, p, null);
    }

    /** {@code auto}: {@code s}'s automatic calibration for {@code p}, worked out already; null: work it out here. */
    private static SessionResult reconstruct(PreparedSession s, DrParameters p, PreparedSession.AutoCalibration auto) {
        CompassCalibration cal;
        String note;
        switch (p.calibration().mode()) {
            case NONE -> {
                cal = CompassCalibration.NONE;
                note = "none (as asked)";
            }
            case FIXED -> {
                cal = p.calibration().fixed();
                note = "given";
            }
            default -> {
                PreparedSession.AutoCalibration a = auto != null
                        ? auto
                        : s.autoCalibration(
                                p.calibration().method(), p.calibration().refine());
                cal = a.calibration();
                note = "auto: " + a.note();
            }
        }
        TrajectoryParams tp = new TrajectoryParams(
                p.k(), p.declinationDeg(), p.rotationDeg(), p.startEast(), p.startNorth(), cal, p.bridge());
        TrajectoryBuffer buf = new TrajectoryBuffer(); // one run of steps 3-6 gives the walk and its disturbances
        Trajectory t = s.table().computeInto(tp, buf);
        return new SessionResult(s, tp, t, note, s.table().disturbances(buf));
    }

    /** The whole pipeline: one result per (navmote, session), in key order. */
    public static List<SessionResult> run(Iterable<? extends Message> messages, DrParameters p) {
        List<SessionResult> out = new ArrayList<>();
        for (SessionLines sl : reassemble(messages)) {
            out.add(reconstruct(prepare(sl, p.detector()), p));
        }
        return out;
    }

    /**
     * K from a walk of known length (ALGORITHM.md section 3), with lost steps filled in by gap
     * compensation so that lost lines do not inflate K: {@code K = D / sum((Amax-Amin)^(1/4))}.
     * Steps of the session's calibration walk (between 'E' lines 1 and 2, through its bout's end:
     * {@link #calibrationBout}), if it has one, are left out: D is the length of the walk proper.
     */
    public static double calibrateK(PreparedSession s, double distanceM) {
        TimeSpan span = calibrationBout(s);
        double sum = s.table().factorSumOutside(span.fromS(), span.toS());
        if (!(sum > 0)) {
            throw new IllegalArgumentException(
                    "no steps detected in session " + s.key().label() + ": cannot calibrate K");
        }
        return distanceM / sum;
    }

    /**
     * Longest from the calibration walk's end mark to the stop that ends its bout, s. The operator presses the mark
     * as the subject arrives, at about the last heel strike; the rows that come after it before the stand are the
     * circle's: that heel strike's dip and the closing step (the trailing foot brought alongside), whose pair comes
     * 0.65-1.19 step periods after the last heel strike on real lower backs (mobgap, docs/SIMULATOR.md "Bout end").
     * Two step periods of a slow walker (0.7 s): a subject who walks on without stopping has no stop this close.
     */
    public static final double CLOSING_AFTER_MARK_S = 1.5;

    /**
     * The calibration walk as K and the rotation leave it out: the marked span ({@link
     * PreparedSession#calibrationSpanS}), through its bout's last row when a stop begins within {@link
     * #CLOSING_AFTER_MARK_S} after the end mark; {@link TimeSpan#NONE} without a calibration walk.
     */
    public static TimeSpan calibrationBout(PreparedSession s) {
        TimeSpan span = s.calibrationSpanS().orElse(TimeSpan.NONE);
        if (!span.exists()) {
            return span;
        }
        for (Stop stop : s.table().stops()) { // in time order; a stop's start is its bout's last row
            if (stop.startS() > span.toS()) {
                return stop.startS() <= span.toS() + CLOSING_AFTER_MARK_S
                        ? new TimeSpan(span.fromS(), stop.startS())
                        : span;
            }
        }
        return span;
    }

    /**
     * The heading rotation (mounting offset) that turns a straight walk of known direction onto it:
     * {@code directionDeg} minus the walk's direction with rotation 0, leaving out the calibration
     * walk. {@code p} supplies K, declination and the compass calibration. See {@link #estimateRotation}.
     */
    public static double calibrateRotation(PreparedSession s, TrajectoryParams p, double directionDeg) {
        return estimateRotation(s, p, directionDeg).rotationDeg();
    }

    /** Tukey biweight tuning constant, in units of the robust scatter (95% efficiency for normal scatter). */
    static final double BIWEIGHT_C = 4.685;
    /**
     * Least per-step scatter the biweight scales to, degrees: only against a zero median absolute
     * deviation of noise-free input (the magnetometer's 10 nT in a 20 uT horizontal field is 0.03 deg).
     */
    static final double MIN_SCATTER_DEG = 0.1;
    /**
     * Steps per block for the standard error: two strides, the span over which neighbouring steps'
     * headings are correlated (the pelvis yaw alternates per step; the stride means of the tilt
     * compensation and the step heading share extrema with the neighbours).
     */
    public static final int ROTATION_BLOCK_STEPS = 4;

    /**
     * The rotation of {@link #calibrateRotation} with its uncertainty. The walk's direction is a
     * robust (Tukey biweight) length-weighted mean of the received steps' headings, not the
     * direction of the net displacement: a straight walk by definition points one way, so a step
     * pointing tens of degrees off is not walking along it but a disturbance of that step's heading
     * (a line corrupted in EEPROM with a good CRC - an accelerometer byte flipped tilts the
     * gravity of the five extrema around it -, a magnetic disturbance by the path, the last step
     * of the calibration circle); in a net displacement a few of those move the rotation by degrees.
     * Steps inferred over gaps are left out: their headings are interpolated, not measured.
     * Falls back to all steps, interpolated ones too, if no received step lies outside the
     * calibration walk.
     */
    public static RotationEstimate estimateRotation(PreparedSession s, TrajectoryParams p, double directionDeg) {
        Trajectory t = s.trajectory(p.withAngles(p.declinationDeg(), 0));
        TimeSpan span = calibrationBout(s);
        int n = 0;
        double[] h = new double[t.count()];
        double[] len = new double[t.count()];
        for (boolean withInferred : new boolean[] {false, true}) {
            n = 0;
            for (int i = 0; i < t.count(); i++) {
                boolean inCalibration = span.contains(t.timeS()[i]);
                if (!inCalibration && (withInferred || !t.interpolated()[i]) && t.lengthM()[i] > 0) {
                    h[n] = Math.toRadians(t.headingDeg()[i]);
                    len[n] = t.lengthM()[i];
                    n++;
                }
            }
            if (n > 0) {
                break;
            }
        }
        if (n == 0) {
            throw new IllegalArgumentException(
                    "no steps detected in session " + s.key().label() + ": cannot calibrate the rotation");
        }
        RobustDirection d = robustDirection(h, len, n);
        double rotation = Angles.deg360(directionDeg - Math.toDegrees(d.direction) + 180) - 180;
        return new RotationEstimate(
                rotation, Math.toDegrees(d.standardError), n, d.outliers, Math.toDegrees(d.scatter));
    }

    /** A robust mean direction of unit vectors, radians. */
    record RobustDirection(double direction, double standardError, double scatter, int outliers) {}

    /**
     * Tukey biweight M-estimate of the mean direction of the first {@code n} headings {@code h}
     * (radians), each also weighted by {@code w}: start at the weighted circular median-like centre
     * (the mean direction moved by the median deviation from it), scale from the median absolute
     * deviation, then re-weighted circular means until the centre stops moving. The standard
     * error is that of the means of consecutive blocks of {@link #ROTATION_BLOCK_STEPS} steps.
     */
    static RobustDirection robustDirection(double[] h, double[] w, int n) {
        double se = 0;
        double ce = 0;
        for (int i = 0; i < n; i++) {
            se += w[i] * Math.sin(h[i]);
            ce += w[i] * Math.cos(h[i]);
        }
        double centre = Math.atan2(se, ce);
        double[] dev = new double[n];
        for (int pass = 0; pass < 2; pass++) { // the median deviation from a centre near the bulk
            for (int i = 0; i < n; i++) {
                dev[i] = Angles.shortestArc(centre, h[i]);
            }
            centre += median(dev, n);
        }
        for (int i = 0; i < n; i++) {
            dev[i] = Math.abs(Angles.shortestArc(centre, h[i]));
        }
        double scatter = Math.max(Math.toRadians(MIN_SCATTER_DEG), 1.4826 * median(dev, n));
        double c = BIWEIGHT_C * scatter;
        double[] bw = new double[n];
        int outliers = 0;
        for (int iter = 0; iter < 100; iter++) {
            double sx = 0;
            double sy = 0;
            outliers = 0;
            for (int i = 0; i < n; i++) {
                double r = Angles.shortestArc(centre, h[i]) / c;
                double u = 1 - r * r;
                bw[i] = Math.abs(r) < 1 ? w[i] * u * u : 0;
                outliers += Math.abs(r) < 1 ? 0 : 1;
                sx += bw[i] * Math.cos(h[i]);
                sy += bw[i] * Math.sin(h[i]);
            }
            if (sx == 0 && sy == 0) {
                break; // cannot happen with the centre at the median, kept against NaN
            }
            double next = Math.atan2(sy, sx);
            double move = Angles.shortestArc(centre, next);
            centre = next;
            if (Math.abs(move) < 1e-9) {
                break;
            }
        }
        // standard error over blocks of consecutive steps (their weighted mean deviations)
        List<Double> blocks = new ArrayList<>();
        for (int b = 0; b + ROTATION_BLOCK_STEPS <= n; b += ROTATION_BLOCK_STEPS) {
            double num = 0;
            double den = 0;
            for (int i = b; i < b + ROTATION_BLOCK_STEPS; i++) {
                num += bw[i] * Angles.shortestArc(centre, h[i]);
                den += bw[i];
            }
            if (den > 0) {
                blocks.add(num / den);
            }
        }
        double standardError = Double.NaN;
        if (blocks.size() >= 2) {
            double m =
                    blocks.stream().mapToDouble(Double::doubleValue).average().orElse(0);
            double ss = blocks.stream().mapToDouble(x -> (x - m) * (x - m)).sum();
            standardError = Math.sqrt(ss / (blocks.size() - 1) / blocks.size());
        }
        return new RobustDirection(centre, standardError, scatter, outliers);
    }

    private static double median(double[] v, int n) {
        return Medians.ofCopy(v, n);
    }
}
