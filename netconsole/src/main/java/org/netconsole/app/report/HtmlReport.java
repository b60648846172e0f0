package org.netconsole.app.report;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Locale;
import org.netconsole.app.report.ReportModel.Identity;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.reassembly.ReassemblyReport;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.core.trajectory.TrajectoryParams;

/**
 * The field-test report of one NavMote session as one self-contained HTML5 file: its figures embedded
 * as PNG data: URIs, its style sheet inline, no script and nothing fetched. Sections: summary,
 * trajectory over the map, map matching, data received (reassembly, per NetMote), the listener
 * comparison, steps (Figs. 9-10, 16), heading and compass (Figs. 12, 13), parameters. docs/REPORT.md
 * describes it. Runs on any thread; a report of a 24-hour session takes a few seconds (the figures).
 */
public final class HtmlReport {
    private HtmlReport() {}

    /** Draws the figures and writes the report to {@code out} (UTF-8 text; the caller closes it). */
    public static void write(ReportModel m, Writer out) throws IOException {
        out.write(html(m, ReportFigures.render(m)));
    }

    /** The report as a string, with figures already drawn. */
    static String html(ReportModel m, ReportFigures.Figures f) {
        Identity id = m.identity();
        String title = "Field-test report: NavMote " + Html.hex(id.key().navmote()) + ", session "
                + id.key().session();
        Html h = new Html();
        h.raw("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n")
                .raw("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n")
                .raw("<meta name=\"generator\" content=\"")
                .text(id.software())
                .raw("\">\n")
                .raw("<title>")
                .text(title)
                .raw("</title>\n<style>\n")
                .raw(css())
                .raw("</style>\n</head>\n<body>\n");
        header(h, m, title);
        h.raw("<main>\n");
        summary(h, m);
        trajectory(h, m, f);
        ReportTables.matching(h, m);
        ReportTables.reassembly(h, m);
        ReportTables.listener(h, m);
        ReportTables.disturbances(h, m);
        steps(h, m, f);
        heading(h, m, f);
        parameters(h, m);
        h.raw("</main>\n<footer class=\"report\"><p>")
                .text(id.software())
                .raw(" · report generated ")
                .raw(Html.time(id.generated()))
                .raw(" · ")
                .text(id.producedBy())
                .raw("</p></footer>\n</body>\n</html>\n");
        return h.toString();
    }

