package org.netconsole.app.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.site.MagneticDipole;
import org.netconsole.sim.site.Vec2;

/**
 * A simulated walk in a magnetic environment, reconstructed with the true knobs (K, declination, mounting),
 * and its scores against the simulator's truth: per step, was the field truly disturbed, and how far off is
 * the heading. For the magnetic-disturbance tests and measurements.
 */
record SimulatedSteel(SimulationResult sim, PreparedSession session, SessionResult result) {
    /** A step is truly disturbed when the local field turns a compass by more than this, degrees... */
    static final double TRUE_TURN_DEG = 2;
    /** ...or changes the field magnitude by more than this, uT. */
    static final double TRUE_FIELD_UT = 1.5;

    static SimulatedSteel run(Path dir, ScenarioSpec spec, long seed, LossProfile profile, MagneticDisturbances m)
            throws IOException {
        SimulationResult sim = FieldTest.run(spec, seed, profile, Dialect.TINYOS1, m);
        Path cap = Files.createTempFile(dir, "steel", ".uart");
        Files.write(cap, sim.relayCapture());
        PreparedSession s = DeadReckoning.prepare(
                DrInputs.load(List.of(cap), null).sessions().get(0),
                DrParameters.defaults().detector());
        GroundTruth t = sim.truth();
        DrParameters p = new DrParameters(
                t.subject().k(),
                t.magnetic().declinationDeg(),
                t.mounting().headingCorrectionDeg(),
                Double.NaN,
                Double.NaN,
                null,
                null);
        return new SimulatedSteel(sim, s, DeadReckoning.reconstruct(s, p));
    }

    /** Straight east through the test area with {@code dipoles} beside it, or with the path bent by {@code points}. */
    static ScenarioSpec polyline(double... eastNorth) {
        List<Vec2> pts = new java.util.ArrayList<>();
        for (int i = 0; i < eastNorth.length; i += 2) {
            pts.add(new Vec2(eastNorth[i], eastNorth[i + 1]));
        }
        return ScenarioSpec.polyline(pts);
    }

    /** Two ceiling-high steel objects 4 m apart around east 41, north 21 (a jog there stays inside their field). */
    static MagneticDisturbances twoBeams() {
        return MagneticDisturbances.with(List.of(
                new MagneticDipole(new Vec2(39, 21.3), 2.5, 100, -150, 450),
                new MagneticDipole(new Vec2(43, 21.3), 2.5, -150, 100, 450)));
    }

    Trajectory trajectory() {
        return result.trajectory();
    }

    Trajectory with(boolean bridge) {
        return session.trajectory(result.params().withBridge(bridge));
    }

    /** The true step a reconstructed step's time falls in, or null (standing). */
    GroundTruth.StepTruth trueStep(double t) {
        for (GroundTruth.StepTruth s : sim.truth().steps()) {
            if (s.tStartS() <= t && s.tEndS() >= t) {
                return s;
            }
        }
        return null;
    }

    boolean trulyDisturbed(GroundTruth.StepTruth s) {
        return Math.abs(s.field().headingDeg()) > TRUE_TURN_DEG
                || Math.abs(s.field().fieldUt() - sim.truth().magnetic().totalFieldUt()) > TRUE_FIELD_UT;
    }

    /** {hits, false alarms, misses, truly disturbed} over the received steps outside the calibration circle. */
    int[] detection(Trajectory t) {
        int[] r = new int[4];
        for (int i = 0; i < t.count(); i++) {
            GroundTruth.StepTruth s = trueStep(t.timeS()[i]);
            if (s == null || s.calibration() || t.interpolated()[i]) {
                continue;
            }
            boolean truly = trulyDisturbed(s);
            r[3] += truly ? 1 : 0;
            r[0] += truly && t.disturbed()[i] ? 1 : 0;
            r[1] += !truly && t.disturbed()[i] ? 1 : 0;
            r[2] += truly && !t.disturbed()[i] ? 1 : 0;
        }
        return r;
    }

    /** RMS of the received steps' heading error outside the calibration circle, degrees. */
    double headingRms(Trajectory t) {
        double ss = 0;
        int n = 0;
        for (int i = 0; i < t.count(); i++) {
            GroundTruth.StepTruth s = trueStep(t.timeS()[i]);
            if (s == null || s.calibration() || t.interpolated()[i]) {
                continue;
            }
            double e = Math.toDegrees(
                    Angles.shortestArc(Math.toRadians(s.headingDeg()), Math.toRadians(t.headingDeg()[i])));
            ss += e * e;
            n++;
        }
        return Math.sqrt(ss / n);
    }

    /** RMS of the position error at every step's time, metres. */
    double pathRms(Trajectory t) {
        return org.netconsole.app.accuracy.AccuracyMetrics.of(t, sim.truth(), 0).pathRmsPct()
                * sim.truth().totalDistanceM()
                / 100;
    }
}
