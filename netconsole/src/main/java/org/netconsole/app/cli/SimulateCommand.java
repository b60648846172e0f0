package org.netconsole.app.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.LinkOptions;
import org.netconsole.link.cli.types.EastNorth;
import org.netconsole.link.cli.types.NavMoteId;
import org.netconsole.link.cli.types.Numbers;
import org.netconsole.link.cli.types.PaceChangeArg;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.cli.types.YawPitchRoll;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.sensor.EarthField;
import org.netconsole.sim.sensor.Mounting;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.Placement;
import org.netconsole.sim.walker.Subject;
import org.netconsole.sim.walker.WalkPlan;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code netconsole simulate}: a simulated field test written as capture.uart, listener.uart and truth.json. */
@Command(
        name = "simulate",
        mixinStandardHelpOptions = true,
        description = {
            "Simulates a NavMote field test with its ground truth.",
            "Writes DIR/capture.uart (RelayMote UART), DIR/listener.uart (Listener UART) and DIR/truth.json",
            "(ground truth, docs/SIMULATOR.md)."
        })
public final class SimulateCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(
            index = "0",
            paramLabel = "SCENARIO",
            converter = SimTypes.ScenarioConverter.class,
            description = "straight, track, building, lowerback, polyline, letter-n, letter-d or circle")
    ScenarioSpec.Scenario scenario;

    @Option(names = "--seed", required = true, description = "random seed (same seed => identical output)")
    long seed;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "output directory")
    Path out;

    @Mixin
    LinkOptions.DialectOption dialect;

    @Option(
            names = "--loss-profile",
            defaultValue = "field",
            converter = SimTypes.LossProfileConverter.class,
            description = "clean, field or harsh (default: ${DEFAULT-VALUE})")
    LossProfile lossProfile;

    @Option(names = "--laps", description = "track: number of 400 m laps (default 3); circle: laps (default 1)")
    Integer laps;

    @Option(
            names = "--length",
            paramLabel = "M",
            converter = Numbers.Positive.class,
            description = "straight: walk length (default 75); lowerback: leg length (default 10); "
                    + "letter-n, letter-d: the letter's height (default 20)")
    Double length;

    @Option(
            names = "--radius",
            paramLabel = "M",
            converter = Numbers.Positive.class,
            description = "circle: the circle's radius (default 4)")
    Double radius;

    @Option(
            names = "--circle-radius",
            paramLabel = "M",
            converter = Numbers.Positive.class,
            description = "radius of the calibration circle, 0.5..20 (default: drawn per seed, 1.0..3.0)")
    Double circleRadius;

    @Option(
            names = "--circle-speed",
            paramLabel = "M/S",
            converter = Numbers.Positive.class,
            description = "walking speed on the calibration circle, 0.4..2.0 (default: drawn per seed, 0.8..1.4, "
                    + "at most the walk's)")
    Double circleSpeed;

    @Option(
            names = "--points",
            paramLabel = "E,N;E,N;...",
            split = ";",
            converter = EastNorth.Converter.class,
            description = "polyline: waypoints in metres east,north of the test-area origin")
    List<EastNorth> points;

    @Option(
            names = "--subject",
            defaultValue = "B",
            converter = SimTypes.SubjectConverter.class,
            description = "paper Table II subject A, B or C (default: ${DEFAULT-VALUE})")
    Subject subject;

    @Option(
            names = "--k",
            converter = Numbers.Positive.class,
            description = "Weinberg K of the subject, 0.2..1.5 (default: Table II value)")
    Double k;

    @Option(
            names = "--cadence",
            paramLabel = "HZ",
            converter = Numbers.Positive.class,
            description = "steps per second at normal pace, 0.8..3")
    Double cadence;

    @Option(
            names = "--step-length",
            paramLabel = "M",
            converter = Numbers.Positive.class,
            description = "step length at normal pace, 0.2..1.3 m")
    Double stepLength;

    @Option(
            names = "--pace",
            defaultValue = "1.0",
            converter = Numbers.Positive.class,
            description = "speed factor, 1 = normal (default: ${DEFAULT-VALUE})")
    double pace;

    @Option(
            names = "--pace-change",
            paramLabel = "S:PACE",
            converter = PaceChangeArg.Converter.class,
            description = "from S metres along the scenario path (after the calibration walk) walk at PACE; repeatable")
    List<PaceChangeArg> paceChanges = new ArrayList<>();

    @Option(
            names = "--placement",
            converter = SimTypes.PlacementConverter.class,
            description = "waist or lower-back (lowerback scenario: lower-back)")
    Placement placement;

    @Option(
            names = "--surface-gain",
            defaultValue = "1.0",
            converter = Numbers.Positive.class,
            description = "vertical amplitude factor of the surface (paper: track ~1.05) (default: ${DEFAULT-VALUE})")
    double surfaceGain;

    @Option(names = "--no-calibration-walk", description = "do not walk the calibration circle at the start")
    boolean noCalibration;

    @Option(names = "--raw", description = "raw mode: the NavMote records every sample as an 'R' line")
    boolean raw;

    @Option(
            names = "--navmote",
            defaultValue = "0x8001",
            converter = NavMoteId.Converter.class,
            description = "NavMote address 0x8000..0x80FF (default: ${DEFAULT-VALUE})")
    NavMoteId navmote;

    @Option(names = "--session", defaultValue = "1", description = "session number 0..255 (default: ${DEFAULT-VALUE})")
    int session;

    @Option(
            names = "--declination",
            paramLabel = "DEG",
            converter = Numbers.Angle.class,
            description = "magnetic declination, east positive, -180..180 (default -3.5)")
    Double declination;

    @Option(
            names = "--inclination",
            paramLabel = "DEG",
            description = "magnetic inclination (dip), down positive, " + "-90..90 (default 65)")
    Double inclination;

    @Option(
            names = "--total-field",
            paramLabel = "UT",
            converter = Numbers.Positive.class,
            description = "Earth field intensity in uT, below 100 (default 50)")
    Double totalField;

    @Option(names = "--no-body-iron", description = "no hard/soft iron distortion (an ideal compass mounting)")
    boolean noIron;

    @Option(
            names = "--mounting",
            paramLabel = "YAW,PITCH,ROLL",
            converter = YawPitchRoll.Converter.class,
            description = "mounting offsets in degrees (default: typical for the placement, drawn from the seed)")
    YawPitchRoll mounting;

    @Option(
            names = "--disturbances",
            paramLabel = "none|site|strong",
            defaultValue = "site",
            converter = SimTypes.DisturbancesConverter.class,
            description = {
                "magnetic environment: the site's own mild steel (default), none at all, or strong steel",
                "along the walk (columns, radiators, a steel-framed wall: 15-85 uT where the walk passes)"
            })
    MagneticDisturbances disturbances;

    @Override
    public Integer call() throws IOException {
        ScenarioSpec s = buildSpec();
        SimulationResult r = FieldTest.run(s, seed, lossProfile, dialect.dialect(), disturbances);
        try {
            r.writeTo(out);
        } catch (IOException e) {
            throw new Cli.UserException("cannot write " + out + ": " + e.getMessage(), Cli.EXIT_WRITE_FAILED);
        }
        GroundTruth t = r.truth();
        String circle = t.calibration().present()
                ? String.format(
                        java.util.Locale.ROOT,
                        " (calibration circle r %.2f m at %.2f m/s)",
                        t.calibration().radiusM(),
                        t.calibration().speedMs())
                : "";
        spec.commandLine()
                .getOut()
                .printf(
                        "%s: %s, %.1f m, %.0f s%s; %s, %d reached the relay (%.1f%% lost);" + " wrote %s%n",
                        t.scenario(),
                        Plural.of(t.stepCount(), "step"),
                        t.totalDistanceM(),
                        t.durationS(),
                        circle,
                        Plural.of(t.summary().lines(), "line"),
                        t.summary().linesReached(),
                        100 * t.summary().lossShare(),
                        out);
        return 0;
    }

    ScenarioSpec buildSpec() {
        ScenarioSpec base = switch (scenario) {
            case STRAIGHT -> option("--length", () -> ScenarioSpec.straight(length != null ? length : 75));
            case TRACK -> option("--laps", () -> ScenarioSpec.track(laps != null ? laps : 3));
            case BUILDING -> ScenarioSpec.building();
            case LOWER_BACK ->
                option("--length", () -> ScenarioSpec.lowerBack().withLength(length != null ? length : 10));
            case POLYLINE -> {
                if (points == null) {
                    throw new Cli.UserException("polyline needs --points E,N;E,N;...");
                }
                yield option(
                        "--points",
                        () -> ScenarioSpec.polyline(points.stream()
                                .map(p -> new Vec2(p.east(), p.north()))
                                .toList()));
            }
            case LETTER_N -> option("--length", () -> ScenarioSpec.letterN(length != null ? length : 20));
            case LETTER_D -> option("--length", () -> ScenarioSpec.letterD(length != null ? length : 20));
            case CIRCLE ->
                option(
                        "--radius/--laps",
                        () -> ScenarioSpec.circle(radius != null ? radius : 4, laps != null ? laps : 1));
        };
        Subject subj = subject.withPlacement(base.subject().placement());
        if (placement != null) {
            subj = subj.withPlacement(placement);
        }
        Subject sk = subj;
        subj = k == null ? subj : option("--k", () -> sk.withK(k));
        Subject sc = subj;
        subj = cadence == null ? subj : option("--cadence", () -> sc.withCadence(cadence));
        Subject sl = subj;
        subj = stepLength == null ? subj : option("--step-length", () -> sl.withStepLength(stepLength));
        List<WalkPlan.PaceChange> changes = option(
                "--pace-change",
                () -> paceChanges.stream()
                        .map(c -> new WalkPlan.PaceChange(c.atM(), c.pace()))
                        .toList());
        Subject walker = subj;
        ScenarioSpec s = option(
                "--pace",
                () -> base.withPaceChanges(changes).withSubject(walker).withPace(pace));
        ScenarioSpec s1 = s;
        s = option("--surface-gain", () -> s1.withSurfaceGain(surfaceGain)).withRawMode(raw);
        ScenarioSpec s2 = s;
        s = option("--session", () -> s2.withNavMote(navmote.address(), session));
        if (noCalibration) {
            s = s.withCalibrationWalk(false);
        }
        if (circleRadius != null || circleSpeed != null) {
            ScenarioSpec s4 = s;
            s = option(
                    "--circle-radius/--circle-speed",
                    () -> s4.withCircle(new ScenarioSpec.Circle(
                            circleRadius != null ? circleRadius : Double.NaN,
                            circleSpeed != null ? circleSpeed : Double.NaN)));
        }
        if (declination != null || inclination != null || totalField != null) {
            var f = s.field();
            ScenarioSpec s3 = s;
            s = option(
                    "--declination/--inclination/--total-field",
                    () -> s3.withField(new EarthField(
                            declination != null ? declination : f.declinationDeg(),
                            inclination != null ? inclination : f.inclinationDeg(),
                            totalField != null ? totalField : f.totalUt())));
        }
        if (noIron) {
            s = s.withIron(org.netconsole.sim.sensor.BodyIron.none());
        }
        if (mounting != null) {
            s = s.withMounting(new Mounting(mounting.yawDeg(), mounting.pitchDeg(), mounting.rollDeg()));
        }
        return s;
    }

    /** The simulator's own range checks, as one line naming the option. */
    private static <T> T option(String name, java.util.function.Supplier<T> apply) {
        try {
            return apply.get();
        } catch (IllegalArgumentException e) {
            throw new Cli.UserException(name + ": " + e.getMessage());
        }
    }
}
