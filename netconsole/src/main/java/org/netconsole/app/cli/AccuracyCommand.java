package org.netconsole.app.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.netconsole.app.accuracy.AccuracyMetrics;
import org.netconsole.app.accuracy.CircleMetrics;
import org.netconsole.app.accuracy.HeadingDecomposition;
import org.netconsole.app.accuracy.StepClasses;
import org.netconsole.core.dr.CalibrationChoice;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.DrParameters;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.SessionResult;
import org.netconsole.core.heading.CalibrationException;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Weinberg;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.cli.Cli;
import org.netconsole.link.cli.types.CalibrationArg;
import org.netconsole.link.cli.types.Choices;
import org.netconsole.link.cli.types.EastNorth;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.MagneticDisturbances;
import org.netconsole.sim.ScenarioSpec;
import org.netconsole.sim.SimulationResult;
import org.netconsole.sim.output.GroundTruth;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code accuracy}: the paper's figures over simulated field tests and seeds. Per seed, K and the
 * heading rotation (mounting offset) come from a simulated 75 m straight walk of the same subject
 * and NavMote through calibrate-k's code path (the capture written to a file and read back, as an
 * operator would); then the scenario's capture
 * goes through process's code path with that K, the declination (known, as from NGDC) and the
 * automatic compass calibration from the session's own calibration walk (the K walk's when the
 * session's was lost).
 */
@Command(
        name = "accuracy",
        mixinStandardHelpOptions = true,
        description = {
            "Measures dead-reckoning accuracy against simulated ground truth.",
            "Distance, heading, end-point and path RMS errors for 3 track laps (field and harsh loss; harsh",
            "with K from a harsh 75 m walk too), step counts for lower-back walks."
        })
public final class AccuracyCommand implements Callable<Integer> {
    @Option(names = "--seeds", paramLabel = "N", description = "seeds per scenario (default ${DEFAULT-VALUE})")
    int seeds = 5;

    @Option(names = "--first-seed", paramLabel = "S", description = "first seed (default ${DEFAULT-VALUE})")
    long firstSeed = 1;

    @Option(names = "--lowerback-trials", paramLabel = "N", description = "lower-back walks (default ${DEFAULT-VALUE})")
    int lowerBackTrials = 20;

    @Option(
            names = "--calibration-method",
            paramLabel = "circle|percentile|ellipse",
            converter = Choices.MethodConverter.class,
            description = "circle (default), percentile (the paper's) or ellipse; see process --calibration-method")
    CompassCalibrator.Method method = CompassCalibrator.Method.CIRCLE;

    @Option(names = "--markdown", paramLabel = "FILE", description = "also write the tables as Markdown")
    Path markdown;

    @Option(names = "--work", paramLabel = "DIR", description = "where the simulated captures go (default: a temp dir)")
    Path work;

    @Option(
            names = "--tracks",
            negatable = true,
            defaultValue = "true",
            fallbackValue = "true",
            description = "the 3-lap track trials (default; --no-tracks: only --walks and the lower-back walks)")
    boolean tracks = true;

    @Option(
            names = "--circles",
            description = "also the calibration circle at r 1.0, 1.5, 2, 3 m and 0.8, 1.1, 1.4 m/s "
                    + "against the ring of a stadium lap after it (--seeds sessions each, clean)")
    boolean circles;

    @Option(
            names = "--heading-floor",
            description = "with --walks: where each walk's heading error comes from (the circle's calibration, "
                    + "the reference, the true calibration of a NavMote without iron), true rotation")
    boolean headingFloor;

    @Option(
            names = "--walks",
            split = ",",
            paramLabel = "WALK",
            description = "also walks that do not go round the compass, field loss, with the operator procedure and "
                    + "with the reference calibration: building, building-clean (no steel), letter-n, letter-d, circle "
                    + "(comma separated)")
    List<String> walks = new ArrayList<>();

    @Option(
            names = "--both-ways",
            description = "with --walks: the calibration circle walked once each way (its turns clockwise, then as "
                    + "many counter-clockwise), the README's recommended procedure; default: one way")
    boolean bothWays;

