package org.netconsole.app.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.Plausibility;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.TimeSpan;
import org.netconsole.core.heading.CalibrationException;
import org.netconsole.core.heading.CalibrationRefiner;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Weinberg;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.Choices;
import org.netconsole.link.cli.types.InputFile;
import org.netconsole.link.cli.types.Numbers;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code calibrate-compass CAPTURE [--from T --to T]}: Xsf, Ysf, Xoff, Yoff from a calibration walk. */
@Command(
        name = "calibrate-compass",
        mixinStandardHelpOptions = true,
        description = {
            "Prints the static compass calibration (Xsf, Ysf, Xoff, Yoff) from a calibration walk.",
            "The walk is the span between the session's 'E' lines code 1 and 2, or --from/--to (seconds",
            "since the session started).",
            "Prints JSON usable by process --calibration FILE; refuses a span that does not cover all headings."
        })
public final class CalibrateCompassCommand implements Callable<Integer> {
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    @Parameters(arity = "1..*", paramLabel = "CAPTURE", description = "capture file(s) or JSON Lines dumps")
    List<Path> inputs;

    @Option(
            names = "--from",
            paramLabel = "T",
            converter = Numbers.NonNegative.class,
            description = "span start, s since the session started")
    Double from;

    @Option(
            names = "--to",
            paramLabel = "T",
            converter = Numbers.NonNegative.class,
            description = "span end, s since the session started")
    Double to;

    @Option(
            names = "--method",
            paramLabel = "circle|percentile|ellipse",
            converter = Choices.MethodConverter.class,
            description = "circle (default), percentile (the paper's) or ellipse; see process --calibration-method")
    CompassCalibrator.Method method = CompassCalibrator.Method.CIRCLE;

    @Option(
            names = "--refine",
            description = "refine over the session's walking outside the span when it goes "
                    + "through all headings (a track, a loop): the calibration to use for calibrate-k --direction")
    boolean refine;

    @Mixin
    InclinationOption inclination;

    @Option(
            names = {"-o", "--save"},
            paramLabel = "FILE",
            description = "also write the JSON to FILE")
    Path save;

    @Mixin
    SessionOption session;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        InputFile.checkAll(inputs);
        if ((from == null) != (to == null)) {
            throw new Cli.UserException("give both --from and --to, or neither (then the calibration marks are used)");
        }
        if (from != null && !(to > from)) {
            throw new Cli.UserException(
                    "--to: " + Plausibility.num(to) + " is not after --from " + Plausibility.num(from));
        }
        CompassCalibrator.Method m = method;
        DrInputs.Loaded loaded = DrInputs.load(inputs, null);
        PreparedSession s = DeadReckoning.prepare(
                session.pick(loaded.sessions()), DetectorSettings.DEFAULTS, Weinberg.DEFAULT_K, inclination.deg());
        if (from != null) {
            Plausibility.timeInSession(from, Plausibility.sessionEndS(s)).ifPresent(f -> {
                throw new Cli.UserException("--from (session " + s.key().label() + "): " + f.message());
            });
        }
        CompassCalibration c;
        TimeSpan span;
        try {
            if (from != null) {
                span = new TimeSpan(from, to);
            } else {
                span = s.calibrationSpanS()
                        .orElseThrow(
                                () -> new Cli.UserException("session " + s.key().label()
                                        + " has no calibration walk ('E' lines code 1 and 2): give --from and --to"));
            }
            c = s.calibrate(span.fromS(), span.toS(), m);
        } catch (CalibrationException e) {
            throw new Cli.UserException("session " + s.key().label() + ": " + e.getMessage());
        }
        String refinement = null;
        if (refine) {
            CalibrationRefiner.Result r = s.refineOverWalk(c, span.fromS(), span.toS());
            c = r.calibration();
            refinement = r.refined() ? r.reason() : "not refined: " + r.reason();
            spec.commandLine().getErr().println("session " + s.key().label() + ": " + refinement);
        }
        ObjectNode n = CalibrationFiles.toJson(c);
        n.put("session", s.key().label());
        n.put("from_s", span.fromS());
        n.put("to_s", span.toS());
        if (refinement != null) {
            n.put("refinement", refinement);
        }
        String text = JSON.writeValueAsString(n);
        spec.commandLine().getOut().println(text);
        if (save != null) {
            try {
                java.nio.file.Files.writeString(save, text + "\n");
            } catch (IOException e) {
                throw new Cli.UserException(save + ": cannot write (" + e.getMessage() + ")", Cli.EXIT_WRITE_FAILED);
            }
        }
        return 0;
    }
}
