package org.netconsole.e2e.independent;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.netconsole.app.Main;
import org.netconsole.link.cli.Cli;
import org.netconsole.listener.ListenerMain;
import picocli.CommandLine;

/**
 * Runs our real CLIs in-process, exactly as an operator types them, and scores their output
 * against the generator's truth.
 */
final class Operator {
    static final ObjectMapper JSON = new ObjectMapper();

    record Run(int exit, String out, String err) {
        Run ok() {
            if (exit != 0) {
                throw new AssertionError("exit " + exit + ": " + err);
            }
            return this;
        }
    }

    private Operator() {}

    private static final org.netconsole.link.testing.JsonSchemas SUMMARY_SCHEMA =
            org.netconsole.link.testing.JsonSchemas.docs("summary.schema.json");

    /**
     * The operator's magnetic inclination for process, calibrate-k and calibrate-compass ({@code
     * -Dindependent.inclination=DEG}, the generator's is 66; absent: not given, as the README's procedure allows).
     */
    static final String INCLINATION = System.getProperty("independent.inclination");

    /** netconsole; a {@code process --out DIR} that succeeds has its summary.json checked against the schema. */
    static Run netconsole(String... args) {
        if (INCLINATION != null
                && args.length > 0
                && List.of("process", "calibrate-k", "calibrate-compass").contains(args[0])) {
            args = java.util.stream.Stream.concat(
                            Arrays.stream(args), java.util.stream.Stream.of("--inclination", INCLINATION))
                    .toArray(String[]::new);
        }
        Run r = run(Main.commandLine(), args);
        if (r.exit() == 0) {
            SUMMARY_SCHEMA.checkOutput("process", "summary.json", args);
        }
        return r;
    }

    /**
     * The operator's {@code process} of {@code capture} into {@code out} with K and the rotation calibrate-k gave and the
     * site's declination, then {@code more}: the command every trial here runs, through {@link #netconsole}.
     */
    static Run process(Path capture, Path out, double k, double rotation, String... more) {
        List<String> args = new ArrayList<>(List.of(
                "process",
                capture.toString(),
                "--out",
                out.toString(),
                "--k",
                fmt(k),
                "--rotation",
                fmt(rotation),
                "--declination",
                fmt(Trials.DECLINATION_DEG)));
        args.addAll(List.of(more));
        return netconsole(args.toArray(String[]::new));
    }

    static Run listener(String... args) {
        return run(Cli.newCommandLine(new ListenerMain()), args);
    }

    private static Run run(CommandLine cl, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        int code = cl.execute(args);
        return new Run(code, out.toString(), err.toString());
    }

    /** calibrate-k on the K walk: K and the heading rotation, as printed. */
    static double[] calibrateK(Path capture, double distance, double directionDeg, double declinationDeg) {
        return calibrateK(capture, distance, directionDeg, declinationDeg, null);
    }

    /** calibrate-k with a compass calibration file for the rotation (null: the walk's own). */
    static double[] calibrateK(
            Path capture, double distance, double directionDeg, double declinationDeg, Path compass) {
        List<String> args = new ArrayList<>(List.of(
                "calibrate-k",
                capture.toString(),
                "--distance",
                fmt(distance),
                "--direction",
                fmt(directionDeg),
                "--declination",
                fmt(declinationDeg)));
        if (compass != null) {
            args.add("--calibration");
            args.add(compass.toString());
        }
        Run r = netconsole(args.toArray(String[]::new)).ok();
        String[] l = r.out().trim().split("\\s+");
        return new double[] {Double.parseDouble(l[0]), Double.parseDouble(l[1])};
    }

    static String fmt(double v) {
        return String.format(Locale.ROOT, "%.4f", v);
    }

    /** One row of process's CSV ({@code disturbed}, {@code bridged}: the magnetic disturbance flags, false when absent). */
    record Row(
            int step,
            double t,
            double east,
            double north,
            double heading,
            double length,
            boolean interpolated,
            boolean disturbed,
            boolean bridged) {
        Row(int step, double t, double east, double north, double heading, double length, boolean interpolated) {
            this(step, t, east, north, heading, length, interpolated, false, false);
        }
    }

