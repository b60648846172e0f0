package org.netconsole.core.dr;

import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.netconsole.core.heading.BothWaysCircle;
import org.netconsole.core.heading.CalibrationException;
import org.netconsole.core.heading.CalibrationRefiner;
import org.netconsole.core.heading.CircleRefit;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.heading.HorizontalField;
import org.netconsole.core.heading.LeanIron;
import org.netconsole.core.reassembly.ReassemblyReport;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectedSteps;
import org.netconsole.core.step.ExtremumColumns;
import org.netconsole.core.trajectory.StepTable;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;

/**
 * The expensive part of a reconstruction, done once per session: reassembly, step detection,
 * tilt-compensated Hx/Hy per extremum, the gap layout. Re-running steps 3-6 with other knobs is
 * {@link #trajectory(TrajectoryParams)} (or {@link #table()}'s computeInto for no allocation at
 * all). Immutable; safe to share between threads (e.g. built on a worker, re-run on the EDT).
 */
public final class PreparedSession {
    /** Sample rate assumed when the header line was lost (PROTOCOL.md: 3000 centi-Hz is the usual). */
    public static final double DEFAULT_RATE_HZ = 30.0;

    private final SessionLines lines;
    private final List<Long> implausible;
    private final DetectedSteps steps;
    private final StepTable table;
    private final double[] hx; // per step extremum, 2i max, 2i+1 min
    private final double[] hy;
    private final double[] hz;
    private final double[] hxStride; // stride means of hx, hy, hz (NaN without a whole stride around)
    private final double[] hyStride;
    private final double sampleRateHz;
    private final boolean headerReceived;
    private final TimeSpan calibration;
    private final CircleRefit.Pitch circlePitch;
    private final LeanIron.Shift lean; // null: no inclination given

    PreparedSession(
            SessionLines lines,
            List<Long> implausible,
            DetectedSteps steps,
            StepTable table,
            double[] hx,
            double[] hy,
            double[] hz,
            double[] hxStride,
            double[] hyStride,
            double sampleRateHz,
            boolean headerReceived,
            TimeSpan calibration,
            CircleRefit.Pitch circlePitch,
            LeanIron.Shift lean) {
        this.lines = lines;
        this.implausible = List.copyOf(implausible);
        this.steps = steps;
        this.table = table;
        this.hx = hx;
        this.hy = hy;
        this.hz = hz;
        this.hxStride = hxStride;
        this.hyStride = hyStride;
        this.sampleRateHz = sampleRateHz;
        this.headerReceived = headerReceived;
        this.calibration = calibration;
        this.circlePitch = circlePitch;
        this.lean = lean;
    }

    public SessionKey key() {
        return lines.key();
    }

    public ReassemblyReport report() {
        return lines.report();
    }

    public SessionLines lines() {
        return lines;
    }

    /**
     * lineSeq of the received sample lines whose az the sensor cannot report (corrupted after the
     * NavMote wrote them, {@link org.netconsole.core.msg.SensorRange}), ascending. Step detection and gap
     * compensation treat them as lost; {@link #report()} still counts them as received.
     */
    public List<Long> implausibleLines() {
        return implausible;
    }

    public DetectedSteps steps() {
        return steps;
    }

    public StepTable table() {
        return table;
    }

    public double sampleRateHz() {
        return sampleRateHz;
    }

    /** False if line 0 was lost: the rate is then assumed ({@value #DEFAULT_RATE_HZ} Hz) and the start is the origin. */
    public boolean headerReceived() {
        return headerReceived;
    }

    /** The calibration walk ('E' code 1 to code 2), seconds, if the session marks one. */
    public Optional<TimeSpan> calibrationSpanS() {
        return calibration.exists() ? Optional.of(calibration) : Optional.empty();
    }

    /** Steps 3-6 for these knobs. */
    public Trajectory trajectory(TrajectoryParams p) {
        return table.compute(p);
    }