    /** Given to every session as process --inclination (the simulator's field dips 65 deg). */
    @Mixin
    InclinationOption inclination = new InclinationOption();

    @Option(
            names = "--day",
            description =
                    "also a 24-hour session: 295 laps of the track (118 km) with field loss, "
                            + "seed --first-seed, the operator procedure as for the 3 laps (several minutes and a few GB of heap)")
    boolean day;

    /** Laps of the 400 m track in the 24-hour session: 118 km at the simulator's walking speeds. */
    static final int DAY_LAPS = 295;

    @Spec
    CommandSpec spec;

    /** One trial's outcome. */
    public record Trial(String scenario, long seed, double k, double rotationDeg, AccuracyMetrics m) {}

    @Override
    public Integer call() throws IOException {
        if (seeds < 1) {
            throw new Cli.UserException("--seeds: " + seeds + " is not a number of seeds (1 or more)");
        }
        if (lowerBackTrials < 0) {
            throw new Cli.UserException("--lowerback-trials: " + lowerBackTrials + " is negative");
        }
        Path dir = work != null ? Files.createDirectories(work) : Files.createTempDirectory("netconsole-accuracy");
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<Trial> trials = new ArrayList<>();
        // the K walk is recorded with field loss (an operator repeats a badly damaged one), except in the last
        // scenario (issue 12 section 2): K from a harsh 75 m walk, 5 % loss and a 40-line EEPROM gap
        String[][] scenarios = tracks
                ? new String[][] {
                    {"track3-field", "field", "field"},
                    {"track3-harsh", "harsh", "field"},
                    {"track3-harsh-kharsh", "harsh", "harsh"}
                }
                : new String[0][];
        List<ScenarioSpec> walkSpecs = new ArrayList<>();
        for (String w : walks) {
            walkSpecs.add(walkSpec(w, bothWays));
        }
        for (String[] sc : scenarios) {
            LossProfile profile = LossProfile.byName(sc[1]);
            for (long seed = firstSeed; seed < firstSeed + seeds; seed++) {
                Trial t = trackTrial(sc[0], ScenarioSpec.track(3), profile, LossProfile.byName(sc[2]), seed, dir);
                trials.add(t);
                err.println(line(t));
                err.flush();
            }
        }
        if (day) {
            Trial t = trial(
                    "day24h-field",
                    ScenarioSpec.track(DAY_LAPS),
                    MagneticDisturbances.SITE,
                    LossProfile.FIELD,
                    LossProfile.FIELD,
                    firstSeed,
                    dir,
                    null,
                    true);
            trials.add(t);
            err.println(line(t));
            err.flush();
        }
        List<Trial[]> walkTrials = new ArrayList<>();
        for (int i = 0; i < walkSpecs.size(); i++) {
            ScenarioSpec w = walkSpecs.get(i);
            for (long seed = firstSeed; seed < firstSeed + seeds; seed++) {
                String name = walks.get(i).toLowerCase(Locale.ROOT);
                MagneticDisturbances m = walkMagnetics(name);
                Trial t = trial(name, w, m, LossProfile.FIELD, LossProfile.FIELD, seed, dir, null);
                Trial ref = trial(
                        name + "-ref",
                        w,
                        m,
                        LossProfile.FIELD,
                        LossProfile.FIELD,
                        seed,
                        dir,
                        referenceCalibration(w, seed, dir));
                walkTrials.add(new Trial[] {t, ref});
                err.println(
                        line(t) + String.format(Locale.ROOT, " chord heading %.2f deg", t.m().chordHeadingMedianDeg()));
                err.println(line(ref)
                        + String.format(
                                Locale.ROOT, " chord heading %.2f deg", ref.m().chordHeadingMedianDeg()));
                err.flush();
            }
        }
        List<int[]> lowerBack = new ArrayList<>();
        for (long seed = firstSeed; seed < firstSeed + lowerBackTrials; seed++) {
            SimulationResult r = FieldTest.run(ScenarioSpec.lowerBack(), seed, LossProfile.FIELD, Dialect.TINYOS1);
            Path cap = write(dir, "lowerback-" + seed, r);
            PreparedSession s = DeadReckoning.prepare(
                    DrInputs.load(List.of(cap), null).sessions().get(0), DetectorSettings.DEFAULTS);
            lowerBack.add(
                    new int[] {(int) seed, r.truth().stepCount(), s.table().size()});
        }
        String md = (trials.isEmpty() ? "" : markdown(trials, lowerBack))
                + WalkTables.markdown(walkTrials)
                + (circles ? WalkTables.circles(circleTable(dir, err)) : "")
                + (headingFloor ? headingFloorTable(walkSpecs, dir) : "");
        out.print(md);
        out.flush();
        if (markdown != null) {
            try {
                Files.writeString(markdown, md);
            } catch (IOException e) {
                throw new Cli.UserException(
                        markdown + ": cannot write (" + e.getMessage() + ")", Cli.EXIT_WRITE_FAILED);
            }
        }
        return 0;
    }