    private static String css() {
        try (InputStream in = HtmlReport.class.getResourceAsStream("report.css")) {
            if (in == null) {
                throw new IllegalStateException("report.css missing from the jar");
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static void header(Html h, ReportModel m, String title) {
        Identity id = m.identity();
        h.raw("<header class=\"report\">\n<p class=\"kicker\">NetConsole · field-test report</p>\n<h1>")
                .text("NavMote " + Html.hex(id.key().navmote()) + " · session "
                        + id.key().session())
                .raw("</h1>\n")
                .raw("<p class=\"subtitle\">")
                .raw(Html.time(id.start()))
                .raw(" · ")
                .text(id.startBasis())
                .raw("</p>\n")
                .raw("<dl class=\"identity\">\n<dt>NavMote</dt><dd>")
                .text(Html.hex(id.key().navmote()))
                .raw(" (" + id.key().navmote() + ")</dd>\n<dt>Session</dt><dd>"
                        + id.key().session() + "</dd>\n")
                .raw("<dt>Session start</dt><dd>")
                .raw(Html.time(id.start()))
                .raw(" (")
                .text(id.startBasis())
                .raw(")</dd>\n");
        if (id.captures().isEmpty()) {
            h.raw("<dt>Capture</dt><dd>none recorded (live session)</dd>\n");
        }
        for (ReportModel.Capture c : id.captures()) {
            h.raw("<dt>Capture file</dt><dd><span class=\"mono\">")
                    .text(c.name())
                    .raw("</span>, ")
                    .raw(Html.n(c.bytes(), "byte", "bytes"))
                    .raw("<br>SHA-256 <span class=\"mono\">")
                    .text(c.sha256())
                    .raw("</span></dd>\n");
        }
        h.raw("<dt>Lines digest</dt><dd>SHA-256 <span class=\"mono\" id=\"lines-sha256\">")
                .text(id.linesSha256())
                .raw("</span> <span class=\"note\">(lineSeq and bytes of every line received, in order)</span></dd>\n")
                .raw("<dt>Software</dt><dd>")
                .text(id.software())
                .raw("</dd>\n")
                .raw("<dt>Produced by</dt><dd><span class=\"mono\">")
                .text(id.producedBy())
                .raw("</span>, ")
                .raw(Html.time(id.generated()))
                .raw("</dd>\n</dl>\n");
        h.raw("<nav class=\"toc\" aria-label=\"Contents\"><ol>")
                .raw("<li><a href=\"#summary\">Summary</a></li><li><a href=\"#trajectory\">Trajectory</a></li>")
                .raw(
                        "<li><a href=\"#matching\">Map matching</a></li><li><a href=\"#reassembly\">Data received</a></li>")
                .raw(m.listener() != null ? "<li><a href=\"#listener\">Listener comparison</a></li>" : "")
                .raw("<li><a href=\"#disturbances\">Magnetic disturbances</a></li>")
                .raw("<li><a href=\"#steps\">Steps</a></li><li><a href=\"#heading\">Heading and compass</a></li>")
                .raw("<li><a href=\"#parameters\">Parameters</a></li></ol></nav>\n</header>\n");
    }

    private static void summary(Html h, ReportModel m) {
        Trajectory t = m.shown();
        ReassemblyReport r = m.session().report();
        h.raw("<section id=\"summary\" aria-labelledby=\"summary-h\">\n<h2 id=\"summary-h\">Summary</h2>\n")
                .raw("<ul class=\"figures\">\n");
        card(h, "Distance walked", Html.q("distance", t.distanceM(), 1, "m"));
        card(
                h,
                "Steps",
                Html.n("steps-total", t.count(), "step", "steps") + " <small>("
                        + Html.n(t.interpolatedCount(), "interpolated", "interpolated") + ")</small>");
        card(h, "Duration", Html.duration(duration(t)));
        card(
                h,
                "Lines lost",
                Html.pct(r.shareLost(), 1) + " <small>(" + Html.n(r.missing(), "line", "lines") + ")</small>");
        card(h, "Stops", Html.n(m.session().table().stops().size(), "stop", "stops"));
        card(
                h,
                "End from start",
                Html.q(Math.hypot(t.endEast() - t.startEast(), t.endNorth() - t.startNorth()), 2, "m"));
        if (m.closure() != null) {
            card(h, "Loop misclosure removed", Html.q("misclosure", m.closure().misclosureM(), 2, "m"));
        }
        if (m.fit() != null) {
            card(h, "Fit residual RMS", Html.q("fit-rms", m.fit().rmsM(), 2, "m"));
        }
        h.raw("</ul>\n<p>")
                .text(String.format(
                        Locale.ROOT,
                        "%s over %s: %d of %d lines received, K %.4f, compass %s.",
                        m.closure() != null ? "Closed walk" : "Walk",
                        m.map() != null ? m.map().definition().name() : "no map",
                        r.received(),
                        r.expected(),
                        m.params().k(),
                        m.params().calibration().method()))
                .raw("</p>\n");
        if (!m.warnings().isEmpty()) {
            h.raw(
                    "<aside class=\"warnings\" aria-labelledby=\"warnings-h\"><h2 id=\"warnings-h\">Check before relying on this walk</h2><ul>");
            for (String w : m.warnings()) {
                h.raw("<li>").text(w).raw("</li>");
            }
            h.raw("</ul></aside>\n");
        }
        h.raw("</section>\n");
    }

    private static void card(Html h, String label, String valueMarkup) {
        h.raw("<li><span class=\"label\">")
                .text(label)
                .raw("</span><span class=\"value\">")
                .raw(valueMarkup)
                .raw("</span></li>\n");
    }

    static double duration(Trajectory t) {
        return t.count() == 0 ? 0 : t.timeS()[t.count() - 1];
    }

    private static void trajectory(Html h, ReportModel m, ReportFigures.Figures f) {
        Trajectory t = m.shown();
        h.raw("<section id=\"trajectory\" aria-labelledby=\"trajectory-h\">\n<h2 id=\"trajectory-h\">Trajectory</h2>\n")
                .raw("<figure>")
                .raw(Html.img(
                        f.trajectory(),
                        "fig-trajectory",
                        "The walk drawn over "
                                + (m.map() != null
                                        ? "the map " + m.map().definition().name()
                                        : "a 1-2-5 metre grid")
                                + " from S (start) to E (end)"))
                .raw("<figcaption><b>Figure 1.</b> ")
                .text(m.closure() != null ? "The closed walk" : "The walk")
                .text(m.map() != null ? " over " + m.map().definition().name() : " (no map chosen: metre grid)")
                .text(", as the Trajectory tab draws it (cf. the paper's Figs. 15, 17, 18).")
                .raw("<ul class=\"legend\"><li><span class=\"sw received\"></span>steps received</li>")
                .raw("<li><span class=\"sw interpolated\"></span>steps interpolated over lost lines</li>")
                .raw("<li><span class=\"sw dot\"></span>stops (labelled from 10 s)</li>")
                .raw("<li><span class=\"sw start\"></span>start S</li><li><span class=\"sw end\"></span>end E</li>")
                .raw(m.fit() != null ? "<li><span class=\"sw cp\"></span>control points with residuals</li>" : "")
                .raw(
                        m.disturbances().spans().isEmpty()
                                ? ""
                                : "<li><span class=\"sw disturbed\"></span>magnetically "
                                        + "disturbed (shaded; bridged steps dotted)</li>")
                .raw("</ul></figcaption></figure>\n")
                .raw(
                        "<table class=\"kv\"><caption>Positions (local metres east, north of the deployment origin)</caption><tbody>")
                .raw("<tr><th scope=\"row\">Start</th><td class=\"num\">")
                .raw(Html.q("start-east", t.startEast(), 2, "m E"))
                .raw("</td><td class=\"num\">")
                .raw(Html.q("start-north", t.startNorth(), 2, "m N"))
                .raw("</td></tr>")
                .raw("<tr><th scope=\"row\">End</th><td class=\"num\">")
                .raw(Html.q("end-east", t.endEast(), 2, "m E"))
                .raw("</td><td class=\"num\">")
                .raw(Html.q("end-north", t.endNorth(), 2, "m N"))
                .raw("</td></tr>")
                .raw("</tbody></table>\n</section>\n");
    }

    private static void steps(Html h, ReportModel m, ReportFigures.Figures f) {
        var steps = m.session().steps();
        var table = m.session().table();
        h.raw("<section id=\"steps\" aria-labelledby=\"steps-h\">\n<h2 id=\"steps-h\">Steps</h2>\n");
        if (f.az() != null) {
            h.raw("<figure>")
                    .raw(Html.img(f.az(), "fig-az", "Filtered vertical acceleration at the reported extrema"))
                    .raw("<figcaption><b>Figure 2.</b> ")
                    .text(String.format(
                            Locale.ROOT,
                            "Filtered vertical acceleration a_z at the extrema the NavMote reported, %.0f-%.0f s (the first "
                                    + "30 s of walking after the calibration walk): accepted maxima and minima, rejected "
                                    + "extrema as grey crosses (cf. the paper's Figs. 9 and 10).",
                            f.azWindowS()[0],
                            f.azWindowS()[1]))
                    .raw("</figcaption></figure>\n");
        }
        h.raw("<table class=\"kv\"><caption>Step detection</caption><tbody>")
                .raw(row("Candidate extrema", Html.n("candidates", steps.candidates(), "extremum", "extrema")))
                .raw(row("Steps from received lines", Html.n("steps-received", table.receivedSteps(), "step", "steps")))
                .raw(row(
                        "Steps interpolated over lost lines",
                        Html.n("steps-interpolated", m.walk().interpolatedCount(), "step", "steps")));
        for (var e : steps.rejected().entrySet()) {
            h.raw(row(
                    "Rejected: " + reason(e.getKey()),
                    Html.n(
                            "rejected-" + e.getKey().name().toLowerCase(Locale.ROOT),
                            e.getValue(),
                            "extremum",
                            "extrema")));
        }
        h.raw("</tbody></table>\n");
        h.raw("<figure>")
                .raw(Html.img(f.stepLength(), "fig-steps", "Step length over the session, stops as notches to 0"))
                .raw("<figcaption><b>Figure 3.</b> Step length (Weinberg, K ")
                .raw(Html.q(m.params().k(), 4, ""))
                .raw(") over the whole session; stops are notches to 0 m, shaded "
                        + "(cf. the paper's Figs. 11 and 16).</figcaption></figure>\n");
        List<Stop> stops = table.stops();
        h.raw("<table" + (stops.size() <= 15 ? " class=\"short\"" : "") + "><caption>Stops (" + stops.size()
                        + ")</caption><thead><tr><th scope=\"col\">#</th>")
                .raw("<th scope=\"col\" class=\"num\">from</th><th scope=\"col\" class=\"num\">to</th>")
                .raw("<th scope=\"col\" class=\"num\">duration</th></tr></thead><tbody>");
        int shown = Math.min(stops.size(), 50);
        for (int i = 0; i < shown; i++) {
            Stop s = stops.get(i);
            h.raw("<tr><td>" + (i + 1) + "</td><td class=\"num\">")
                    .raw(Html.q(s.startS(), 1, "s"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(s.endS(), 1, "s"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(s.durationS(), 1, "s"))
                    .raw("</td></tr>");
        }
        if (stops.isEmpty()) {
            h.raw("<tr><td colspan=\"4\" class=\"na\">no stops</td></tr>");
        } else if (stops.size() > shown) {
            h.raw("<tr><td colspan=\"4\" class=\"note\">and " + (stops.size() - shown) + " more</td></tr>");
        }
        h.raw("</tbody></table>\n</section>\n");
    }

    private static String reason(org.netconsole.core.step.RejectReason r) {
        return switch (r) {
            case THRESHOLD -> "below the threshold (rule a)";
            case MIN_PERIOD -> "too soon after the last (rule b)";
            case ALTERNATION -> "same kind twice (rule c)";
            case UNPAIRED -> "no partner extremum";
            case STANDING -> "standing at a bout's edge";
        };
    }

    static String row(String label, String valueMarkup) {
        return "<tr><th scope=\"row\">" + Html.esc(label) + "</th><td class=\"num\">" + valueMarkup + "</td></tr>";
    }

    private static void heading(Html h, ReportModel m, ReportFigures.Figures f) {
        CompassCalibration c = m.params().calibration();
        h.raw("<section id=\"heading\" aria-labelledby=\"heading-h\">\n<h2 id=\"heading-h\">Heading and compass</h2>\n")
                .raw("<figure>")
                .raw(Html.img(f.heading(), "fig-heading", "Heading of every step over the session"))
                .raw("<figcaption><b>Figure 4.</b> Heading of each step, degrees clockwise from true north, after tilt "
                        + "compensation and calibration (cf. the paper's Fig. 12).")
                .raw(
                        m.disturbances().spans().isEmpty()
                                ? ""
                                : " Shaded: the magnetically disturbed stretches (see "
                                        + "<a href=\"#disturbances\">Magnetic disturbances</a>); bridged headings in the shading's hue.")
                .raw(thinned(f))
                .raw("</figcaption></figure>\n")
                .raw("<div class=\"two\"><figure>")
                .raw(Html.img(
                        f.field(),
                        "fig-field",
                        "Horizontal field Hx against Hy before and after calibration, with the fitted circle"))
                .raw(
                        "<figcaption><b>Figure 5.</b> Hx-Hy before (grey) and after (blue) the static calibration, with the "
                                + "fitted circle (cf. the paper's Fig. 13).")
                .raw(thinned(f))
                .raw("</figcaption></figure>\n<div>")
                .raw("<table class=\"kv\"><caption>Compass calibration</caption><tbody>")
                .raw(row("Method", Html.esc(c.method())))
                .raw(row("Scale factor Xsf", Html.q("xsf", c.xsf(), 4, "")))
                .raw(row("Scale factor Ysf", Html.q("ysf", c.ysf(), 4, "")))
                .raw(row("Offset Xoff", Html.q("xoff", c.xoff(), 2, "µT")))
                .raw(row("Offset Yoff", Html.q("yoff", c.yoff(), 2, "µT")))
                .raw(row("Soft-iron cross term xy", Html.q("xy", c.xy(), 4, "")))
                .raw(row("Circle radius after calibration", Html.q(f.circle().radius(), 1, "µT")))
                .raw(row("Field samples", Html.n(f.circle().samples(), "sample", "samples")));
        m.session()
                .calibrationSpanS()
                .ifPresent(s ->
                        h.raw(row("Calibration walk", Html.q(s.fromS(), 1, "s") + " to " + Html.q(s.toS(), 1, "s"))));
        h.raw("</tbody></table>\n<p class=\"note\">").text(m.calibrationNote()).raw("</p></div></div>\n</section>\n");
    }

    /** Says when a long session's dots were thinned for the figure. */
    private static String thinned(ReportFigures.Figures f) {
        return f.circle().stride() == 1 ? "" : " One point in " + f.circle().stride() + " is plotted.";
    }

    private static void parameters(Html h, ReportModel m) {
        TrajectoryParams p = m.params();
        var d = m.detector();
        h.raw("<section id=\"parameters\" aria-labelledby=\"parameters-h\">\n<h2 id=\"parameters-h\">Parameters</h2>\n")
                .raw("<table class=\"kv\"><caption>Knobs the walk was drawn with</caption><tbody>")
                .raw(row("Weinberg K", Html.q("k", p.k(), 4, "")))
                .raw(row("Declination", Html.q("declination", p.declinationDeg(), 2, "°")))
                .raw(row("Heading rotation", Html.q("rotation", p.rotationDeg(), 2, "°")))
                .raw(row("Start east", Html.q(p.startEast(), 2, "m")))
                .raw(row("Start north", Html.q(p.startNorth(), 2, "m")))
                .raw(row("Loop closure", m.closure() != null ? "on" : "off"))
                .raw("</tbody></table>\n<table class=\"kv\"><caption>Step detector</caption><tbody>")
                .raw(row("Threshold floor (minDelta)", Html.q(d.minDelta(), 3, "m/s²")))
                .raw(row("Relative threshold", Html.q(d.relativeThreshold(), 3, "of the half-swing")))
                .raw(row("Minimum period", Html.q(d.minPeriodS(), 3, "s")))
                .raw(row("Period fraction", Html.q(d.periodFraction(), 3, "of the step period")))
                .raw(row("Longest half step", Html.q(d.maxHalfStepS(), 3, "s")))
                .raw(row(
                        "Stop after",
                        Html.q(d.stopMinS(), 2, "s") + " and " + Html.q(d.stopFactor(), 1, "step periods")))
                .raw(row("Baseline window", Html.n(d.baselineWindow(), "extremum", "extrema")))
                .raw(row("Swing window", Html.n(d.swingWindow(), "step", "steps")))
                .raw(row("Turn bridge", Html.q(d.turnMaxS(), 1, "s") + ", at least " + Html.q(d.turnMinDeg(), 0, "°")))
                .raw(row(
                        "Bout ends",
                        Html.n(d.endMaxSteps(), "step", "steps") + ", swing from "
                                + Html.q(d.endMinSwing(), 2, "m/s²")))
                .raw(row("Sample rate", Html.q(m.session().sampleRateHz(), 2, "Hz")))
                .raw("</tbody></table>\n</section>\n");
    }
}
