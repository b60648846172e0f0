package org.netconsole.app.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.netconsole.app.Cli;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.RotationEstimate;
import org.netconsole.core.step.DetectorSettings;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code calibrate-k CAPTURE --distance METRES}: Weinberg K from a walk of known length. */
@Command(name = "calibrate-k", mixinStandardHelpOptions = true,
        description = {"Prints Weinberg K = D / sum((Amax-Amin)^(1/4)) for a walk of known length D (paper eq. 1),",
                "with steps lost in gaps filled in first, so lost lines do not inflate K."})
public final class CalibrateKCommand implements Callable<Integer> {
    @Parameters(arity = "1..*", paramLabel = "CAPTURE", description = "capture file(s) or JSON Lines dumps of the walk")
    List<Path> inputs;

    @Option(names = "--distance", required = true, paramLabel = "METRES", description = "the walked distance")
    double distance;

    @Option(names = "--direction", paramLabel = "DEG",
            description = "the walk's true direction (degrees from true north): also print the heading rotation "
                    + "(mounting offset) for process --rotation")
    Double direction;

    @Option(names = "--declination", paramLabel = "DEG", description = "magnetic declination for --direction (default 0)")
    double declination;

    @Option(names = "--calibration", paramLabel = "auto|none|FILE",
            description = "compass calibration for --direction (default auto: the session's calibration walk)")
    String calibration = "auto";

    @Mixin
    SessionOption session;

    @Spec
    CommandSpec spec;

    /**
     * What calibrate-k found; rotation (and its estimate) is NaN (null) unless a direction was given.
     */
    public record KResult(String session, double k, double rotationDeg, int steps, int interpolated,
                          boolean calibrationWalkLeftOut, RotationEstimate rotation) {
    }

    @Override
    public Integer call() {
        DrOptions o = new DrOptions();
        o.declination = declination;
        o.calibration = calibration;
        KResult r = calibrate(inputs, distance, session, DetectorSettings.DEFAULTS, direction, o);
        spec.commandLine().getOut().println(String.format(Locale.ROOT, "%.4f", r.k()));
        if (direction != null) {
            spec.commandLine().getOut().println(String.format(Locale.ROOT, "%.2f", r.rotationDeg()));
        }
        spec.commandLine().getErr().println(String.format(Locale.ROOT,
                "session %s: K %.4f from %d steps (%d interpolated) over %.2f m%s%s", r.session(), r.k(), r.steps(),
                r.interpolated(), distance, r.calibrationWalkLeftOut() ? ", calibration walk left out" : "",
                direction == null ? "" : String.format(Locale.ROOT,
                        "; rotation %.2f deg +- %.2f (standard error from the steps' scatter, not counting the compass "
                                + "calibration's error at this heading; %d steps, %d left out as off the walk's direction, "
                                + "step scatter %.1f deg)", r.rotationDeg(), r.rotation().standardErrorDeg(),
                        r.rotation().steps(), r.rotation().outliers(), r.rotation().scatterDeg())));
        return 0;
    }

    /**
     * The calibrate-k code path, also used by the accuracy benchmark. {@code direction} (nullable)
     * asks for the rotation too, with the declination and compass calibration of {@code knobs}.
     */
    public static KResult calibrate(List<Path> inputs, double distance, SessionOption which, DetectorSettings detector,
                                    Double direction, DrOptions knobs) {
        if (!(distance > 0) || !Double.isFinite(distance)) {
            throw new Cli.UserException("--distance must be a positive number of metres, not " + distance);
        }
        DrInputs.Loaded loaded = DrInputs.load(inputs, null);
        PreparedSession s = DeadReckoning.prepare(which.pick(loaded.sessions()), detector);
        if (s.table().size() == 0) {
            throw new Cli.UserException("session " + s.key().label() + ": no steps detected, cannot calibrate K");
        }
        double k = DeadReckoning.calibrateK(s, distance);
        RotationEstimate rotation = null;
        if (direction != null) {
            DrParameters p = knobs.parameters().withK(k);
            SessionResult r = DeadReckoning.reconstruct(s, p);
            rotation = DeadReckoning.estimateRotation(s, r.params(), direction);
        }
        return new KResult(s.key().label(), k, rotation == null ? Double.NaN : rotation.rotationDeg(),
                s.table().size(), s.table().inferredSteps(), s.calibrationSpanS().isPresent(), rotation);
    }
}