    /** Radii and speeds of {@code --circles}. */
    static final double[] CIRCLE_RADII = {1.0, 1.5, 2.0, 3.0};

    static final double[] CIRCLE_SPEEDS = {0.8, 1.1, 1.4};

    /** Per radius and speed the mean of {@link CircleMetrics} over the seeds: {r, v, the ten figures}. */
    List<double[]> circleTable(Path dir, PrintWriter err) throws IOException {
        List<double[]> rows = new ArrayList<>();
        for (double r : CIRCLE_RADII) {
            for (double v : CIRCLE_SPEEDS) {
                double[] mean = new double[12];
                mean[0] = r;
                mean[1] = v;
                for (long seed = firstSeed; seed < firstSeed + seeds; seed++) {
                    SimulationResult run = FieldTest.run(
                            ScenarioSpec.track(1).withCircle(new ScenarioSpec.Circle(r, v)),
                            seed,
                            LossProfile.CLEAN,
                            Dialect.TINYOS1);
                    Path cap = write(dir, "circle-" + r + "-" + v + "-" + seed, run);
                    PreparedSession s = DeadReckoning.prepare(
                            DrInputs.load(List.of(cap), null).sessions().get(0), DetectorSettings.DEFAULTS);
                    GroundTruth t = run.truth();
                    CircleMetrics m = CircleMetrics.of(
                            s,
                            time -> AccuracyMetrics.truePosition(t, time),
                            t.magnetic().declinationDeg(),
                            t.mounting().headingCorrectionDeg());
                    double[] f = {
                        m.ratioBefore(),
                        m.ratioAfter(),
                        m.ratioTrue(),
                        m.centreBeforePct(),
                        m.centreAfterPct(),
                        m.headingPercentile(),
                        m.headingCircle(),
                        m.headingTrue(),
                        m.cyclePercentile(),
                        m.cycleCircle()
                    };
                    for (int i = 0; i < f.length; i++) {
                        mean[2 + i] += f[i] / seeds;
                    }
                }
                err.printf(
                        Locale.ROOT,
                        "circle r %.1f v %.1f: ratio %.3f -> %.3f (lap %.3f)%n",
                        r,
                        v,
                        mean[2],
                        mean[3],
                        mean[4]);
                err.flush();
                rows.add(mean);
            }
        }
        return rows;
    }

    /** The --walks walk {@code name}, its calibration circle walked once each way when {@code bothWays}. */
    static ScenarioSpec walkSpec(String name, boolean bothWays) {
        ScenarioSpec ws = walkSpec(name);
        return bothWays
                ? ws.withCircle(new ScenarioSpec.Circle(
                        ws.circle().radiusM(), ws.circle().speedMs(), true))
                : ws;
    }

    static ScenarioSpec walkSpec(String name) {
        return switch (name.toLowerCase(Locale.ROOT)) {
            case "building" -> ScenarioSpec.building();
            case "building-clean" -> ScenarioSpec.building(); // without its steel: walkMagnetics
            case "letter-n" -> ScenarioSpec.letterN(20);
            case "letter-d" -> ScenarioSpec.letterD(20);
            case "circle" -> ScenarioSpec.circle(4, 1);
            default ->
                throw new Cli.UserException("--walks: unknown walk '" + name
                        + "' (building, building-clean, letter-n, letter-d or circle)");
        };
    }

