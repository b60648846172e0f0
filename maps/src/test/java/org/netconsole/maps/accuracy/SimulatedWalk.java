package org.netconsole.maps.accuracy;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.dr.CalibrationChoice;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.MessageCodec;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.wire.Dialect;
import org.netconsole.core.wire.FrameDecoder;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;

/**
 * One simulated field test and its dead-reckoning reconstruction: the simulator's relay capture,
 * decoded with dr-core's frame decoder and message codec, through {@link DeadReckoning}, with
 * knobs the caller chooses; ground truth for comparison.
 */
final class SimulatedWalk {

    final GroundTruth truth;
    final List<Message> messages = new ArrayList<>();

    SimulatedWalk(ScenarioSpec spec, long seed, LossProfile profile) {
        SimulationResult r = FieldTest.run(spec, seed, profile, Dialect.TINYOS1);
        truth = r.truth();
        FrameDecoder d = new FrameDecoder(f -> {
            if (f.packet() != null) {
                messages.add(MessageCodec.decode(f.packet()));
            }
        });
        d.feed(r.relayCapture());
    }

    /** The true knobs: the subject's K, the field's declination, the mounting's heading correction, the true start. */
    DrParameters trueKnobs() {
        return new DrParameters(
                truth.subject().k(),
                truth.magnetic().declinationDeg(),
                truth.mounting().headingCorrectionDeg(),
                truth.startEast(),
                truth.startNorth(),
                CalibrationChoice.AUTO,
                DetectorSettings.DEFAULTS);
    }

    /** The true knobs spoilt: start moved by (de, dn), K times kFactor, rotation plus rotDeg. */
    DrParameters spoiltKnobs(double de, double dn, double kFactor, double rotDeg) {
        DrParameters t = trueKnobs();
        return new DrParameters(
                t.k() * kFactor,
                t.declinationDeg(),
                t.rotationDeg() + rotDeg,
                t.startEast() + de,
                t.startNorth() + dn,
                t.calibration(),
                t.detector());
    }

    SessionResult reconstruct(DrParameters p) {
        List<SessionResult> all = DeadReckoning.run(messages, p);
        if (all.size() != 1) {
            throw new IllegalStateException("expected one session, got " + all.size());
        }
        return all.get(0);
    }

    LocalPoint trueStart() {
        return new LocalPoint(truth.startEast(), truth.startNorth());
    }

    /** The true positions (the path's centre line) as track points. */
    List<TrackPoint> truePath() {
        List<TrackPoint> out = new ArrayList<>();
        for (GroundTruth.PathPoint p : truth.path()) {
            out.add(new TrackPoint(p.t(), p.east(), p.north(), false));
        }
        return out;
    }

    /**
     * When the walk proper starts: the end of the stand after the calibration circle (the subject is
     * back at the start then), 0 without a calibration walk.
     */
    double walkStartS() {
        return truth.stops().stream()
                .filter(s -> s.reason().startsWith("calibration"))
                .mapToDouble(GroundTruth.StopTruth::tEndS)
                .findFirst()
                .orElse(calibrationEndS());
    }

    /** When the calibration walk ended (0 without one). */
    double calibrationEndS() {
        return truth.calibration().present() ? truth.calibration().endS() : 0;
    }
}
