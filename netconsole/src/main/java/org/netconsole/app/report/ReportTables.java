package org.netconsole.app.report;

import java.util.List;
import java.util.Map;
import org.netconsole.app.io.CompareReportJson;
import org.netconsole.app.model.SessionSummary;
import org.netconsole.core.disturbance.DisturbanceReport;
import org.netconsole.core.reassembly.Conflict;
import org.netconsole.core.reassembly.ReassemblyReport;
import org.netconsole.core.reassembly.SeqRange;
import org.netconsole.core.trajectory.TrajectoryParams;
import org.netconsole.maps.matching.ControlPoint;

/** The report's tabular sections: map matching, data received (per NetMote), the listener comparison. */
final class ReportTables {
    /** Missing ranges listed in full up to this many (a harsh capture can have hundreds). */
    private static final int MAX_RANGES = 40;

    private ReportTables() {}

    static void matching(Html h, ReportModel m) {
        h.raw("<section id=\"matching\" aria-labelledby=\"matching-h\">\n<h2 id=\"matching-h\">Map matching</h2>\n");
        var c = m.closure();
        if (c == null) {
            var t = m.walk();
            h.raw("<p>Loop closure: off. The walk ends ")
                    .raw(Html.q(Math.hypot(t.endEast() - t.startEast(), t.endNorth() - t.startNorth()), 2, "m"))
                    .raw(" from its start.</p>\n");
        } else {
            h.raw("<table class=\"kv\"><caption>Loop closure (the walk ended where it started)</caption><tbody>")
                    .raw(HtmlReport.row("Misclosure removed", Html.q("loop-misclosure", c.misclosureM(), 2, "m")))
                    .raw(HtmlReport.row(
                            "East, north",
                            Html.q(c.misclosure().east(), 2, "m") + ", "
                                    + Html.q(c.misclosure().north(), 2, "m")))
                    .raw(HtmlReport.row("Share of the distance walked", Html.q("loop-pct", c.misclosurePct(), 2, "%")))
                    .raw(HtmlReport.row("Distance walked before closing", Html.q(c.spanM(), 1, "m")))
                    .raw(HtmlReport.row(
                            "Open walk ended at",
                            Html.q(c.openEnd().east(), 2, "m E") + ", "
                                    + Html.q(c.openEnd().north(), 2, "m N")))
                    .raw(
                            "</tbody></table>\n<p class=\"note\">Every position moved back by the misclosure times the share "
                                    + "of the distance walked so far (compass rule).</p>\n");
        }
        ReportModel.Fit f = m.fit();
        if (f == null) {
            h.raw("<p>Control points: none.</p>\n</section>\n");
            return;
        }
        h.raw("<table class=\"kv\"><caption>Fit to control points</caption><tbody>")
                .raw(HtmlReport.row("Mode", Html.esc(f.mode() == null ? "knobs as set by the operator" : f.mode())))
                .raw(HtmlReport.row("Control points", Html.n(f.points().size(), "point", "points")))
                .raw(HtmlReport.row("Residual RMS", Html.q("fit-residual-rms", f.rmsM(), 2, "m")));
        if (f.redundancy() >= 0) {
            h.raw(HtmlReport.row(
                    "Redundancy",
                    Html.n(f.redundancy(), "equation", "equations")
                            + (f.redundancy() == 0 ? " (the residuals cannot test the fit: add a point)" : "")));
        }
        TrajectoryParams b = f.before();
        TrajectoryParams a = m.params();
        if (b != null) {
            h.raw(HtmlReport.row("K", Html.q(b.k(), 4, "") + " to " + Html.q("fit-k", a.k(), 4, "")))
                    .raw(HtmlReport.row(
                            "Rotation",
                            Html.q(b.rotationDeg(), 2, "°") + " to " + Html.q("fit-rotation", a.rotationDeg(), 2, "°")))
                    .raw(HtmlReport.row(
                            "Start", Html.q(a.startEast(), 2, "m E") + ", " + Html.q(a.startNorth(), 2, "m N")));
        }
        h.raw("</tbody></table>\n<table class=\"short\"><caption>Control points and residuals</caption><thead><tr>")
                .raw("<th scope=\"col\">point</th><th scope=\"col\" class=\"num\">time</th>")
                .raw("<th scope=\"col\" class=\"num\">east</th><th scope=\"col\" class=\"num\">north</th>")
                .raw("<th scope=\"col\" class=\"num\">residual</th></tr></thead><tbody>");
        for (int i = 0; i < f.points().size(); i++) {
            ControlPoint p = f.points().get(i);
            h.raw("<tr><td>")
                    .text(p.label())
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(p.timeS(), 1, "s"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(p.position().east(), 2, "m"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(p.position().north(), 2, "m"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(f.residualsM()[i], 2, "m"))
                    .raw("</td></tr>");
        }
        h.raw("</tbody></table>\n</section>\n");
    }

    static void reassembly(Html h, ReportModel m) {
        ReassemblyReport r = m.session().report();
        List<Long> implausible = m.session().implausibleLines();
        h.raw(
                        "<section id=\"reassembly\" aria-labelledby=\"reassembly-h\">\n<h2 id=\"reassembly-h\">Data received</h2>\n")
                .raw("<table class=\"kv\"><caption>Line reassembly</caption><tbody>")
                .raw(HtmlReport.row("Lines expected", Html.n("lines-expected", r.expected(), "line", "lines")))
                .raw(HtmlReport.row("Lines received", Html.n("lines-received", r.received(), "line", "lines")))
                .raw(HtmlReport.row(
                        "Lines missing",
                        Html.n("lines-missing", r.missing(), "line", "lines") + " (" + Html.pct(r.shareLost(), 2)
                                + ")"))
                .raw(HtmlReport.row("EXFIL copies received", Html.n("copies", r.copies(), "copy", "copies")))
                .raw(HtmlReport.row("Duplicate copies dropped", Html.n("duplicates", r.duplicates(), "copy", "copies")))
                .raw(HtmlReport.row(
                        "Lines whose copies differed",
                        Html.n("conflicts", r.conflicts().size(), "line", "lines")))
                .raw(HtmlReport.row(
                        "Implausible lines (taken as lost)",
                        Html.n("implausible", implausible.size(), "line", "lines")))
                .raw(
                        "</tbody></table>\n<p class=\"note\">Expected is the highest lineSeq received plus one (line 0 is the "
                                + "header): lines lost after the last one received cannot be known. Duplicates are copies beyond "
                                + "the first of a line, from any NetMote.</p>\n");
        h.raw("<h3>Missing lineSeq ranges (")
                .raw(Html.n(r.missingRanges().size(), "range", "ranges"))
                .raw(")</h3>\n")
                .raw("<p id=\"missing-ranges\">")
                .raw(Html.ranges(r.missingRanges(), MAX_RANGES))
                .raw("</p>\n");
        if (!implausible.isEmpty()) {
            h.raw("<p>Implausible lines (a value beyond the sensor's 2 g, corrupted after the NavMote wrote it): ")
                    .raw(Html.ranges(SeqRange.runs(implausible), MAX_RANGES))
                    .raw("</p>\n");
        }
        if (!r.conflicts().isEmpty()) {
            h.raw(
                            "<table><caption>Lines whose copies differed</caption><thead><tr><th scope=\"col\" class=\"num\">lineSeq</th>")
                    .raw("<th scope=\"col\" class=\"num\">copies</th><th scope=\"col\" class=\"num\">variants</th>")
                    .raw("<th scope=\"col\">kept</th></tr></thead><tbody>");
            for (Conflict c :
                    r.conflicts().subList(0, Math.min(MAX_RANGES, r.conflicts().size()))) {
                h.raw("<tr><td class=\"num\">" + c.seq() + "</td><td class=\"num\">" + c.copies()
                        + "</td><td class=\"num\">" + c.variants() + "</td><td>"
                        + (c.byMajority() ? "majority" : "first arrived") + "</td></tr>");
            }
            h.raw("</tbody></table>\n");
        }
        netMotes(h, m.netMotes(), r);
        h.raw("</section>\n");
    }

    private static void netMotes(Html h, List<NetMoteOrigins.Row> rows, ReassemblyReport r) {
        h.raw("<table id=\"netmotes\"><caption>Per NetMote: lines that reached the PC from its EEPROM (EXFIL origin)")
                .raw("</caption><thead><tr><th scope=\"col\">NetMote</th><th scope=\"col\" class=\"num\">copies</th>")
                .raw("<th scope=\"col\" class=\"num\">lines</th><th scope=\"col\" class=\"num\">repeat copies</th>")
                .raw("<th scope=\"col\" class=\"num\">also via another</th><th scope=\"col\" class=\"num\">hops</th>")
                .raw("<th scope=\"col\">lineSeq ranges</th></tr></thead><tbody>");
        long copies = 0;
        for (NetMoteOrigins.Row n : rows) {
            copies += n.copies();
            h.raw("<tr><td>" + n.netMote() + "</td><td class=\"num\">")
                    .raw(Html.n(n.copies(), "copy", "copies"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.n(n.lines(), "line", "lines"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.n(n.repeats(), "copy", "copies"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.n(n.shared(), "line", "lines"))
                    .raw("</td><td class=\"num\">")
                    .raw(
                            n.hopsMin() == n.hopsMax()
                                    ? Html.n(n.hopsMin(), "hop", "hops")
                                    : Html.n(n.hopsMin(), "hop", "hops") + "\u2013"
                                            + Html.n(n.hopsMax(), "hop", "hops"))
                    .raw("</td><td class=\"ranges\">")
                    .raw(Html.ranges(n.ranges(), 6))
                    .raw("</td></tr>");
        }
        if (rows.isEmpty()) {
            h.raw("<tr><td colspan=\"7\" class=\"na\">no EXFIL copies known</td></tr>");
        }
        h.raw("</tbody><tfoot><tr><th scope=\"row\">all</th><td class=\"num\">")
                .raw(Html.n(copies, "copy", "copies"))
                .raw("</td><td class=\"num\">")
                .raw(Html.n(r.received(), "line", "lines"))
                .raw("</td><td colspan=\"4\"></td></tr></tfoot></table>\n")
                .raw("<p class=\"note\">Repeat copies: a line this NetMote sent more than once over the backbone. "
                        + "Also via another: lines two NetMotes stored (the NavMote dumped them again after a lost "
                        + "acknowledgement). Duplicates above are the sum of both kinds of extra copy.</p>\n");
    }

    static void listener(Html h, ReportModel m) {
        ReportModel.Listener l = m.listener();
        if (l == null) {
            return;
        }
        CompareReportJson.Session s = l.session();
        h.raw(
                        "<section id=\"listener\" aria-labelledby=\"listener-h\">\n<h2 id=\"listener-h\">Listener comparison</h2>\n")
                .raw("<p>What the Listener heard the NavMote dump (<span class=\"mono\">")
                .text(l.listenerInput().file())
                .raw("</span>, ")
                .raw(Html.n(l.listenerInput().used(), "packet", "packets"))
                .raw(" used) against what reached ")
                .raw("the RelayMote (<span class=\"mono\">")
                .text(l.relayInput().file())
                .raw("</span>, ")
                .raw(Html.n(l.relayInput().used(), "EXFIL packet", "EXFIL packets"))
                .raw("). Definitions: docs/LISTENER.md.</p>\n");
        if (s == null) {
            h.raw("<p class=\"na\">The listener recording holds nothing of this session.</p>\n</section>\n");
            return;
        }
        h.raw("<table class=\"kv\"><caption>Downloaded against received</caption><tbody>")
                .raw(HtmlReport.row("Offered (heard in NAV_DUMP)", Html.n("cmp-offered", s.offered(), "line", "lines")))
                .raw(HtmlReport.row(
                        "Downloaded (stored by a NetMote)", Html.n("cmp-downloaded", s.downloaded(), "line", "lines")))
                .raw(HtmlReport.row("Received at the RelayMote", Html.n("cmp-received", s.received(), "line", "lines")))
                .raw(HtmlReport.row(
                        "Missing (downloaded, never received)",
                        Html.n("cmp-missing", s.missingCount(), "line", "lines") + ", "
                                + Html.n(s.missingInferred(), "ack", "acks") + " not heard"))
                .raw(HtmlReport.row(
                        "Received more than once",
                        Html.n("cmp-duplicates", s.duplicates().size(), "line", "lines")))
                .raw(HtmlReport.row(
                        "Bytes differ from what was sent",
                        Html.n("cmp-mismatched", s.mismatched().size(), "line", "lines")))
                .raw(HtmlReport.row("Unverified (NAV_DUMP not heard)", Html.n(s.unverifiedCount(), "line", "lines")))
                .raw(HtmlReport.row(
                        "Unheard by the listener", Html.n(CompareReportJson.total(s.unheard()), "line", "lines")))
                .raw(HtmlReport.row(
                        "Offered, not acknowledged",
                        Html.n(CompareReportJson.total(s.notAcknowledged()), "line", "lines")))
                .raw("</tbody></table>\n<p>Missing ranges: ")
                .raw(ranges(s.missing()))
                .raw("</p>\n");
        h.raw("<table><caption>Per NetMote (listener's view)</caption><thead><tr><th scope=\"col\">NetMote</th>")
                .raw(
                        "<th scope=\"col\" class=\"num\">acknowledged</th><th scope=\"col\" class=\"num\">exfiltrated</th>")
                .raw(
                        "<th scope=\"col\" class=\"num\">missing</th><th scope=\"col\">missing ranges</th></tr></thead><tbody>");
        for (Map.Entry<Integer, CompareReportJson.NetMoteBreakdown> e :
                s.byNetMote().entrySet()) {
            var b = e.getValue();
            h.raw("<tr><td>" + e.getKey() + "</td><td class=\"num\">")
                    .raw(Html.n(b.acknowledged(), "line", "lines"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.n(b.exfiltrated(), "line", "lines"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.n(b.missing(), "line", "lines"))
                    .raw("</td><td class=\"ranges\">")
                    .raw(ranges(b.missingRanges()))
                    .raw("</td></tr>");
        }
        h.raw("</tbody></table>\n");
        if (!s.mismatches().isEmpty()) {
            h.raw(
                            "<table><caption>Lines whose bytes changed on the way</caption><thead><tr><th scope=\"col\" class=\"num\">")
                    .raw(
                            "lineSeq</th><th scope=\"col\">sent</th><th scope=\"col\">received</th><th scope=\"col\">from NetMote</th>")
                    .raw("</tr></thead><tbody>");
            for (var x : s.mismatches()
                    .subList(0, Math.min(MAX_RANGES, s.mismatches().size()))) {
                h.raw("<tr><td class=\"num\">" + x.lineSeq() + "</td><td class=\"mono\">")
                        .text(x.sent())
                        .raw("</td><td class=\"mono\">")
                        .text(String.join(" ", x.received()))
                        .raw("</td><td>")
                        .text(x.origins().toString().replaceAll("[\\[\\]]", ""))
                        .raw("</td></tr>");
            }
            h.raw("</tbody></table>\n");
        }
        h.raw("</section>\n");
    }

    static void disturbances(Html h, ReportModel m) {
        DisturbanceReport d = m.disturbances();
        h.raw("<section id=\"disturbances\" aria-labelledby=\"disturbances-h\">\n<h2 id=\"disturbances-h\">Magnetic "
                + "disturbances</h2>\n");
        if (d.judged() == 0) {
            h.raw("<p class=\"na\">Too few steps to judge the magnetic field.</p>\n</section>\n");
            return;
        }
        h.raw("<table class=\"kv\"><caption>The session's field and the thresholds</caption><tbody>")
                .raw(HtmlReport.row("Steps judged", Html.n("dist-judged", d.judged(), "step", "steps")))
                .raw(HtmlReport.row(
                        "Reference field",
                        Html.q(d.referenceFieldUt(), 2, "µT") + ", noise " + Html.q(d.fieldNoiseUt(), 3, "µT")))
                .raw(HtmlReport.row(
                        "Reference dip",
                        Html.q(d.referenceDipDeg(), 2, "°") + ", noise " + Html.q(d.dipNoiseDeg(), 3, "°")))
                .raw(HtmlReport.row(
                        "Disturbed beyond",
                        Html.q(d.fieldThresholdUt(), 2, "µT") + " or " + Html.q(d.dipThresholdDeg(), 2, "°")))
                .raw(HtmlReport.row(
                        "Disturbed steps",
                        Html.n("dist-steps", d.disturbedSteps(), "step", "steps") + " in "
                                + Html.n("dist-spans", d.spans().size(), "span", "spans")))
                .raw(HtmlReport.row(
                        "Bridged steps",
                        Html.n("dist-bridged", d.bridgedSteps(), "step", "steps")
                                + (m.params().bridge() ? "" : " (bridging off)")))
                .raw("</tbody></table>\n");
        if (d.spans().isEmpty()) {
            h.raw("<p>No step's field departed from the session's: the compass headings stand.</p>\n</section>\n");
            return;
        }
        h.raw("<table id=\"disturbance-spans\"><caption>Disturbed stretches</caption><thead><tr>")
                .raw("<th scope=\"col\" class=\"num\">from</th><th scope=\"col\" class=\"num\">to</th>")
                .raw("<th scope=\"col\" class=\"num\">steps</th><th scope=\"col\" class=\"num\">worst field</th>")
                .raw(
                        "<th scope=\"col\" class=\"num\">worst dip</th><th scope=\"col\">heading</th></tr></thead><tbody>");
        for (DisturbanceReport.Span s :
                d.spans().subList(0, Math.min(MAX_RANGES, d.spans().size()))) {
            h.raw("<tr><td class=\"num\">")
                    .raw(Html.q(s.fromS(), 1, "s"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(s.toS(), 1, "s"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.n(s.steps(), "step", "steps"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(s.worstFieldUt(), 1, "µT"))
                    .raw("</td><td class=\"num\">")
                    .raw(Html.q(s.worstDipDeg(), 1, "°"))
                    .raw("</td><td>")
                    .raw(bridge(s))
                    .raw("</td></tr>");
        }
        if (d.spans().size() > MAX_RANGES) {
            h.raw("<tr><td colspan=\"6\" class=\"note\">and " + (d.spans().size() - MAX_RANGES) + " more</td></tr>");
        }
        h.raw("</tbody></table>\n<p class=\"note\">A step is disturbed when its calibrated field's magnitude or dip "
                + "departs from the session's by more than the thresholds (steel, a cabinet, rails). A short straight "
                + "stretch is bridged: its headings are the undisturbed neighbours'. Figure 1 shades the stretches under "
                + "the walk, Figure 4 on the heading plot.</p>\n</section>\n");
    }

    private static String bridge(DisturbanceReport.Span s) {
        String why = switch (s.bridge()) {
            case BRIDGED -> "bridged (" + s.bridgedSteps() + (s.bridgedSteps() == 1 ? " step)" : " steps)");
            case OFF -> "compass kept (bridging off)";
            case EDGE -> "compass kept: at the walk's edge or next to another stretch";
            case LONG -> "compass kept: too long to bridge";
            case HEADINGS -> "compass kept: the walk turned (headings either side differ)";
            case TURN ->
                "compass kept: the accelerometer shows a turn"
                        + (Double.isNaN(s.turnDeg()) ? "" : " of " + Math.round(Math.abs(s.turnDeg())) + "\u00a0°");
            case BLIND -> "compass kept: too many lines lost to see a turn";
        };
        return Html.esc(why);
    }

    private static String ranges(List<SessionSummary.Range> rs) {
        return Html.ranges(
                rs.stream().map(r -> new SeqRange(r.first(), r.last())).toList(), MAX_RANGES);
    }
}