    /** The --heading-floor tables: per walk the variants' decompositions over the seeds, then the step classes. */
    private String headingFloorTable(List<ScenarioSpec> walkSpecs, Path dir) throws IOException {
        List<HeadingDecomposition[][]> perWalk = new ArrayList<>();
        StringBuilder classes = new StringBuilder();
        for (int j = 0; j < walks.size(); j++) {
            String w = walks.get(j);
            HeadingDecomposition[][] seedsOf = new HeadingDecomposition[seeds][];
            List<StepClasses.StepError> steps = new ArrayList<>();
            for (int i = 0; i < seeds; i++) {
                seedsOf[i] =
                        HeadingFloor.trial(w.toLowerCase(Locale.ROOT), walkSpecs.get(j), firstSeed + i, dir, steps);
            }
            perWalk.add(seedsOf);
            classes.append(StepClasses.markdown(w, steps));
        }
        return HeadingFloor.markdown(walks, perWalk) + classes;
    }

    /** The magnetic environment of a --walks walk: building-clean has not even the site's steel. */
    static MagneticDisturbances walkMagnetics(String name) {
        return name.equalsIgnoreCase("building-clean") ? MagneticDisturbances.NONE : MagneticDisturbances.SITE;
    }

    /**
     * The reference calibration for the subject and NavMote of {@code spec} and {@code seed} (the same iron,
     * mounting and gait: the simulator draws them per seed): a lap of the stadium's, refined over the lap, which
     * fills every heading, clean.
     */
    static CompassCalibration referenceCalibration(ScenarioSpec spec, long seed, Path dir) throws IOException {
        SimulationResult lap = FieldTest.run(
                ScenarioSpec.track(1).withSubject(spec.subject()), seed, LossProfile.CLEAN, Dialect.TINYOS1);
        Path cap = write(dir, "reference-" + seed, lap);
        PreparedSession s = DeadReckoning.prepare(
                DrInputs.load(List.of(cap), null).sessions().get(0), DetectorSettings.DEFAULTS);
        return s.autoCalibration(CompassCalibrator.Method.CIRCLE, true).calibration();
    }

    Trial trackTrial(String name, ScenarioSpec spec, LossProfile profile, LossProfile kProfile, long seed, Path dir)
            throws IOException {
        return trial(name, spec, MagneticDisturbances.SITE, profile, kProfile, seed, dir, null, false);
    }

    /**
     * The operator procedure on {@code spec}: its compass calibration as process finds it (or {@code fixed}, given
     * to calibrate-k and process as a file, when not null), K and the rotation from a 75 m walk recorded with
     * {@code kProfile}, then process.
     */
    Trial trial(
            String name,
            ScenarioSpec spec,
            MagneticDisturbances magnetics,
            LossProfile profile,
            LossProfile kProfile,
            long seed,
            Path dir,
            CompassCalibration fixed)
            throws IOException {
        return trial(name, spec, magnetics, profile, kProfile, seed, dir, fixed, false);
    }

