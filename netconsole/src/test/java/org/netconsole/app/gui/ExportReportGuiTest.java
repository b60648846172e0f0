package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.netconsole.app.gui.GuiTestSupport.await;
import static org.netconsole.app.gui.GuiTestSupport.onEdt;

import java.awt.Component;
import java.awt.Container;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.util.HexFormat;
import javax.swing.JLabel;
import javax.swing.JMenuItem;
import org.jsoup.Jsoup;
import org.jsoup.nodes.Document;
import org.junit.jupiter.api.Test;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.replay.ReplaySource;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.sim.FieldTest;
import org.netconsole.sim.LossProfile;
import org.netconsole.sim.ScenarioSpec;

/**
 * File > Export report: the report of the session on screen, as the operator left it (knobs, loop closed,
 * control point, map), written in a background task; its numbers are the window's.
 */
class ExportReportGuiTest extends WindowTest {

    @Test
    void theReportIsTheSessionAsShown() throws Exception {
        Path capture = dir.resolve("lap.uart");
        Path listener = dir.resolve("listener.uart");
        var sim = FieldTest.run(ScenarioSpec.track(1), 4, LossProfile.FIELD, Dialect.TINYOS1);
        Files.write(capture, sim.relayCapture());
        Files.write(listener, sim.listenerCapture());
        // the Listener's compare report, as Data > Open compare report... shows it
        var compare = org.netconsole.app.io.CompareReportJson.report(new com.fasterxml.jackson.databind.ObjectMapper()
                .readTree(org.netconsole.link.compare.ReportJson.toJson(
                        org.netconsole.link.compare.Compare.standard().run(listener, capture))));
        w = GuiTestSupport.open(dir, "report", false);
        onEdt(() -> {
            w.openCapture(capture);
            return null;
        });
        await("the replay", () -> w.controller().sourceInfo().replay() != null, 20);
        onEdt(() -> {
            w.controller().sourceInfo().replay().setSpeed(ReplaySource.FULL_SPEED);
            return null;
        });
        await(
                "the session reconstructed",
                () -> w.controller().sourceInfo().replay().atEnd()
                        && w.analysis() != null
                        && w.analysis().prepared().lines().size()
                                == w.snapshot().sessions().get(0).received(),
                30);
        onEdt(() -> {
            w.document().chooseMap("stadium");
            w.dataView().compareReport().show(compare);
            w.setLoopClosed(true);
            var t = w.trajectoryView().trajectory();
            int i = t.count() / 2;
            w.document().addControlPoint(ControlPoint.at(t.timeS()[i], t.east()[i] + 1.5, t.north()[i]));
            return null;
        });
        await("the map", () -> w.trajectoryView().map() != null, 20);
        JMenuItem item = onEdt(() -> (JMenuItem) find(w.getJMenuBar(), "exportReportItem"));
        assertThat(onEdt(item::isEnabled)).isTrue();
        assertThat(onEdt(item::getText)).isEqualTo("Field-test report (.html)...");

        Path html = dir.resolve("report.html");
        double[] shown = onEdt(() -> {
            w.exportReport(html);
            var t = w.trajectoryView().trajectory();
            return new double[] {
                t.distanceM(),
                t.count(),
                w.trajectoryView().loopMark().misclosureM(),
                w.trajectoryView().residualsM()[0],
                w.document().knobs().k()
            };
        });
        JLabel message = onEdt(() -> (JLabel) find(w, "status.message"));
        await("the report written", () -> message.getText().startsWith("exported " + html), 60);

        Document d = Jsoup.parse(html.toFile(), "UTF-8");
        assertThat(Double.parseDouble(d.getElementById("distance").attr("value")))
                .isEqualTo(shown[0]);
        assertThat(Double.parseDouble(d.getElementById("steps-total").attr("value")))
                .isEqualTo(shown[1]);
        assertThat(Double.parseDouble(d.getElementById("loop-misclosure").attr("value")))
                .isEqualTo(shown[2]);
        assertThat(Double.parseDouble(d.getElementById("fit-residual-rms").attr("value")))
                .isEqualTo(shown[3]);
        assertThat(Double.parseDouble(d.getElementById("k").attr("value"))).isEqualTo(shown[4]);
        // the residual cell (the row's north may read 80.00 m, which holds "0.00 m" too)
        assertThat(d.select("#matching tbody tr").last().select("td").last().text())
                .isEqualTo("1.50 m");
        String sha =
                HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(capture)));
        String header = d.selectFirst("header").text();
        assertThat(header)
                .contains(capture.toString())
                .contains(sha)
                .contains("NetConsole GUI, File > Export report")
                .contains("session header on the network clock");
        assertThat(d.getElementById("summary").text()).contains("Closed walk over Stadium");
        assertThat(d.select("img")).hasSize(5);
        assertThat(d.select("#netmotes tbody tr")).hasSizeGreaterThan(3);
        var cs = compare.sessions().get(0);
        assertThat(Double.parseDouble(d.getElementById("cmp-downloaded").attr("value")))
                .isEqualTo(cs.downloaded());
        assertThat(Double.parseDouble(d.getElementById("cmp-missing").attr("value")))
                .isEqualTo(cs.missingCount());

        // the command line's report of the same capture names the same session the same way
        Path cli = dir.resolve("cli.html");
        assertThat(org.netconsole.app.Main.run(
                        "process", capture.toString(), "--report", cli.toString(), "--listener", listener.toString()))
                .isZero();
        Document c = Jsoup.parse(cli.toFile(), "UTF-8");
        // the session's start on the same basis; the two reads of a capture without timestamps may place it a
        // fraction of a second apart, which the whole seconds shown can round either way
        assertThat(java.time.Instant.parse(c.selectFirst("header time").attr("datetime")))
                .isCloseTo(
                        java.time.Instant.parse(d.selectFirst("header time").attr("datetime")),
                        org.assertj.core.api.Assertions.within(1, java.time.temporal.ChronoUnit.SECONDS));
        assertThat(c.getElementById("lines-sha256").text())
                .isEqualTo(d.getElementById("lines-sha256").text());
        assertThat(c.select("#netmotes").text()).isEqualTo(d.select("#netmotes").text());
        assertThat(c.select("#reassembly table.kv").text())
                .isEqualTo(d.select("#reassembly table.kv").text());
        assertThat(c.select("#listener table").text())
                .isEqualTo(d.select("#listener table").text());
        assertThat(c.select("#disturbances").text())
                .isEqualTo(d.select("#disturbances").text())
                .contains("Steps judged");

        // a report that cannot be written says so, and leaves nothing
        Path nowhere = dir.resolve("missing/report.html");
        onEdt(() -> {
            w.exportReport(nowhere);
            return null;
        });
        await("the failure shown", () -> message.getText().startsWith("export failed: "), 30);
        assertThat(nowhere).doesNotExist();
    }

    static Component find(Container c, String name) {
        if (name.equals(c.getName())) {
            return c;
        }
        Component[] kids = c instanceof javax.swing.JMenu m ? m.getMenuComponents() : c.getComponents();
        for (Component k : kids) {
            if (name.equals(k.getName())) {
                return k;
            }
            if (k instanceof Container kc) {
                Component f = find(kc, name);
                if (f != null) {
                    return f;
                }
            }
        }
        return null;
    }
}
