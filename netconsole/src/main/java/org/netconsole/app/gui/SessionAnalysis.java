package org.netconsole.app.gui;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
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
import org.netconsole.core.step.ExtremumExtractor;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryBuffer;
import org.netconsole.core.trajectory.TrajectoryParams;

/**
 * One session prepared for the Trajectory and Plots tabs: the expensive stages (reassembly, step
 * detection, tilt compensation, calibration from the walk) done once off the EDT, then steps 3-6
 * re-run into reused arrays on every knob move. Display-free, so it is tested and benchmarked
 * without a window. {@link #compute} is for one thread at a time (the EDT).
 */
public final class SessionAnalysis {
    private final PreparedSession prepared;
    private final CompassCalibration autoCalibration;
    private final String calibrationNote;
    private final Knobs defaults;
    private final List<Extremum> candidates;
    private final Set<Long> accepted = new HashSet<>();
    private final TrajectoryBuffer buffer = new TrajectoryBuffer();

    private SessionAnalysis(PreparedSession prepared, List<Extremum> candidates) {
        this.prepared = prepared;
        this.candidates = List.copyOf(candidates);
        PreparedSession.AutoCalibration auto = prepared.autoCalibration(CompassCalibrator.Method.PERCENTILE, true);
        CompassCalibration cal = auto.calibration();
        String note = String.format(java.util.Locale.ROOT, "compass: %s; Xsf %.3f, Ysf %.3f%s", auto.note(), cal.xsf(),
                cal.ysf(), cal.xy() == 0 ? "" : String.format(java.util.Locale.ROOT, ", xy %.3f", cal.xy()));
        this.autoCalibration = cal;
        this.calibrationNote = note;
        var table = prepared.table();
        this.defaults = new Knobs(table.headerEast(), table.headerNorth(), TrajectoryParams.DEFAULT_K, cal.xoff(),
                cal.yoff(), 0, 0);
        for (int i = 0; i < prepared.steps().count(); i++) {
            accepted.add(key(prepared.steps().maxima().get(i)));
            accepted.add(key(prepared.steps().minima().get(i)));
        }
    }

    private static long key(Extremum e) {
        return (long) e.tick() << 1 | (e.max() ? 1 : 0);
    }

    /**
     * Prepares session {@code key} from the messages received so far (only its EXFIL lines are
     * used). {@code progress} gets 0..100; {@code cancelled} is polled between stages. Returns null
     * when cancelled. Runs on a worker thread.
     */
    public static SessionAnalysis prepare(Iterable<? extends Message> messages, SessionKey key,
                                          DetectorSettings settings, IntConsumer progress, BooleanSupplier cancelled) {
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
        SessionLines lines = DeadReckoning.reassemble(mine).stream().filter(s -> s.key().equals(key)).findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no lines of session " + key.label() + " yet"));
        if (cancelled.getAsBoolean()) {
            return null;
        }
        progress.accept(45);
        PreparedSession p = DeadReckoning.prepare(lines, settings);
        if (cancelled.getAsBoolean()) {
            return null;
        }
        progress.accept(85);
        List<Extremum> cands = ExtremumExtractor.extract(lines.lines(), lines.seq());
        progress.accept(100);
        return new SessionAnalysis(p, cands);
    }

    public PreparedSession prepared() {
        return prepared;
    }

    public SessionKey key() {
        return prepared.key();
    }

    /** The knobs' computed defaults: header start, K 0.55, offsets from the calibration walk, no turn. */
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
        return new CompassCalibration(autoCalibration.xsf(), autoCalibration.ysf(), k.xOff(), k.yOff(),
                k.xOff() == autoCalibration.xoff() && k.yOff() == autoCalibration.yoff()
                        ? autoCalibration.method() : "manual", autoCalibration.xy());
    }

    public TrajectoryParams params(Knobs k) {
        return new TrajectoryParams(k.k(), k.declinationDeg(), k.rotationDeg(), k.startEast(), k.startNorth(),
                calibration(k));
    }

    /**
     * Steps 3-6 for {@code k} into this analysis' own arrays (no allocation per step): the result
     * is valid until the next call. EDT only.
     */
    public Trajectory compute(Knobs k) {
        return prepared.table().computeInto(params(k), buffer);
    }

    /** Every candidate extremum the NavMote reported (accepted and rejected), in time order. */
    public List<Extremum> candidates() {
        return candidates;
    }

    public boolean isAccepted(Extremum e) {
        return accepted.contains(key(e));
    }

    public double sampleRateHz() {
        return prepared.sampleRateHz();
    }
}
