package org.netconsole.app.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.netconsole.app.Cli;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.PreparedSession;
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

    @Mixin
    SessionOption session;

    @Spec
    CommandSpec spec;

    /** What calibrate-k found. */
    public record KResult(String session, double k, int steps, int interpolated) {
    }

    @Override
    public Integer call() {
        KResult r = calibrate(inputs, distance, session, DetectorSettings.DEFAULTS);
        spec.commandLine().getOut().println(String.format(Locale.ROOT, "%.4f", r.k()));
        spec.commandLine().getErr().println(String.format(Locale.ROOT, "session %s: %d steps (%d interpolated) over %.2f m",
                r.session(), r.steps(), r.interpolated(), distance));
        return 0;
    }

    /** The calibrate-k code path, also used by the accuracy benchmark. */
    public static KResult calibrate(List<Path> inputs, double distance, SessionOption which, DetectorSettings detector) {
        if (!(distance > 0) || !Double.isFinite(distance)) {
            throw new Cli.UserException("--distance must be a positive number of metres, not " + distance);
        }
        DrInputs.Loaded loaded = DrInputs.load(inputs, null);
        PreparedSession s = DeadReckoning.prepare(which.pick(loaded.sessions()), detector);
        if (s.table().size() == 0) {
            throw new Cli.UserException("session " + s.key().label() + ": no steps detected, cannot calibrate K");
        }
        return new KResult(s.key().label(), DeadReckoning.calibrateK(s, distance), s.table().size(),
                s.table().inferredSteps());
    }
}