    /**
     * Static calibration from the step extrema between {@code fromS} and {@code toS} (seconds since
     * the session started). Throws {@link CalibrationException} if the span cannot calibrate.
     */
    public CompassCalibration calibrate(double fromS, double toS, CompassCalibrator.Method method) {
        if (method == CompassCalibrator.Method.CIRCLE) {
            // the percentile method's checks refuse what is no circle (a partial arc, a straight walk)
            CompassCalibration percentile = calibrate(fromS, toS, CompassCalibrator.Method.PERCENTILE);
            CompassCalibration circle = refitCircle(fromS, toS);
            return circle != null ? circle : percentile; // too few strides for a conic
        }
        Field f = field(fromS, toS, true);
        return CompassCalibrator.calibrate(f.hx(), f.hy(), f.hz(), f.count(), method);
    }

    /** Calibration from the session's own calibration walk. */
    public CompassCalibration calibrateFromWalk(CompassCalibrator.Method method) {
        TimeSpan span = calibrationSpanS()
                .orElseThrow(() -> new CalibrationException("session " + key().label()
                        + " has no calibration walk ('E' lines code 1 and 2); give --from/--to"));
        return calibrate(span.fromS(), span.toS(), method);
    }

    /**
     * The automatic compass calibration (CalibrationChoice AUTO): from the calibration walk with
     * {@code method}, or none if there is no usable one; then, if {@code refine}, refined over the
     * session's walking outside the calibration walk when that walking went through all headings
     * ({@link CalibrationRefiner}). The note says in one line what was done and why.
     */
    public AutoCalibration autoCalibration(CompassCalibrator.Method method, boolean refine) {
        CompassCalibration base = CompassCalibration.NONE;
        String note;
        if (calibrationSpanS().isEmpty()) {
            note = "no calibration walk in the session";
        } else {
            try {
                base = calibrateFromWalk(method);
                note = String.format(Locale.ROOT, "from the calibration walk (%s)", base.method());
            } catch (CalibrationException e) {
                note = "calibration walk unusable: " + e.getMessage();
            }
        }
        if (!refine) {
            return new AutoCalibration(base, note);
        }
        CalibrationRefiner.Result r = refineOverWalk(base, calibration.fromS(), calibration.toS());
        return new AutoCalibration(
                r.calibration(), r.refined() ? note + ", " + r.reason() : note + "; not refined: " + r.reason());
    }

    /**
     * {@code base} refined over the session's step extrema outside {@code [fromS, toS]} (the
     * calibration walk; NaN: none), see {@link CalibrationRefiner}; an ellipse over all headings is
     * fitted to their stride means, which cancel the gait's attitude oscillation that spreads single
     * extrema across the ring ({@link org.netconsole.core.heading.TiltCompensation#strideMeans}).
     */
    public CalibrationRefiner.Result refineOverWalk(CompassCalibration base, double fromS, double toS) {
        Field f = field(fromS, toS, false, hx, hy);
        Field s = field(fromS, toS, false, hxStride, hyStride);
        CompassCalibration fit = Double.isNaN(fromS) ? null : refitCircle(fromS, toS);
        CompassCalibration circle = fit == null
                ? null
                : new CompassCalibration(
                        fit.xsf(),
                        fit.ysf(),
                        fit.xoff(),
                        fit.yoff(),
                        base.method().equals("circle") ? "circle" : base.method() + "+circle",
                        fit.xy());
        CompassCalibration b = circle != null ? circle : base;
        int evidence = Double.isNaN(fromS) ? 0 : count(fromS, toS, true);
        CalibrationRefiner.Result r =
                CalibrationRefiner.refine(b, f.hx(), f.hy(), f.count(), s.hx(), s.hy(), evidence, circle != null);
        if (circle == null || (r.refined() && r.allHeadings())) {
            return r; // the walk's own ellipse stands on its own: the circle only placed the cut around it
        }
        Field in = field(fromS, toS, true, hxStride, hyStride);
        BothWaysCircle.Fit both = CircleRefit.bothWays(in.hx(), in.hy(), in.count());
        String note = String.format(
                Locale.ROOT,
                "calibration circle re-fitted (a conic through its stride means%s%s)",
                both == null
                        ? ""
                        : String.format(
                                Locale.ROOT,
                                "; walked both ways, %.0f and %.0f deg: one shape, two centres %.2f uT apart, their"
                                        + " mean taken",
                                both.split().firstDeg(),
                                both.split().secondDeg(),
                                both.apartUt()),
                (circlePitch.radians() != 0 ? ", " + circlePitch.note() : "; " + circlePitch.note())
                        + (lean == null ? "" : "; " + lean.note()));
        return new CalibrationRefiner.Result(
                r.calibration(),
                true,
                r.points(),
                r.shiftUt(),
                r.radiusUt(),
                r.allHeadings(),
                note + (r.refined() ? "; " + r.reason() : "; walk: " + r.reason()));
    }

