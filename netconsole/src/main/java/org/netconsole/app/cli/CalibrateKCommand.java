package org.netconsole.app.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.Plausibility;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.RotationEstimate;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.dr.TimeSpan;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Weinberg;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.CalibrationArg;
import org.netconsole.link.cli.types.InputFile;
import org.netconsole.link.cli.types.Numbers;
import org.netconsole.link.cli.types.Plural;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code calibrate-k CAPTURE --distance METRES}: Weinberg K from a walk of known length. */
@Command(
        name = "calibrate-k",
        mixinStandardHelpOptions = true,
        description = {
            "Prints Weinberg K for a walk of known length.",
            "K = D / sum((Amax-Amin)^(1/4)) over the walk's steps (paper eq. 1), with steps lost in gaps",
            "filled in first, so lost lines do not inflate K. A distance the steps cannot cover is refused."
        })
public final class CalibrateKCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "CAPTURE", description = "capture file(s) or JSON Lines dumps of the walk")
    List<Path> inputs;

    @Option(
            names = "--distance",
            required = true,
            paramLabel = "METRES",
            converter = Numbers.Positive.class,
            description = "the walked distance (refused when the walk's steps cannot cover it: a mean step outside "
                    + "0.1-2.5 m)")
    double distance;

    @Option(
            names = "--direction",
            paramLabel = "DEG",
            converter = Numbers.Angle.class,
            description = "the walk's true direction (degrees from true north, -180..360): also print the heading "
                    + "rotation (mounting offset) for process --rotation")
    Double direction;

    @Option(
            names = "--declination",
            paramLabel = "DEG",
            converter = Numbers.Angle.class,
            description = "magnetic declination for --direction, -180..360 (default 0)")
    double declination;

    @Mixin
    InclinationOption inclination;

    @Option(
            names = "--calibration",
            paramLabel = "auto|none|FILE",
            converter = CalibrationArg.Converter.class,
            description = "compass calibration for --direction (default auto: the session's calibration walk)")
    CalibrationArg calibration = CalibrationArg.AUTO;

    @Mixin
    SessionOption session;

    @Spec
    CommandSpec spec;

    /**
     * What calibrate-k found; rotation (and its estimate) is NaN (null) unless a direction was given.
     *
     * @param walkSteps the steps K was calibrated on (the calibration walk's left out)
     */
    public record KResult(
            String session,
            double k,
            double rotationDeg,
            int steps,
            int interpolated,
            boolean calibrationWalkLeftOut,
            RotationEstimate rotation,
            int walkSteps) {}

    @Override
    public Integer call() {
        InputFile.checkAll(inputs);
        DrOptions o = new DrOptions();
        o.declination = declination;
        o.calibration = calibration;
        o.inclination = inclination;
        KResult r = calibrate(inputs, distance, session, DetectorSettings.DEFAULTS, direction, o);
        for (String w : plausibility(r, distance)) {
            spec.commandLine().getErr().println("calibrate-k: warning: " + w);
        }
        spec.commandLine().getOut().println(String.format(Locale.ROOT, "%.4f", r.k()));
        if (direction != null) {
            spec.commandLine().getOut().println(String.format(Locale.ROOT, "%.2f", r.rotationDeg()));
        }
        spec.commandLine()
                .getErr()
                .println(String.format(
                        Locale.ROOT,
                        "session %s: K %.4f from %s (%d interpolated) over %.2f m%s%s",
                        r.session(),
                        r.k(),
                        Plural.of(r.steps(), "step"),
                        r.interpolated(),
                        distance,
                        r.calibrationWalkLeftOut() ? ", calibration walk left out" : "",
                        direction == null
                                ? ""
                                : String.format(
                                        Locale.ROOT,
                                        "; rotation %.2f deg +- %.2f (standard error from the steps' scatter, not counting the compass "
                                                + "calibration's error at this heading; %s, %d left out as off the walk's direction, "
                                                + "step scatter %.1f deg)",
                                        r.rotationDeg(),
                                        r.rotation().standardErrorDeg(),
                                        Plural.of(r.rotation().steps(), "step"),
                                        r.rotation().outliers(),
                                        r.rotation().scatterDeg())));
        return 0;
    }

    /**
     * The distance against the walk's steps: a mean step no walk has is refused (the capture holds
     * another walk than the one measured, or --distance is wrong: a 1.2 km track with --distance 75
     * gave K 0.034); a K or a mean step outside the usual ranges comes back as warnings.
     */
    static List<String> plausibility(KResult r, double distance) {
        double step = distance / Math.max(1, r.walkSteps());
        Optional<Plausibility.Finding> s = Plausibility.meanStepLength(step);
        String over = String.format(
                Locale.ROOT, "--distance %s m over %s", Plausibility.num(distance), Plural.of(r.walkSteps(), "step"));
        if (s.isPresent() && s.get().impossible()) {
            throw new Cli.UserException(
                    over + " gives " + s.get().message() + ": the capture holds another walk (about "
                            + Plausibility.num(Weinberg.DEFAULT_K / r.k() * distance) + " m at K "
                            + Plausibility.num(Weinberg.DEFAULT_K) + ") or the distance is wrong");
        }
        List<String> w = new ArrayList<>();
        s.ifPresent(f -> w.add(over + " gives " + f.message()));
        Plausibility.k(r.k())
                .ifPresent(
                        f -> w.add(f.message() + ": check --distance and that the capture is the measured" + " walk"));
        return w;
    }

    /**
     * The calibrate-k code path, also used by the accuracy benchmark. {@code direction} (nullable)
     * asks for the rotation too, with the declination and compass calibration of {@code knobs}.
     */
    public static KResult calibrate(
            List<Path> inputs,
            double distance,
            SessionOption which,
            DetectorSettings detector,
            Double direction,
            DrOptions knobs) {
        if (!(distance > 0) || !Double.isFinite(distance)) {
            throw new Cli.UserException("--distance must be a positive number of metres, not " + distance);
        }
        DrInputs.Loaded loaded = DrInputs.load(inputs, null);
        PreparedSession s = DeadReckoning.prepare(
                which.pick(loaded.sessions()), detector, Weinberg.DEFAULT_K, knobs.inclinationDeg());
        if (s.table().size() == 0) {
            throw new Cli.UserException("session " + s.key().label() + ": no steps detected, cannot calibrate K");
        }
        double k = DeadReckoning.calibrateK(s, distance);
        TimeSpan span = DeadReckoning.calibrationBout(s);
        int walkSteps = 0;
        for (int i = 0; i < s.table().size(); i++) {
            double t = s.table().timeS(i);
            walkSteps += span.contains(t) ? 0 : 1;
        }
        RotationEstimate rotation = null;
        if (direction != null) {
            DrParameters p = knobs.parameters().withK(k);
            SessionResult r = DeadReckoning.reconstruct(s, p);
            rotation = DeadReckoning.estimateRotation(s, r.params(), direction);
        }
        return new KResult(
                s.key().label(),
                k,
                rotation == null ? Double.NaN : rotation.rotationDeg(),
                s.table().size(),
                s.table().inferredSteps(),
                s.calibrationSpanS().isPresent(),
                rotation,
                walkSteps);
    }
}