    /** The steps of process's CSV, read by column name; point 0, the start, is no step. */
    static List<Row> csv(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file);
        List<String> header = List.of(lines.get(0).split(","));
        if (!header.subList(0, 2).equals(List.of("point", "t_s"))
                || !lines.get(1).startsWith("0,")) {
            throw new AssertionError("bad CSV header " + lines.get(0) + " or no start row");
        }
        int[] c = List.of(
                        "point",
                        "t_s",
                        "east_m",
                        "north_m",
                        "heading_deg",
                        "length_m",
                        "interpolated",
                        "disturbed",
                        "bridged")
                .stream()
                .mapToInt(header::indexOf)
                .toArray();
        if (Arrays.stream(c).anyMatch(i -> i < 0)) {
            throw new AssertionError("CSV lacks a column: " + lines.get(0));
        }
        List<Row> rows = new ArrayList<>();
        for (String l : lines.subList(2, lines.size())) {
            String[] v = l.split(",");
            rows.add(new Row(
                    Integer.parseInt(v[c[0]]),
                    Double.parseDouble(v[c[1]]),
                    Double.parseDouble(v[c[2]]),
                    Double.parseDouble(v[c[3]]),
                    Double.parseDouble(v[c[4]]),
                    Double.parseDouble(v[c[5]]),
                    Boolean.parseBoolean(v[c[6]]),
                    Boolean.parseBoolean(v[c[7]]),
                    Boolean.parseBoolean(v[c[8]])));
        }
        return rows;
    }

    static JsonNode summary(Path outDir) throws IOException {
        return JSON.readTree(outDir.resolve("summary.json").toFile());
    }

    /** The paper's figures for one reconstructed session against the walk's truth. */
    record Figures(
            double trueDistance,
            double distance,
            double distanceErrPct,
            double headingMedianDeg,
            double endErrPct,
            double rmsPct,
            int steps,
            int trueSteps,
            int interpolated) {
        @Override
        public String toString() {
            return String.format(
                    Locale.ROOT,
                    "distance %.1f m (true %.1f, %+.2f%%), heading median %.2f deg, end %.2f%%, path RMS %.2f%%, "
                            + "steps %d (true %d, %d interpolated)",
                    distance,
                    trueDistance,
                    distanceErrPct,
                    headingMedianDeg,
                    endErrPct,
                    rmsPct,
                    steps,
                    trueSteps,
                    interpolated);
        }
    }

    static Figures score(FieldWalk w, List<Row> rows) {
        return score(w, rows, 0);
    }

    /** {@link #score(FieldWalk, List)} with the heading median over the steps after {@code headingFromS} only. */
    static Figures score(FieldWalk w, List<Row> rows, double headingFromS) {
        double dTrue = w.distance();
        double d = rows.stream().mapToDouble(Row::length).sum();
        double[] end = w.positionAt(w.duration());
        double endE =
                rows.isEmpty() ? Trials.START_E : rows.get(rows.size() - 1).east();
        double endN =
                rows.isEmpty() ? Trials.START_N : rows.get(rows.size() - 1).north();
        double endErr = Math.hypot(endE - end[0], endN - end[1]);
        double sq = 0;
        List<Double> headErr = new ArrayList<>();
        double prevT = 0;
        for (Row r : rows) {
            double[] p = w.positionAt(r.t());
            sq += Math.pow(r.east() - p[0], 2) + Math.pow(r.north() - p[1], 2);
            double s0 = w.sAtTime(prevT);
            double s1 = w.sAtTime(r.t());
            if (!r.interpolated() && s1 - s0 > 0.2 && prevT >= headingFromS) {
                double trueDir = w.path.at((s0 + s1) / 2)[2];
                headErr.add(Math.abs(wrap(r.heading() - trueDir)));
            }
            prevT = r.t();
        }
        double rms = rows.isEmpty() ? Double.NaN : Math.sqrt(sq / rows.size());
        double[] he = headErr.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        double med = he.length == 0 ? Double.NaN : he[he.length / 2];
        int interp = (int) rows.stream().filter(Row::interpolated).count();
        return new Figures(
                dTrue,
                d,
                100 * (d - dTrue) / dTrue,
                med,
                100 * endErr / dTrue,
                100 * rms / dTrue,
                rows.size(),
                w.steps.size(),
                interp);
    }

    static double wrap(double deg) {
        double x = ((deg + 180) % 360 + 360) % 360 - 180;
        return x;
    }

    static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        return s[s.length / 2];
    }
}
