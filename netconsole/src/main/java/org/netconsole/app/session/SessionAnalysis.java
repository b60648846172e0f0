package org.netconsole.app.session;

import java.util.ArrayList;
import java.util.List;
import java.util.function.BooleanSupplier;
import java.util.function.IntConsumer;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryBuffer;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.matching.ClosedWalk;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.maps.matching.LoopClosure;
import org.netconsole.maps.matching.LoopClosureBuffer;
import org.netconsole.maps.matching.MapMatcher;

/**
 * One session prepared for the Trajectory and Plots tabs: the expensive stages (reassembly, step
 * detection, tilt compensation, calibration from the walk) done once off the EDT, then steps 3-6
 * re-run into reused arrays on every knob move. Display-free, so it is tested and benchmarked
 * without a window. {@link #compute}, {@link #walk} and {@link #fit} are for one thread at a time (the EDT).
 */
public final class SessionAnalysis {
    private final PreparedSession prepared;
    private final double speedK;
    private final CompassCalibration autoCalibration;
    private final String calibrationNote;
    private final Knobs defaults;
    private final SessionIdentity identity;
    private final Extrema extrema;
    private final TrajectoryBuffer buffer = new TrajectoryBuffer();
    private final LoopClosureBuffer closer = new LoopClosureBuffer();

    /**
     * The walk for one set of knobs: {@code open} as steps 3-6 give it and, when the loop closure is on
     * (and there are steps), {@code closure}: the closed walk and the misclosure removed. Both are
     * valid until the next {@link #walk} or {@link #compute} (their arrays are reused).
     */
    public record Walk(Trajectory open, ClosedWalk closure) {
        /** What the operator sees and exports: the closed walk when the loop is closed. */
        public Trajectory shown() {
            return closure == null ? open : closure.trajectory();
        }
    }

    private SessionAnalysis(PreparedSession prepared, double speedK, Extrema extrema) {
        this.prepared = prepared;
        this.speedK = speedK;
        this.extrema = extrema;
        this.identity = SessionIdentity.of(prepared.lines());
        PreparedSession.AutoCalibration auto = prepared.autoCalibration(CompassCalibrator.Method.CIRCLE, true);
        CompassCalibration cal = auto.calibration();
        String note = String.format(
                java.util.Locale.ROOT,
                "compass: %s; Xsf %.3f, Ysf %.3f%s",
                auto.note(),
                cal.xsf(),
                cal.ysf(),
                cal.xy() == 0 ? "" : String.format(java.util.Locale.ROOT, ", xy %.3f", cal.xy()));
        this.autoCalibration = cal;
        this.calibrationNote = note;
        var table = prepared.table();
        this.defaults =
                new Knobs(table.headerEast(), table.headerNorth(), Weinberg.DEFAULT_K, cal.xoff(), cal.yoff(), 0, 0);
    }

    /** {@link #prepare(Iterable, SessionKey, DetectorSettings, double, IntConsumer, BooleanSupplier)} with the typical K. */
    public static SessionAnalysis prepare(
            Iterable<? extends Message> messages,
            SessionKey key,
            DetectorSettings settings,
            IntConsumer progress,
            BooleanSupplier cancelled) {
        return prepare(messages, key, settings, Weinberg.DEFAULT_K, progress, cancelled);
    }

    /**
     * Prepares session {@code key} from the messages received so far (only its EXFIL lines are
     * used), the turns' centripetal correction sized with {@code speedK} as {@code process --k} does.
     * {@code progress} gets 0..100; {@code cancelled} is polled between stages. Returns null
     * when cancelled. Runs on a worker thread.
     */
    public static SessionAnalysis prepare(
            Iterable<? extends Message> messages,
            SessionKey key,
            DetectorSettings settings,
            double speedK,
            IntConsumer progress,
            BooleanSupplier cancelled) {
        progress.accept(5);
        List<Message> mine = new ArrayList<>();
        for (Message m : messages) {
            if (m instanceof Message.Exfil x && x.navmote() == key.navmote() && x.session() == key.session()) {
                mine.add(m);
            }
        }
        if (cancelled.getAsBoolean()) {
            return null;
        }
        progress.accept(25);
        SessionLines lines = DeadReckoning.reassemble(mine).stream()
                .filter(s -> s.key().equals(key))
                .findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no lines of session " + key.label() + " yet"));
        if (cancelled.getAsBoolean()) {
            return null;
        }
        progress.accept(45);
        PreparedSession p = DeadReckoning.prepare(lines, settings, speedK);
        if (cancelled.getAsBoolean()) {
            return null;
        }
        progress.accept(85);
        Extrema extrema = Extrema.of(p);
        progress.accept(100);
        return new SessionAnalysis(p, speedK, extrema);
    }

