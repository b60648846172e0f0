package org.netconsole.app.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.netconsole.app.Cli;
import org.netconsole.core.wire.Dialect;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.Placement;
import org.netconsole.sim.walker.Subject;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code netconsole simulate}: a simulated field test written as capture.uart, listener.uart and truth.json. */
@Command(name = "simulate", mixinStandardHelpOptions = true,
        description = {"Simulate a NavMote field test: writes DIR/capture.uart (RelayMote UART),",
                "DIR/listener.uart (Listener UART) and DIR/truth.json (ground truth, docs/SIMULATOR.md)."})
public final class SimulateCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SCENARIO",
            description = "straight, track, building, lowerback, polyline, letter-n, letter-d or circle")
    String scenario;

    @Option(names = "--seed", required = true, description = "random seed (same seed => identical output)")
    long seed;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "output directory")
    Path out;

    @Option(names = "--dialect", defaultValue = "tinyos1", description = "tinyos1 or tinyos2 (default: ${DEFAULT-VALUE})")
    String dialect;

    @Option(names = "--loss-profile", defaultValue = "field",
            description = "clean, field or harsh (default: ${DEFAULT-VALUE})")
    String lossProfile;

    @Option(names = "--laps", description = "track: number of 400 m laps (default 3); circle: laps (default 1)")
    Integer laps;

    @Option(names = "--length", paramLabel = "M",
            description = "straight: walk length (default 75); lowerback: leg length (default 10); "
                    + "letter-n, letter-d: the letter's height (default 20)")
    Double length;

    @Option(names = "--radius", paramLabel = "M", description = "circle: the circle's radius (default 4)")
    Double radius;

    @Option(names = "--circle-radius", paramLabel = "M",
            description = "radius of the calibration circle (default: drawn per seed, 1.0..3.0)")
    Double circleRadius;

    @Option(names = "--circle-speed", paramLabel = "M/S",
            description = "walking speed on the calibration circle (default: drawn per seed, 0.8..1.4, at most the walk's)")
    Double circleSpeed;

    @Option(names = "--points", paramLabel = "E,N;E,N;...",
            description = "polyline: waypoints in metres east,north of the test-area origin")
    String points;

    @Option(names = "--subject", defaultValue = "B", description = "paper Table II subject A, B or C (default: ${DEFAULT-VALUE})")
    String subject;

    @Option(names = "--k", description = "Weinberg K of the subject (default: Table II value)")
    Double k;

    @Option(names = "--cadence", paramLabel = "HZ", description = "steps per second at normal pace")
    Double cadence;

    @Option(names = "--step-length", paramLabel = "M", description = "step length at normal pace")
    Double stepLength;

    @Option(names = "--pace", defaultValue = "1.0", description = "speed factor, 1 = normal (default: ${DEFAULT-VALUE})")
    double pace;

    @Option(names = "--pace-change", paramLabel = "S:PACE",
            description = "from S metres along the scenario path (after the calibration walk) walk at PACE; repeatable")
    List<String> paceChanges = new ArrayList<>();

    @Option(names = "--placement", description = "waist or lower-back (lowerback scenario: lower-back)")
    String placement;

    @Option(names = "--surface-gain", defaultValue = "1.0",
            description = "vertical amplitude factor of the surface (paper: track ~1.05) (default: ${DEFAULT-VALUE})")
    double surfaceGain;

    @Option(names = "--no-calibration-walk", description = "do not walk the calibration circle at the start")
    boolean noCalibration;

    @Option(names = "--raw", description = "raw mode: the NavMote records every sample as an 'R' line")
    boolean raw;

    @Option(names = "--navmote", defaultValue = "0x8001", description = "NavMote address (default: ${DEFAULT-VALUE})")
    String navmote;

    @Option(names = "--session", defaultValue = "1", description = "session number 0..255 (default: ${DEFAULT-VALUE})")
    int session;

    @Option(names = "--declination", paramLabel = "DEG", description = "magnetic declination, east positive (default -3.5)")
    Double declination;

    @Option(names = "--inclination", paramLabel = "DEG", description = "magnetic inclination (dip), down positive (default 65)")
    Double inclination;

    @Option(names = "--total-field", paramLabel = "UT", description = "Earth field intensity in uT (default 50)")
    Double totalField;

    @Option(names = "--no-body-iron", description = "no hard/soft iron distortion (an ideal compass mounting)")
    boolean noIron;

    @Option(names = "--no-anomalies", description = "no magnetic anomalies of the site (the building's steel doors, radiators)")
    boolean noAnomalies;

    @Option(names = "--mounting", paramLabel = "YAW,PITCH,ROLL",
            description = "mounting offsets in degrees (default: typical for the placement, drawn from the seed)")
    String mounting;

    @Override
    public Integer call() throws IOException {
        ScenarioSpec s = buildSpec();
        LossProfile profile;
        Dialect d;
        try {
            profile = LossProfile.byName(lossProfile);
            d = Dialect.fromId(dialect);
        } catch (IllegalArgumentException e) {
            throw new Cli.UserException(e.getMessage());
        }
        SimulationResult r = FieldTest.run(s, seed, profile, d);
        try {
            r.writeTo(out);
        } catch (IOException e) {
            throw new Cli.UserException("cannot write " + out + ": " + e.getMessage());
        }
        GroundTruth t = r.truth();
        String circle = t.calibration().present() ? String.format(java.util.Locale.ROOT,
                " (calibration circle r %.2f m at %.2f m/s)", t.calibration().radiusM(), t.calibration().speedMs()) : "";
        spec.commandLine().getOut().printf("%s: %d steps, %.1f m, %.0f s%s; %d lines, %d reached the relay (%.1f%% lost);"
                        + " wrote %s%n", t.scenario(), t.stepCount(), t.totalDistanceM(), t.durationS(), circle,
                t.summary().lines(), t.summary().linesReached(), 100 * t.summary().lossShare(), out);
        return 0;
    }

    ScenarioSpec buildSpec() {
        try {
            ScenarioSpec s = switch (ScenarioSpec.Scenario.fromId(scenario)) {
                case STRAIGHT -> ScenarioSpec.straight(length != null ? length : 75);
                case TRACK -> ScenarioSpec.track(laps != null ? laps : 3);
                case BUILDING -> ScenarioSpec.building();
                case LOWER_BACK -> ScenarioSpec.lowerBack().withLength(length != null ? length : 10);
                case POLYLINE -> {
                    if (points == null) {
                        throw new Cli.UserException("polyline needs --points E,N;E,N;...");
                    }
                    yield ScenarioSpec.polyline(parsePoints(points));
                }
                case LETTER_N -> ScenarioSpec.letterN(length != null ? length : 20);
                case LETTER_D -> ScenarioSpec.letterD(length != null ? length : 20);
                case CIRCLE -> ScenarioSpec.circle(radius != null ? radius : 4, laps != null ? laps : 1);
            };
            Subject subj = Subject.tableII(subject).withPlacement(s.subject().placement());
            if (placement != null) {
                subj = subj.withPlacement(Placement.fromId(placement));
            }
            if (k != null) {
                subj = subj.withK(k);
            }
            if (cadence != null) {
                subj = subj.withCadence(cadence);
            }
            if (stepLength != null) {
                subj = subj.withStepLength(stepLength);
            }
            List<org.netconsole.sim.walker.WalkPlan.PaceChange> changes = new ArrayList<>();
            for (String c : paceChanges) {
                String[] sp = c.split(":");
                if (sp.length != 2) {
                    throw new Cli.UserException("bad --pace-change '" + c + "' (expected S:PACE, e.g. 40:1.3)");
                }
                changes.add(new org.netconsole.sim.walker.WalkPlan.PaceChange(Double.parseDouble(sp[0]),
                        Double.parseDouble(sp[1])));
            }
            s = s.withPaceChanges(changes);
            s = s.withSubject(subj).withPace(pace).withSurfaceGain(surfaceGain).withRawMode(raw)
                    .withNavMote(Integer.decode(navmote), session);
            if (noCalibration) {
                s = s.withCalibrationWalk(false);
            }
            if (circleRadius != null || circleSpeed != null) {
                s = s.withCircle(new ScenarioSpec.Circle(circleRadius != null ? circleRadius : Double.NaN,
                        circleSpeed != null ? circleSpeed : Double.NaN));
            }
            if (declination != null || inclination != null || totalField != null) {
                var f = s.field();
                s = s.withField(new org.netconsole.sim.sensor.EarthField(
                        declination != null ? declination : f.declinationDeg(),
                        inclination != null ? inclination : f.inclinationDeg(),
                        totalField != null ? totalField : f.totalUt()));
            }
            if (noAnomalies) {
                s = s.withAnomalies(false);
            }
            if (noIron) {
                s = s.withIron(org.netconsole.sim.sensor.BodyIron.none());
            }
            if (mounting != null) {
                String[] m = mounting.split(",");
                if (m.length != 3) {
                    throw new Cli.UserException("bad --mounting '" + mounting + "' (expected YAW,PITCH,ROLL in degrees)");
                }
                s = s.withMounting(new org.netconsole.sim.sensor.Mounting(Double.parseDouble(m[0].trim()),
                        Double.parseDouble(m[1].trim()), Double.parseDouble(m[2].trim())));
            }
            return s;
        } catch (NumberFormatException e) {
            throw new Cli.UserException("bad number: " + e.getMessage());
        } catch (IllegalArgumentException e) {
            throw new Cli.UserException(e.getMessage());
        }
    }

    static List<Vec2> parsePoints(String text) {
        List<Vec2> pts = new ArrayList<>();
        for (String p : text.split(";")) {
            EastNorth en = EastNorth.parse("--points", p);
            pts.add(new Vec2(en.east(), en.north()));
        }
        return pts;
    }
}