    /**
     * The calibration walk between {@code fromS} and {@code toS} re-fitted as a conic through its stride means
     * ({@link CircleRefit#refit}), its pitch already levelled with the walk's (prepare); null if it has too few.
     */
    public CompassCalibration refitCircle(double fromS, double toS) {
        Field in = field(fromS, toS, true, hxStride, hyStride);
        return CircleRefit.refit(in.hx(), in.hy(), in.count());
    }

    /** The calibration circle's pitch against the walk's, taken out of its extrema when the session was prepared. */
    public CircleRefit.Pitch circlePitch() {
        return circlePitch;
    }

    /** The first {@code count} entries of hx, hy, hz: step extrema picked by {@link #field}. */
    private record Field(double[] hx, double[] hy, double[] hz, int count) {}

    /**
     * The step extrema inside {@code [fromS, toS]} ({@code inside}) or outside it (NaN bounds: an
     * empty span, so outside is everything).
     */
    private Field field(double fromS, double toS, boolean inside) {
        return field(fromS, toS, inside, hx, hy, hz);
    }

    /** {@link #field(double, double, boolean)} of the given per-extremum (Hx, Hy), without Hz. */
    private Field field(double fromS, double toS, boolean inside, double[] fx, double[] fy) {
        return field(fromS, toS, inside, fx, fy, null);
    }

    /**
     * {@link #field(double, double, boolean)} of the given per-extremum (Hx, Hy, Hz; null: none). The arrays
     * themselves when every extremum is picked: the callers only read them, and a day's walk has 700,000.
     */
    private Field field(double fromS, double toS, boolean inside, double[] fx, double[] fy, double[] fz) {
        int size = count(fromS, toS, inside);
        if (size == fx.length) {
            return new Field(fx, fy, fz, size);
        }
        double[] x = new double[size];
        double[] y = new double[size];
        double[] z = fz == null ? null : new double[size];
        ExtremumColumns max = ExtremumColumns.copyOf(steps.maxima());
        ExtremumColumns min = ExtremumColumns.copyOf(steps.minima());
        int c = StepSpans.field(
                max,
                min,
                steps.count(),
                new StepSpans.Span(sampleRateHz, fromS, toS, inside),
                new StepSpans.Pick(fx, fy, fz, x, y, z));
        return new Field(x, y, z, c);
    }

    /** How many step extrema lie inside {@code [fromS, toS]} ({@code inside}) or outside it. */
    private int count(double fromS, double toS, boolean inside) {
        ExtremumColumns max = ExtremumColumns.copyOf(steps.maxima());
        ExtremumColumns min = ExtremumColumns.copyOf(steps.minima());
        return StepSpans.count(max, min, steps.count(), new StepSpans.Span(sampleRateHz, fromS, toS, inside));
    }

    /** An automatic calibration and how it came about. */
    public record AutoCalibration(CompassCalibration calibration, String note) {}

    /** Tilt-compensated (Hx, Hy), microtesla, of every step extremum (step i's maximum, then its minimum). */
    public HorizontalField horizontalField() {
        return new HorizontalField(hx, hy);
    }
}