    /**
     * {@code receivedSpan}: measure the walk up to the last line that reached the relay (a 24-hour session
     * fills the NetMotes' EEPROMs; what was never received cannot be reconstructed).
     */
    Trial trial(
            String name,
            ScenarioSpec spec,
            MagneticDisturbances magnetics,
            LossProfile profile,
            LossProfile kProfile,
            long seed,
            Path dir,
            CompassCalibration fixed,
            boolean receivedSpan)
            throws IOException {
        // the scenario's capture, and the compass calibration process finds in it (the calibration walk,
        // refined over the laps), saved as calibrate-compass would
        SimulationResult run = FieldTest.run(spec, seed, profile, Dialect.TINYOS1, magnetics);
        Path cap = write(dir, name + "-" + seed, run);
        DrOptions first = new DrOptions();
        first.method = method;
        first.inclination = inclination;
        PreparedSession s = DeadReckoning.prepare(
                DrInputs.load(List.of(cap), null).sessions().get(0),
                first.detector(),
                Weinberg.DEFAULT_K,
                first.inclinationDeg());
        SessionResult auto = DeadReckoning.reconstruct(s, first.parameters());
        // K and rotation: a 75 m straight walk of the same subject with the same sensor and mounting (the
        // simulator draws gait shape, body iron and mounting from the seed, each from its own stream, so
        // the same seed is the same person and NavMote on another walk), recorded with field loss: a
        // calibration walk the operator would repeat if it came back badly damaged. The rotation is read
        // with the track's calibration (same NavMote, same iron): a straight walk cannot refine its own,
        // and its circle's residual at the walk's heading would go into the rotation.
        SimulationResult cal =
                FieldTest.run(ScenarioSpec.straight(75).withSubject(spec.subject()), seed, kProfile, Dialect.TINYOS1);
        Path calCap = write(dir, name + "-k-" + seed, cal);
        DrOptions knobs = new DrOptions();
        knobs.declination = cal.truth().magnetic().declinationDeg();
        knobs.method = method;
        knobs.inclination = inclination;
        CompassCalibration compass = fixed != null ? fixed : auto.calibration();
        Path file = null;
        if (compass != CompassCalibration.NONE) {
            file = dir.resolve(name + "-" + seed + "-compass.json");
            Files.writeString(file, CalibrationFiles.toJson(compass).toString());
            knobs.calibration = new CalibrationArg(CalibrationArg.Mode.FILE, file);
        }
        CalibrateKCommand.KResult k = CalibrateKCommand.calibrate(
                List.of(calCap),
                75.0,
                new SessionOption(),
                DetectorSettings.DEFAULTS,
                straightDirection(cal.truth()),
                knobs);
        // the scenario through process, with that K and rotation
        DrOptions o = new DrOptions();
        o.k = k.k();
        o.declination = run.truth().magnetic().declinationDeg();
        o.rotation = k.rotationDeg();
        o.method = method;
        o.inclination = inclination;
        // the walk starts at a mark the operator knows (a lost header line would put it at the origin)
        o.start = new EastNorth(run.truth().startEast(), run.truth().startNorth());
        if (fixed != null && file != null) {
            o.calibration = new CalibrationArg(CalibrationArg.Mode.FILE, file);
        }
        DrParameters p = o.parameters();
        // as process --k does: the circle's centripetal correction with the calibrated K's speed
        s = DeadReckoning.prepare(
                DrInputs.load(List.of(cap), null).sessions().get(0), p.detector(), p.k(), o.inclinationDeg());
        SessionResult r = DeadReckoning.reconstruct(s, p);
        if (r.calibration() == CompassCalibration.NONE) {
            // neither the session's calibration walk nor its laps could calibrate: use the K walk's
            // (same subject and NavMote), as an operator would with calibrate-compass and --calibration FILE
            PreparedSession ks = DeadReckoning.prepare(
                    DrInputs.load(List.of(calCap), null).sessions().get(0), p.detector(), p.k(), o.inclinationDeg());
            try {
                r = DeadReckoning.reconstruct(
                        s, p.withCalibration(CalibrationChoice.of(ks.calibrateFromWalk(o.method()))));
            } catch (CalibrationException e) {
                // neither walk can calibrate: stay uncalibrated
            }
        }
        double until = !receivedSpan
                ? Double.POSITIVE_INFINITY
                : run.truth().lines().stream()
                        .filter(GroundTruth.LineTruth::reached)
                        .mapToDouble(GroundTruth.LineTruth::createdS)
                        .max()
                        .orElse(Double.POSITIVE_INFINITY);
        if (receivedSpan) {
            this.spec
                    .commandLine()
                    .getErr()
                    .printf(
                            Locale.ROOT,
                            "%s seed %d: lines reached the relay up to %.2f h of %.2f h%n",
                            name,
                            seed,
                            until / 3600,
                            run.truth().durationS() / 3600);
        }
        return new Trial(
                name,
                seed,
                k.k(),
                k.rotationDeg(),
                AccuracyMetrics.of(r.trajectory(), run.truth(), s.report().shareLost(), until));
    }

    /** The straight leg's true direction: what the operator reads off the map. */
    static double straightDirection(GroundTruth t) {
        List<GroundTruth.StepTruth> walk =
                t.steps().stream().filter(s -> !s.calibration()).toList();
        GroundTruth.StepTruth a = walk.get(0);
        GroundTruth.StepTruth b = walk.get(walk.size() - 1);
        return Math.toDegrees(Math.atan2(b.east() - a.startEast(), b.north() - a.startNorth()));
    }

