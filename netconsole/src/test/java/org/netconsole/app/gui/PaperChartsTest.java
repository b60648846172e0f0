package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Font;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import org.jfree.chart.ChartRenderingInfo;
import org.jfree.chart.plot.XYPlot;
import org.junit.jupiter.api.Test;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.app.session.SessionAnalysisTest;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.toolkit.Palette;

/** The Hx-Hy figure (the paper's Fig. 13) drawn to an image, as the report and the Plots tab draw it. */
class PaperChartsTest {
    @Test
    void theFittedCircleIsDrawnOverTheFieldSamples() throws Exception {
        SessionAnalysisTest.feedTheDemo();
        SessionAnalysis a = SessionAnalysis.prepare(
                SessionAnalysisTest.messages,
                SessionAnalysisTest.demo.sessions().get(0).key(),
                DetectorSettings.DEFAULTS,
                p -> {},
                () -> false);
        PaperCharts charts = new PaperCharts();
        charts.setStyle(Palette.LIGHT, new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        PaperCharts.Circle circle = charts.setTrajectory(
                a.compute(a.defaults()),
                a.prepared().table().stops(),
                a.prepared().horizontalField(),
                a.calibration(a.defaults()));
        ChartRenderingInfo info = new ChartRenderingInfo();
        BufferedImage img = charts.fieldChart().createBufferedImage(500, 500, info);
        Rectangle2D area = info.getPlotInfo().getDataArea();
        XYPlot plot = (XYPlot) charts.fieldChart().getPlot();
        Color line = Palette.LIGHT.maxima();
        // the demo's samples lie in a band around the circle: drawn under them, the line shows only in the gaps
        int onTop = 0;
        int n = 180;
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * i / n;
            int x = (int) Math.round(
                    plot.getDomainAxis().valueToJava2D(circle.radius() * Math.cos(t), area, plot.getDomainAxisEdge()));
            int y = (int) Math.round(
                    plot.getRangeAxis().valueToJava2D(circle.radius() * Math.sin(t), area, plot.getRangeAxisEdge()));
            if (near(img, x, y, line)) {
                onTop++;
            }
        }
        assertThat(onTop).as("circle points where the line's colour shows").isGreaterThan(n * 9 / 10);
    }

    /** The line's colour within a pixel of (x, y), allowing for antialiasing. */
    private static boolean near(BufferedImage img, int x, int y, Color c) {
        for (int dx = -1; dx <= 1; dx++) {
            for (int dy = -1; dy <= 1; dy++) {
                Color p = new Color(img.getRGB(x + dx, y + dy));
                if (Math.abs(p.getRed() - c.getRed())
                                + Math.abs(p.getGreen() - c.getGreen())
                                + Math.abs(p.getBlue() - c.getBlue())
                        < 60) {
                    return true;
                }
            }
        }
        return false;
    }
}