    /** The K whose speed sized the turns' centripetal correction (the headings); steps 3-6 take any K. */
    public double speedK() {
        return speedK;
    }

    public PreparedSession prepared() {
        return prepared;
    }

    public SessionKey key() {
        return prepared.key();
    }

    /** Which capture this is (header start time and a digest of its first lines): the key of saved knobs. */
    public SessionIdentity identity() {
        return identity;
    }

    /** The knobs' computed defaults: header start, K {@link Weinberg#DEFAULT_K}, offsets from the calibration walk, no turn. */
    public Knobs defaults() {
        return defaults;
    }

    public CompassCalibration autoCalibration() {
        return autoCalibration;
    }

    public String calibrationNote() {
        return calibrationNote;
    }

    /** The calibration the knobs describe: the walk's scale factors with the knobs' offsets. */
    public CompassCalibration calibration(Knobs k) {
        return new CompassCalibration(
                autoCalibration.xsf(),
                autoCalibration.ysf(),
                k.xOff(),
                k.yOff(),
                k.xOff() == autoCalibration.xoff() && k.yOff() == autoCalibration.yoff()
                        ? autoCalibration.method()
                        : "manual",
                autoCalibration.xy());
    }

    public TrajectoryParams params(Knobs k) {
        return new TrajectoryParams(
                k.k(), k.declinationDeg(), k.rotationDeg(), k.startEast(), k.startNorth(), calibration(k));
    }

    /**
     * Steps 3-6 for {@code k} into this analysis' own arrays (no allocation per step): the result
     * is valid until the next call. EDT only.
     */
    public Trajectory compute(Knobs k) {
        return prepared.table().computeInto(params(k), buffer);
    }

    /**
     * Steps 3-6 for {@code k}, then the loop closure when {@code k} asks for it: the closure is O(n)
     * into its own reused arrays, so a knob move still repaints at once. EDT only.
     */
    public Walk walk(Knobs k) {
        Trajectory open = compute(k);
        if (!k.loopClosed() || open.count() == 0) {
            return new Walk(open, null);
        }
        return new Walk(open, closer.close(open, LoopClosureBuffer.wholeWalk(open)));
    }

    /**
     * Map matching of the walk for {@code k} to {@code points}, as {@code process --control-point} does:
     * with the loop closed, the knobs are fitted to the closed walk ({@link MapMatcher#fit} closes it
     * first), so the residuals are those of the walk the operator will see after the fit.
     *
     * @throws IllegalArgumentException with no control points, or when they cannot determine the fit
     */
    public MapMatcher.Result fit(Knobs k, List<ControlPoint> points) {
        if (points.isEmpty()) {
            throw new IllegalArgumentException(
                    "no control points: drag from the walk to where it was with the" + " Control points tool first");
        }
        Trajectory open = compute(k);
        LoopClosure closure = k.loopClosed() && open.count() > 0 ? LoopClosureBuffer.wholeWalk(open) : null;
        return MapMatcher.fit(open, points, closure);
    }

    /** The knobs after a fit: start, K and rotation set; offsets, declination and the loop closure kept. */
    public static Knobs fitted(Knobs k, MapMatcher.Result r) {
        var c = r.correction();
        return k.with(Knobs.Knob.START_E, c.startEast())
                .with(Knobs.Knob.START_N, c.startNorth())
                .with(Knobs.Knob.K, c.applyToK(k.k()))
                .with(Knobs.Knob.ROTATION, wrap180(c.applyToRotation(k.rotationDeg())));
    }

    /** An angle in (-180, 180]: the rotation knob's span, so a fit's rotation is never clamped. */
    static double wrap180(double deg) {
        double d = deg % 360;
        return d > 180 ? d - 360 : d <= -180 ? d + 360 : d;
    }

    /** Every candidate extremum the NavMote reported (accepted and rejected), in time order. */
    public List<Extremum> candidates() {
        return extrema.candidates();
    }

    public boolean isAccepted(Extremum e) {
        return extrema.isAccepted(e);
    }

    /** The candidate extrema with what step detection accepted (Figs. 9-10). */
    public Extrema extrema() {
        return extrema;
    }

    public double sampleRateHz() {
        return prepared.sampleRateHz();
    }
}