    private static Path write(Path dir, String name, SimulationResult r) throws IOException {
        Path p = dir.resolve(name + ".uart");
        Files.write(p, r.relayCapture());
        return p;
    }

    private static String line(Trial t) {
        AccuracyMetrics m = t.m();
        return String.format(
                Locale.ROOT,
                "%s seed %d: K %.4f rot %.2f loss %.1f%% steps %d/%d dist %+.2f%% "
                        + "heading %.2f deg end %.2f%% rms %.2f%%",
                t.scenario(),
                t.seed(),
                t.k(),
                t.rotationDeg(),
                m.lossPct(),
                m.steps(),
                m.trueSteps(),
                m.distanceErrPct(),
                m.headingMedianDeg(),
                m.endErrPct(),
                m.pathRmsPct());
    }

    static String markdown(List<Trial> trials, List<int[]> lowerBack) {
        StringBuilder sb = new StringBuilder();
        sb.append("| scenario | seed | K | rotation deg | lines lost % | steps / true | distance err % "
                + "| heading median deg | end err % of dist | path RMS % of dist |\n");
        sb.append("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
        for (Trial t : trials) {
            AccuracyMetrics m = t.m();
            sb.append(String.format(
                    Locale.ROOT,
                    "| %s | %d | %.4f | %.2f | %.1f | %d / %d | %+.2f | %.2f | %.2f | %.2f |%n",
                    t.scenario(),
                    t.seed(),
                    t.k(),
                    t.rotationDeg(),
                    m.lossPct(),
                    m.steps(),
                    m.trueSteps(),
                    m.distanceErrPct(),
                    m.headingMedianDeg(),
                    m.endErrPct(),
                    m.pathRmsPct()));
        }
        sb.append('\n');
        sb.append(
                "| scenario | trials | worst abs distance err % | median abs distance err % | worst heading median deg "
                        + "| worst path RMS % |\n| --- | --- | --- | --- | --- | --- |\n");
        for (String name : trials.stream().map(Trial::scenario).distinct().toList()) {
            List<AccuracyMetrics> ms = trials.stream()
                    .filter(t -> t.scenario().equals(name))
                    .map(Trial::m)
                    .toList();
            double[] d = ms.stream()
                    .mapToDouble(m -> Math.abs(m.distanceErrPct()))
                    .sorted()
                    .toArray();
            sb.append(String.format(
                    Locale.ROOT,
                    "| %s | %d | %.2f | %.2f | %.2f | %.2f |%n",
                    name,
                    ms.size(),
                    d[d.length - 1],
                    d[d.length / 2],
                    ms.stream()
                            .mapToDouble(AccuracyMetrics::headingMedianDeg)
                            .max()
                            .orElse(Double.NaN),
                    ms.stream().mapToDouble(AccuracyMetrics::pathRmsPct).max().orElse(Double.NaN)));
        }
        if (!lowerBack.isEmpty()) {
            int within = 0;
            StringBuilder rows = new StringBuilder();
            for (int[] lb : lowerBack) {
                double err = 100.0 * (lb[2] - lb[1]) / lb[1];
                if (Math.abs(err) <= 5) {
                    within++;
                }
                rows.append(String.format(Locale.ROOT, "| %d | %d | %d | %+.1f |%n", lb[0], lb[1], lb[2], err));
            }
            sb.append(String.format(
                    Locale.ROOT,
                    "%nLower-back 10 m / U-turn / 10 m (field loss): step count within 5%% "
                            + "of the true heel strikes in %d of %d trials (%.0f%%).%n%n",
                    within,
                    lowerBack.size(),
                    100.0 * within / lowerBack.size()));
            sb.append("| seed | true heel strikes | steps counted | error % |\n| --- | --- | --- | --- |\n");
            sb.append(rows);
        }
        return sb.toString();
    }

    static double[] sorted(double[] v) {
        double[] c = v.clone();
        Arrays.sort(c);
        return c;
    }
}
