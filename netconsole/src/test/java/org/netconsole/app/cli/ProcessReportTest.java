package org.netconsole.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.Base64;
import java.util.HashMap;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.jsoup.Jsoup;
import org.jsoup.nodes.Document;
import org.jsoup.nodes.Element;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.netconsole.app.Version;
import org.netconsole.core.msg.Message;
import org.netconsole.link.dump.PacketInput;

/**
 * {@code process --report}: the field-test report read back with an HTML parser. Every section is there,
 * every image is an embedded PNG that decodes, nothing is fetched from outside, every number carries a
 * unit, and the numbers are summary.json's.
 */
class ProcessReportTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    static Path dir;

    static SimulatedLap lap;
    static Document report;
    static JsonNode summary;
    static DrCommandsTest.Run run;

    @BeforeAll
    static void processALapWithControlPoints() throws Exception {
        lap = SimulatedLap.write(dir, 5);
        run = DrCommandsTest.run(
                "process",
                lap.capture().toString(),
                "--out",
                dir.resolve("out").toString(),
                "--report",
                dir.resolve("report.html").toString(),
                "--map",
                "stadium",
                "--k",
                "0.55",
                "--control-point",
                "0:40,20",
                "--control-point",
                "200:99,93.6");
        assertThat(run.code()).as(run.err()).isZero();
        report = Jsoup.parse(dir.resolve("report.html").toFile(), "UTF-8");
        summary = JSON.readTree(dir.resolve("out/summary.json").toFile())
                .path("sessions")
                .get(0);
    }

    static double value(String id) {
        Element e = report.getElementById(id);
        assertThat(e).as("#" + id).isNotNull();
        assertThat(e.tagName()).isEqualTo("data");
        return Double.parseDouble(e.attr("value"));
    }

    @Test
    void everySectionIsThere() {
        for (String id : List.of("summary", "trajectory", "matching", "reassembly", "steps", "heading", "parameters")) {
            Element s = report.getElementById(id);
            assertThat(s).as("section #" + id).isNotNull();
            assertThat(s.tagName()).isEqualTo("section");
            assertThat(s.selectFirst("h2")).as("heading of #" + id).isNotNull();
        }
        assertThat(report.getElementById("listener"))
                .as("no listener capture given")
                .isNull();
        assertThat(report.getElementById("netmotes")).isNotNull();
        assertThat(report.select("figure")).hasSize(5);
        assertThat(report.select("figure > figcaption")).hasSize(5);
        var ids = report.select("[id]").eachAttr("id");
        assertThat(ids).doesNotHaveDuplicates();
        assertThat(report.title()).isEqualTo("Field-test report: NavMote 0x8001, session 1");
        assertThat(report.selectFirst("html").attr("lang")).isEqualTo("en");
    }

    @Test
    void imagesAreEmbeddedPngsThatDecodeAtTwiceTheirShownSize() throws Exception {
        var imgs = report.select("img");
        assertThat(imgs).hasSize(5);
        for (Element img : imgs) {
            String src = img.attr("src");
            assertThat(src).startsWith("data:image/png;base64,");
            byte[] png = Base64.getDecoder().decode(src.substring(src.indexOf(',') + 1));
            assertThat(png).startsWith(0x89, 'P', 'N', 'G');
            BufferedImage b = ImageIO.read(new ByteArrayInputStream(png));
            assertThat(b).as(img.id()).isNotNull();
            assertThat(b.getWidth()).isEqualTo(2 * Integer.parseInt(img.attr("width")));
            assertThat(b.getHeight()).isEqualTo(2 * Integer.parseInt(img.attr("height")));
            assertThat(img.attr("alt")).isNotBlank();
        }
    }

    @Test
    void nothingIsFetchedAndNoScriptRuns() {
        assertThat(report.select("script, link, iframe, object, embed, base, video, audio, source"))
                .isEmpty();
        for (Element e : report.select("[src], [href]")) {
            String url = e.hasAttr("src") ? e.attr("src") : e.attr("href");
            assertThat(url)
                    .as(e.outerHtml().substring(0, Math.min(80, e.outerHtml().length())))
                    .matches("(data:image/png;base64,.*|#[a-z0-9-]+)");
        }
        String css = report.select("style").html();
        assertThat(css).doesNotContain("url(").doesNotContain("@import");
        report.getAllElements()
                .forEach(e -> e.attributes()
                        .forEach(a -> assertThat(a.getKey())
                                .as("event handler on " + e.tagName())
                                .doesNotStartWith("on")));
    }

    @Test
    void everyNumberCarriesItsUnit() {
        var data = report.select("data");
        assertThat(data).hasSizeGreaterThan(60);
        for (Element d : data) {
            Double.parseDouble(d.attr("value"));
            if (!d.hasClass("unitless")) {
                assertThat(d.wholeText()).as(d.outerHtml()).matches("[\u2212\\d][\\d.\u2009]*\u00a0\\S.*");
            }
        }
        // dimensionless: K and the compass scale factors and cross term only
        assertThat(report.select("data.unitless").eachAttr("id"))
                .allMatch(id -> id.isEmpty()
                        || List.of("k", "fit-k", "xsf", "ysf", "xy").contains(id));
    }

    @Test
    void theNumbersAreSummaryJsons() {
        JsonNode ra = summary.path("reassembly");
        assertThat(value("lines-expected")).isEqualTo(ra.path("expected").asDouble());
        assertThat(value("lines-received")).isEqualTo(ra.path("received").asDouble());
        assertThat(value("lines-missing")).isEqualTo(ra.path("missing").asDouble());
        assertThat(value("copies")).isEqualTo(ra.path("copies").asDouble());
        assertThat(value("duplicates")).isEqualTo(ra.path("duplicates").asDouble());
        assertThat(value("conflicts")).isEqualTo(ra.path("conflicts").size());
        assertThat(value("implausible")).isEqualTo(ra.path("implausible").asDouble());
        StringBuilder ranges = new StringBuilder();
        for (JsonNode r : ra.path("missing_ranges")) {
            ranges.append(ranges.length() == 0 ? "" : ", ")
                    .append(
                            r.get(0).asLong() == r.get(1).asLong()
                                    ? r.get(0).asText()
                                    : r.get(0).asText() + "\u2013" + r.get(1).asText());
        }
        assertThat(ra.path("missing_ranges").size()).isPositive();
        assertThat(report.getElementById("missing-ranges").text()).isEqualTo(ranges.toString());
        assertThat(value("distance")).isEqualTo(summary.path("distance_m").asDouble());
        assertThat(value("steps-total"))
                .isEqualTo(summary.path("steps").path("total").asDouble());
        assertThat(value("steps-received"))
                .isEqualTo(summary.path("steps").path("received").asDouble());
        assertThat(value("steps-interpolated"))
                .isEqualTo(summary.path("steps").path("interpolated").asDouble());
        assertThat(value("candidates"))
                .isEqualTo(summary.path("steps").path("candidate_extrema").asDouble());
        summary.path("steps")
                .path("rejected_extrema")
                .fields()
                .forEachRemaining(e -> assertThat(value("rejected-" + e.getKey()))
                        .isEqualTo(e.getValue().asDouble()));
        assertThat(value("start-east"))
                .isEqualTo(summary.path("start").path("east_m").asDouble());
        assertThat(value("end-north"))
                .isEqualTo(summary.path("end").path("north_m").asDouble());
        JsonNode fit = summary.path("fit");
        assertThat(value("fit-k")).isEqualTo(fit.path("k").asDouble());
        assertThat(value("k")).isEqualTo(fit.path("k").asDouble());
        assertThat(value("fit-rotation")).isEqualTo(fit.path("rotation_deg").asDouble());
        assertThat(value("fit-residual-rms"))
                .isEqualTo(fit.path("residual_rms_m").asDouble());
        JsonNode cal = summary.path("calibration");
        assertThat(value("xoff")).isEqualTo(cal.path("xoff").asDouble());
        assertThat(value("ysf")).isEqualTo(cal.path("ysf").asDouble());
        assertThat(report.getElementById("heading").text())
                .contains(cal.path("note").asText());
        assertThat(report.select("#summary aside.warnings")).isEmpty();
    }

    @Test
    void theIdentityNamesTheCaptureByItsDigestAndTheSoftwareByItsVersion() throws Exception {
        String sha = HexFormat.of()
                .formatHex(MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(lap.capture())));
        String header = report.selectFirst("header").text();
        assertThat(header)
                .contains("NavMote 0x8001 · session 1")
                .contains(lap.capture().toString())
                .contains(sha)
                .contains("NetConsole " + Version.number())
                .contains("process " + lap.capture() + " --out");
        assertThat(Version.number()).matches("\\d+\\.\\d+\\.\\d+.*");
        assertThat(report.getElementById("lines-sha256").text()).matches("[0-9a-f]{64}");
        // a raw capture is timed as the GUI's replay times it (57600 baud back from the file's time): the session
        // header's start on the network clock, by the telemetry
        assertThat(header).contains("session header on the network clock, offset from telemetry");
        assertThat(report.selectFirst("header time").attr("datetime")).isNotBlank();
    }

    @Test
    void thePerNetMoteTableCountsTheExfilOriginsOfTheCapture() throws Exception {
        Map<Integer, Long> copies = new HashMap<>();
        PacketInput.read(lap.capture(), p -> {
            if (p.message() instanceof Message.Exfil e) {
                copies.merge(e.origin(), 1L, Long::sum);
            }
        });
        var rows = report.select("#netmotes tbody tr");
        assertThat(rows).hasSize(copies.size());
        assertThat(copies.size()).isGreaterThan(1);
        long linesSum = 0;
        for (Element r : rows) {
            var cells = r.select("td");
            int netMote = Integer.parseInt(cells.get(0).text());
            assertThat(Long.parseLong(cells.get(1).selectFirst("data").attr("value")))
                    .as("copies from " + netMote)
                    .isEqualTo(copies.get(netMote));
            long lines = Long.parseLong(cells.get(2).selectFirst("data").attr("value"));
            long repeats = Long.parseLong(cells.get(3).selectFirst("data").attr("value"));
            assertThat(lines + repeats).isEqualTo(copies.get(netMote));
            linesSum += lines;
        }
        // every line received came from some NetMote; lines two NetMotes stored count under both
        assertThat(linesSum).isGreaterThanOrEqualTo((long) value("lines-received"));
        assertThat(report.selectFirst("#netmotes tfoot").select("data").first().attr("value"))
                .isEqualTo(Long.toString((long) value("copies")));
    }

    @Test
    void aClosedLoopReportsSummaryJsonsMisclosureAndAReportAloneNeedsNoOut() throws Exception {
        Path html = dir.resolve("closed.html");
        var r = DrCommandsTest.run(
                "process",
                lap.capture().toString(),
                "--out",
                dir.resolve("closed").toString(),
                "--report",
                html.toString(),
                "--close-loop");
        assertThat(r.code()).as(r.err()).isZero();
        Document d = Jsoup.parse(html.toFile(), "UTF-8");
        JsonNode lc = JSON.readTree(dir.resolve("closed/summary.json").toFile())
                .path("sessions")
                .get(0)
                .path("loop_closure");
        assertThat(Double.parseDouble(d.getElementById("loop-misclosure").attr("value")))
                .isEqualTo(lc.path("misclosure_m").asDouble());
        assertThat(Double.parseDouble(d.getElementById("loop-pct").attr("value")))
                .isCloseTo(lc.path("misclosure_pct").asDouble(), within(1e-9));
        assertThat(d.getElementById("fit-rms")).as("no control points").isNull();
        assertThat(d.getElementById("summary").text()).contains("no map");

        Path alone = dir.resolve("alone");
        Files.createDirectories(alone);
        r = DrCommandsTest.run(
                "process",
                lap.capture().toString(),
                "--report",
                alone.resolve("r.html").toString());
        assertThat(r.code()).as(r.err()).isZero();
        try (var files = Files.list(alone)) {
            assertThat(files.map(p -> p.getFileName().toString()).toList()).containsExactly("r.html");
        }
    }

    @Test
    void aReportThatCannotBeWrittenIsOneLineAndTheWriteFailureExitLeavingNothing() throws Exception {
        // the exit code of every other output that cannot be written (README, exit status)
        Path missing = dir.resolve("no-such-folder/r.html");
        var r = DrCommandsTest.run("process", lap.capture().toString(), "--report", missing.toString());
        assertThat(r.code()).isEqualTo(org.netconsole.link.cli.Cli.EXIT_WRITE_FAILED);
        assertThat(r.err().strip()).isEqualTo("process: --report: cannot write " + missing + ": no such folder");
        Path folder = dir.resolve("is-a-folder.html");
        Files.createDirectories(folder.resolve("inside"));
        r = DrCommandsTest.run("process", lap.capture().toString(), "--report", folder.toString());
        assertThat(r.code()).isEqualTo(org.netconsole.link.cli.Cli.EXIT_WRITE_FAILED);
        assertThat(r.err().strip())
                .startsWith("process: --report: cannot write " + folder)
                .doesNotContain("\n");
        assertThat(folder.resolve("inside")).isDirectory();
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).noneMatch(n -> n.endsWith(".tmp"));
        }
        r = DrCommandsTest.run(
                "process",
                lap.capture().toString(),
                "--report",
                dir.resolve("x.html").toString(),
                "--map",
                "no-such-map");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip()).startsWith("process: --map: ").doesNotContain("\n");
        assertThat(dir.resolve("x.html")).doesNotExist();
        r = DrCommandsTest.run("process", lap.capture().toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip()).isEqualTo("process: nothing to write: give --out DIR, --report FILE.html or both");
    }

    @Test
    void aReportIsAboutOneSession() throws Exception {
        var two = org.netconsole.sim.FieldTest.run(
                org.netconsole.sim.ScenarioSpec.straight(20).withNavMote(0x8001, 2),
                8,
                org.netconsole.sim.LossProfile.CLEAN,
                org.netconsole.core.wire.Dialect.TINYOS1);
        Path second = dir.resolve("second.uart");
        Files.write(second, two.relayCapture());
        var r = DrCommandsTest.run(
                "process",
                lap.capture().toString(),
                second.toString(),
                "--report",
                dir.resolve("two.html").toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip()).contains("choose one with --session").doesNotContain("\n");
    }

    @Test
    void theListenerComparisonIsTheListenersCompare() throws Exception {
        Path[] harsh = ReportFixture.harshLapWithListener(dir);
        Path html = dir.resolve("listener.html");
        var r = DrCommandsTest.run(
                "process", harsh[0].toString(), "--report", html.toString(), "--listener", harsh[1].toString());
        assertThat(r.code()).as(r.err()).isZero();
        Document d = Jsoup.parse(html.toFile(), "UTF-8");
        var c = org.netconsole.link.compare.Compare.standard()
                .run(harsh[1], harsh[0])
                .sessions()
                .get(0);
        assertThat(c.missingCount()).as("harsh losses lose downloaded lines").isPositive();
        assertThat(d.getElementById("listener")).isNotNull();
        assertThat(d.select("nav a[href=#listener]")).hasSize(1);
        assertThat(Double.parseDouble(d.getElementById("cmp-downloaded").attr("value")))
                .isEqualTo(c.downloaded());
        assertThat(Double.parseDouble(d.getElementById("cmp-received").attr("value")))
                .isEqualTo(c.received());
        assertThat(Double.parseDouble(d.getElementById("cmp-missing").attr("value")))
                .isEqualTo(c.missingCount());
        assertThat(Double.parseDouble(d.getElementById("cmp-duplicates").attr("value")))
                .isEqualTo(c.duplicates().size());
        assertThat(Double.parseDouble(d.getElementById("cmp-mismatched").attr("value")))
                .isEqualTo(c.mismatched().size());
        assertThat(d.select("#listener table").get(1).select("tbody tr"))
                .hasSize(c.byNetMote().size());
        // the relay side of the compare is the reassembly's: the same lines received
        assertThat(c.received()).isEqualTo((long)
                Double.parseDouble(d.getElementById("lines-received").attr("value")));

        r = DrCommandsTest.run(
                "process", harsh[0].toString(), "--report", html.toString(), "--listener", harsh[0].toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip())
                .startsWith("process: --listener: ")
                .contains("is this the RelayMote recording?")
                .doesNotContain("\n");
        r = DrCommandsTest.run(
                "process",
                harsh[0].toString(),
                "--out",
                dir.resolve("o").toString(),
                "--listener",
                harsh[1].toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err().strip()).startsWith("process: --listener: ").contains("give --report");
    }

    @Test
    void theMagneticDisturbancesAreSummaryJsonsAndTheFiguresShadeThem() throws Exception {
        Path steel = ReportFixture.buildingPastSteel(dir);
        Path html = dir.resolve("steel.html");
        var r = DrCommandsTest.run(
                "process",
                steel.toString(),
                "--out",
                dir.resolve("steel").toString(),
                "--report",
                html.toString(),
                "--map",
                "building");
        assertThat(r.code()).as(r.err()).isZero();
        Document d = Jsoup.parse(html.toFile(), "UTF-8");
        JsonNode md = JSON.readTree(dir.resolve("steel/summary.json").toFile())
                .path("sessions")
                .get(0)
                .path("magnetic_disturbances");
        assertThat(md.path("spans").size()).as("the steel disturbs the walk").isPositive();
        assertThat(Double.parseDouble(d.getElementById("dist-judged").attr("value")))
                .isEqualTo(md.path("judged_steps").asDouble());
        assertThat(Double.parseDouble(d.getElementById("dist-steps").attr("value")))
                .isEqualTo(md.path("disturbed_steps").asDouble());
        assertThat(Double.parseDouble(d.getElementById("dist-bridged").attr("value")))
                .isEqualTo(md.path("bridged_steps").asDouble());
        var rows = d.select("#disturbance-spans tbody tr");
        assertThat(rows).hasSize(md.path("spans").size());
        for (int i = 0; i < rows.size(); i++) {
            JsonNode span = md.path("spans").get(i);
            var cells = rows.get(i).select("data");
            assertThat(Double.parseDouble(cells.get(0).attr("value")))
                    .isCloseTo(span.path("from_s").asDouble(), within(5e-4));
            assertThat(Double.parseDouble(cells.get(2).attr("value")))
                    .isEqualTo(span.path("steps").asDouble());
            assertThat(rows.get(i).text()).contains(span.path("bridged").asBoolean() ? "bridged" : "compass kept");
        }
        assertThat(d.select("#trajectory .legend").text()).contains("magnetically disturbed");
        assertThat(d.select("#heading figcaption").first().text()).contains("Shaded: the magnetically disturbed");
        // the figures draw them: the shading's light raspberry on the heading plot, the bridged steps' dots on the walk
        assertThat(pixels(d, "fig-heading", ProcessReportTest::shading))
                .as("shaded heading plot")
                .isGreaterThan(20_000);
        assertThat(pixels(d, "fig-trajectory", ProcessReportTest::raspberry))
                .as("bridged steps")
                .isGreaterThan(100);
        // and a clean walk says so, with nothing shaded
        assertThat(report.getElementById("disturbances").text()).contains("No step's field departed");
        assertThat(report.select("#heading figcaption").first().text()).doesNotContain("Shaded");
        assertThat(pixels(report, "fig-heading", ProcessReportTest::shading)).isZero();
        assertThat(pixels(report, "fig-trajectory", ProcessReportTest::raspberry))
                .as("antialiased edges only")
                .isLessThan(20);
    }

    /** Pixels of the embedded image {@code id} whose colour passes {@code test}. */
    static int pixels(Document d, String id, java.util.function.IntPredicate test) throws Exception {
        String src = d.getElementById(id).attr("src");
        BufferedImage b =
                ImageIO.read(new ByteArrayInputStream(Base64.getDecoder().decode(src.substring(src.indexOf(',') + 1))));
        int n = 0;
        for (int y = 0; y < b.getHeight(); y++) {
            for (int x = 0; x < b.getWidth(); x++) {
                n += test.test(b.getRGB(x, y)) ? 1 : 0;
            }
        }
        return n;
    }

    /** The disturbance hue (Palette.disturbed, 0xC2185B) lightly over the plot's background. */
    private static boolean shading(int rgb) {
        int r = rgb >> 16 & 0xFF;
        int g = rgb >> 8 & 0xFF;
        int b = rgb & 0xFF;
        return r > 225 && r - g >= 18 && b - g >= 5 && r > b;
    }

    /** The disturbance hue itself, as the bridged steps are drawn. */
    private static boolean raspberry(int rgb) {
        int r = rgb >> 16 & 0xFF;
        int g = rgb >> 8 & 0xFF;
        int b = rgb & 0xFF;
        return r > 160 && g < 70 && b > 60 && b < 130;
    }

    @Test
    void textFromTheInputsIsEscaped() throws Exception {
        Path odd = dir.resolve("<b>&\"'odd.uart");
        Files.copy(lap.capture(), odd);
        Path html = dir.resolve("odd.html");
        var r = DrCommandsTest.run("process", odd.toString(), "--report", html.toString());
        assertThat(r.code()).as(r.err()).isZero();
        Document d = Jsoup.parse(html.toFile(), "UTF-8");
        assertThat(d.select("header b")).isEmpty();
        assertThat(d.selectFirst("header").text()).contains("<b>&\"'odd.uart");
        assertThat(Files.readString(html)).contains("&lt;b&gt;&amp;&quot;&#39;odd.uart");
    }
}
