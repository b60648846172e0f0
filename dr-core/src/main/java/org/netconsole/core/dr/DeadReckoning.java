package org.netconsole.core.dr;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.TiltCompensation;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.Reassembler;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.DetectedSteps;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.ExtremumExtractor;
import org.netconsole.core.step.StepDetector;
import org.netconsole.core.trajectory.StepTable;
import org.netconsole.core.trajectory.TrajectoryParams;

/**
 * The wireless-assisted dead-reckoning pipeline (ALGORITHM.md) as pure functions:
 * messages -> {@link #reassemble} -> per session {@link #prepare} (steps 1-2 and the per-extremum
 * tilt compensation, cached in a {@link PreparedSession}) -> {@link PreparedSession#trajectory}
 * (steps 3-6, cheap, re-run on every knob move). {@link #run} does it all in one call.
 */
public final class DeadReckoning {
    private DeadReckoning() {
    }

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

    /** The expensive stages for one session. */
    public static PreparedSession prepare(SessionLines session, DetectorSettings settings) {
        Line.Header header = session.header().orElse(null);
        double rate = header != null ? header.sampleRateHz() : PreparedSession.DEFAULT_RATE_HZ;
        double startE = header != null ? header.startXDm() / 10.0 : 0;
        double startN = header != null ? header.startYDm() / 10.0 : 0;
        List<Extremum> candidates = ExtremumExtractor.extract(session.lines(), session.seq());
        DetectedSteps steps = new StepDetector(settings).detect(candidates, rate);
        List<Extremum> ext = new ArrayList<>(2 * steps.count());
        for (int i = 0; i < steps.count(); i++) {
            ext.add(steps.maxima().get(i));
            ext.add(steps.minima().get(i));
        }
        double[] hx = new double[ext.size()];
        double[] hy = new double[ext.size()];
        double[] hz = new double[ext.size()];
        TiltCompensation.compensate(ext, settings.maxHalfStepS() * rate, rate, hx, hy, hz);
        StepTable table = StepTable.build(steps, hx, hy, session, settings, rate, startE, startN);
        double[] span = PreparedSession.findCalibrationSpan(session.lines(), rate, steps, hx, hy);
        return new PreparedSession(session, steps, table, hx, hy, hz, rate, header != null, span[0], span[1]);
    }

    /** Resolves the calibration choice and the start for one prepared session and runs steps 3-6. */
    public static SessionResult reconstruct(PreparedSession s, DrParameters p) {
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
                PreparedSession.AutoCalibration a = s.autoCalibration(p.calibration().method(), p.calibration().refine());
                cal = a.calibration();
                note = "auto: " + a.note();
            }
        }
        TrajectoryParams tp = new TrajectoryParams(p.k(), p.declinationDeg(), p.rotationDeg(), p.startEast(),
                p.startNorth(), cal);
        return new SessionResult(s, tp, s.trajectory(tp), note);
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
     * Steps of the session's calibration walk (between 'E' lines 1 and 2), if it has one, are left
     * out: D is the length of the walk proper.
     */
    public static double calibrateK(PreparedSession s, double distanceM) {
        double[] span = s.calibrationSpanS().orElse(new double[] {Double.NaN, Double.NaN});
        double sum = s.table().factorSumOutside(span[0], span[1]);
        if (!(sum > 0)) {
            throw new IllegalArgumentException("no steps detected in session " + s.key().label() + ": cannot calibrate K");
        }
        return distanceM / sum;
    }

    /**
     * The heading rotation (mounting offset) that turns a straight walk of known direction onto it:
     * {@code directionDeg} minus the direction of the walk's net displacement with rotation 0,
     * leaving out the calibration walk. {@code p} supplies K, declination and the compass calibration.
     */
    public static double calibrateRotation(PreparedSession s, TrajectoryParams p, double directionDeg) {
        org.netconsole.core.trajectory.Trajectory t = s.trajectory(p.withAngles(p.declinationDeg(), 0));
        double[] span = s.calibrationSpanS().orElse(new double[] {Double.NaN, Double.NaN});
        double e = 0;
        double n = 0;
        for (int i = 0; i < t.count(); i++) {
            if (!(t.timeS()[i] >= span[0] && t.timeS()[i] <= span[1])) {
                double h = Math.toRadians(t.headingDeg()[i]);
                e += t.lengthM()[i] * Math.sin(h);
                n += t.lengthM()[i] * Math.cos(h);
            }
        }
        if (e == 0 && n == 0) {
            throw new IllegalArgumentException("no steps detected in session " + s.key().label()
                    + ": cannot calibrate the rotation");
        }
        return org.netconsole.core.heading.Angles.deg360(directionDeg - Math.toDegrees(Math.atan2(e, n)) + 180) - 180;
    }
}
