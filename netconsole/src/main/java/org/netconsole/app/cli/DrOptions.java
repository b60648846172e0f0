package org.netconsole.app.cli;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.core.dr.CalibrationChoice;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.Plausibility;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.CalibrationArg;
import org.netconsole.link.cli.types.Choices;
import org.netconsole.link.cli.types.EastNorth;
import org.netconsole.link.cli.types.Numbers;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** The dead-reckoning knobs shared by process and the accuracy benchmark (a picocli mixin). */
public final class DrOptions {
    @Option(
            names = "--k",
            paramLabel = "K",
            converter = Numbers.WeinbergK.class,
            description = "Weinberg K, 0 < K <= 3 (default ${DEFAULT-VALUE}; calibrate with calibrate-k; a warning "
                    + "outside the usual 0.3-0.8)")
    double k = Weinberg.DEFAULT_K;

    @Option(
            names = "--declination",
            paramLabel = "DEG",
            converter = Numbers.Angle.class,
            description = "magnetic declination, east positive, -180..360 (default 0)")
    double declination;

    @Mixin
    InclinationOption inclination = new InclinationOption();

    @Option(
            names = "--rotation",
            paramLabel = "DEG",
            converter = Numbers.Angle.class,
            description = "heading rotation / mounting offset, -180..360 (default 0)")
    double rotation;

    @Option(
            names = "--start",
            paramLabel = "E,N",
            converter = EastNorth.Converter.class,
            description = "start, metres east,north of the deployment origin (default: the session header's)")
    EastNorth start;

    @Option(
            names = "--calibration",
            paramLabel = "auto|none|FILE",
            converter = CalibrationArg.Converter.class,
            description =
                    "compass calibration: from the session's calibration walk (default), none, or a calibrate-compass JSON file")
    CalibrationArg calibration = CalibrationArg.AUTO;

    @Option(
            names = "--calibration-method",
            paramLabel = "circle|percentile|ellipse",
            converter = Choices.MethodConverter.class,
            description =
                    "method for --calibration auto: circle (default: a conic through the calibration walk's stride "
                            + "means, levelled with the walk; percentile when it has too few), percentile (the paper's) or ellipse")
    CompassCalibrator.Method method = CompassCalibrator.Method.CIRCLE;

    @Option(
            names = "--refine",
            negatable = true,
            defaultValue = "true",
            fallbackValue = "true",
            description = "with --calibration auto: refine the calibration over the session's own walking when it "
                    + "goes through all headings (default; --no-refine: the calibration walk alone, as in the paper)")
    boolean refine = true;

    @Option(
            names = "--bridge",
            negatable = true,
            defaultValue = "true",
            fallbackValue = "true",
            description = {
                "magnetic disturbances: walk a short disturbed stretch straight with the heading of the",
                "undisturbed steps around it when both sides agree and the accelerometer shows no turn",
                "(default; --no-bridge: keep the compass headings, still flagged)"
            })
    boolean bridge = TrajectoryParams.DEFAULT_BRIDGE;

    @Option(
            names = "--min-delta",
            paramLabel = "M/S2",
            converter = Numbers.NonNegative.class,
            description = "step detection: threshold floor, 0 or more (default ${DEFAULT-VALUE})")
    double minDelta = DetectorSettings.DEFAULTS.minDelta();

    @Option(
            names = "--relative-threshold",
            paramLabel = "F",
            converter = Numbers.Fraction.class,
            description = "step detection: fraction of the recent half-swing, 0..1 (default ${DEFAULT-VALUE})")
    double relative = DetectorSettings.DEFAULTS.relativeThreshold();

    @Option(
            names = "--min-period",
            paramLabel = "S",
            converter = Numbers.NonNegative.class,
            description =
                    "step detection: least time between extrema of one kind, 0 or more (default ${DEFAULT-VALUE})")
    double minPeriod = DetectorSettings.DEFAULTS.minPeriodS();

    public DetectorSettings detector() {
        return DetectorSettings.builder()
                .minDelta(minDelta)
                .relativeThreshold(relative)
                .minPeriodS(minPeriod)
                .build();
    }

    public CompassCalibrator.Method method() {
        return method;
    }

    public CalibrationChoice calibrationChoice() {
        return switch (calibration.mode()) {
            case AUTO -> CalibrationChoice.auto(method).withRefine(refine);
            case NONE -> CalibrationChoice.NONE;
            case FILE -> CalibrationChoice.of(CalibrationFiles.read(calibration.file()));
        };
    }

    /** The inclination given, degrees; NaN when not given. */
    public double inclinationDeg() {
        return inclination.deg();
    }

    public DrParameters parameters() {
        // fields set by code (the accuracy benchmark, calibrate-k) skip the converters: the same rules here
        refuse("--k", Plausibility.k(k));
        refuse("--declination", Plausibility.angle(declination));
        refuse("--rotation", Plausibility.angle(rotation));
        double e = start == null ? Double.NaN : start.east();
        double n = start == null ? Double.NaN : start.north();
        return new DrParameters(k, declination, rotation, e, n, calibrationChoice(), detector(), bridge);
    }

    /** The knobs' warnings (implausible, not refused), one line each, for stderr. */
    public List<String> warnings() {
        List<String> w = new ArrayList<>();
        Plausibility.k(k).ifPresent(f -> w.add("--k: " + f.message()));
        return w;
    }

    static void refuse(String option, java.util.Optional<Plausibility.Finding> f) {
        if (f.isPresent() && f.get().impossible()) {
            throw new Cli.UserException(option + ": " + f.get().message());
        }
    }
}
