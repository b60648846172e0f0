package org.netconsole.app.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.ToDoubleFunction;
import org.netconsole.app.accuracy.HeadingDecomposition;
import org.netconsole.app.accuracy.StepClasses;
import org.netconsole.core.dr.CalibrationChoice;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.stats.Medians;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.cli.types.EastNorth;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.sensor.BodyIron;
import org.netconsole.sim.sensor.Mounting;

/**
 * {@code accuracy --walks ... --heading-floor}: where a walk's heading error comes from. Each variant is processed
 * with the true rotation (mounting yaw) and declination, so that only the compass calibration and the per-step
 * heading differ: the session as recorded with the circle's calibration and with the reference (a clean lap of the
 * same NavMote), then the same walk by a NavMote without body iron (the same mounting, gait and noise: the true
 * calibration is the identity) calibrated by nothing, by its own circle, and with the site's steel. Each is split
 * by {@link HeadingDecomposition} into the calibration's share and the per-step share; the true calibration's
 * steps are also collected by {@link StepClasses}.
 */
final class HeadingFloor {
    /** The variants, in table order. */
    enum Variant {
        CIRCLE("circle's calibration"),
        REFERENCE("reference (a clean lap)"),
        TRUE("true calibration (no iron, no steel)"),
        TRUE_STEEL("true calibration, the site's steel"),
        CIRCLE_NO_IRON("no iron, the circle's calibration");

        final String label;

        Variant(String label) {
            this.label = label;
        }
    }

    private HeadingFloor() {}

    /** The decomposition of every variant for one walk and seed. */
    static HeadingDecomposition[] trial(
            String walk, ScenarioSpec spec, long seed, Path dir, List<StepClasses.StepError> classes)
            throws IOException {
        SimulationResult run = FieldTest.run(spec, seed, LossProfile.FIELD, Dialect.TINYOS1, MagneticDisturbances.SITE);
        GroundTruth.MountingInfo mi = run.truth().mounting();
        ScenarioSpec ironFree =
                spec.withIron(BodyIron.none()).withMounting(new Mounting(mi.yawDeg(), mi.pitchDeg(), mi.rollDeg()));
        SimulationResult clean =
                FieldTest.run(ironFree, seed, LossProfile.FIELD, Dialect.TINYOS1, MagneticDisturbances.NONE);
        SimulationResult steel =
                FieldTest.run(ironFree, seed, LossProfile.FIELD, Dialect.TINYOS1, MagneticDisturbances.SITE);
        CompassCalibration reference = AccuracyCommand.referenceCalibration(spec, seed, dir);
        HeadingDecomposition[] out = new HeadingDecomposition[Variant.values().length];
        for (Variant v : Variant.values()) {
            SimulationResult r = switch (v) {
                case CIRCLE, REFERENCE -> run;
                case TRUE, CIRCLE_NO_IRON -> clean;
                case TRUE_STEEL -> steel;
            };
            Path cap = dir.resolve(walk + "-floor-" + seed + "-" + v.ordinal() + ".uart");
            Files.write(cap, r.relayCapture());
            DrOptions o = new DrOptions();
            o.k = r.truth().subject().k();
            PreparedSession s = DeadReckoning.prepare(
                    DrInputs.load(List.of(cap), null).sessions().get(0), DetectorSettings.DEFAULTS, o.k);
            o.declination = r.truth().magnetic().declinationDeg();
            o.rotation = mi.headingCorrectionDeg();
            o.start = new EastNorth(r.truth().startEast(), r.truth().startNorth());
            DrParameters p = o.parameters();
            if (v == Variant.REFERENCE) {
                p = p.withCalibration(CalibrationChoice.of(reference));
            } else if (v == Variant.TRUE || v == Variant.TRUE_STEEL) {
                p = p.withCalibration(CalibrationChoice.of(CompassCalibration.NONE));
            }
            Trajectory t = DeadReckoning.reconstruct(s, p).trajectory();
            out[v.ordinal()] = HeadingDecomposition.of(t, r.truth());
            if (v == Variant.TRUE) {
                classes.addAll(StepClasses.of(t, r.truth()));
            }
        }
        return out;
    }

    /** One markdown table: per walk and variant, the median over seeds of each figure. */
    static String markdown(List<String> walks, List<HeadingDecomposition[][]> perWalk) {
        StringBuilder sb = new StringBuilder("\n| walk | calibration | heading median deg | |mean| deg "
                + "| calibration share deg | per-step share deg |\n| --- | --- | --- | --- | --- | --- |\n");
        for (int w = 0; w < walks.size(); w++) {
            HeadingDecomposition[][] seeds = perWalk.get(w);
            for (Variant v : Variant.values()) {
                int i = v.ordinal();
                sb.append(String.format(
                        Locale.ROOT,
                        "| %s | %s | %.2f | %.2f | %.2f | %.2f |%n",
                        walks.get(w),
                        v.label,
                        median(seeds, i, HeadingDecomposition::medianDeg),
                        median(seeds, i, d -> Math.abs(d.meanDeg())),
                        median(seeds, i, HeadingDecomposition::headingDeg),
                        median(seeds, i, HeadingDecomposition::residualDeg)));
            }
        }
        return sb.append("\n(median over seeds; true rotation and declination in every row; calibration share: the "
                        + "one- and two-cycle-per-turn part of the error, per-step share: what is left)\n")
                .toString();
    }

    private static double median(HeadingDecomposition[][] seeds, int v, ToDoubleFunction<HeadingDecomposition> f) {
        double[] x =
                Arrays.stream(seeds).mapToDouble(s -> f.applyAsDouble(s[v])).toArray();
        return Medians.ofFirst(x, x.length);
    }
}
