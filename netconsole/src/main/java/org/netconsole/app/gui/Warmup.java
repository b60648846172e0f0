package org.netconsole.app.gui;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.StringReader;
import javax.swing.text.html.HTMLEditorKit;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.IntervalMarker;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.data.xy.DefaultXYDataset;

/**
 * Loads and runs once, on a background thread, the code whose first use is slow: JFreeChart's
 * drawing (the Plots tab) and Swing's HTML parser with its DTD (the HTML labels of the knob panel).
 * Otherwise the first Plots paint and the first session shown would each hold the EDT for well
 * over 100 ms in a fresh JVM. Draws into an image: no component is touched.
 */
final class Warmup {
    private Warmup() {}

    /** Runs on a daemon thread of its own; returns at once. */
    static void start() {
        Thread t = new Thread(Warmup::run, "warm-up");
        t.setDaemon(true);
        t.setPriority(Thread.MIN_PRIORITY);
        t.start();
    }

    private static void run() {
        try {
            new HTMLEditorKit()
                    .read(
                            new StringReader("<html><b>warm</b> up</html>"),
                            new HTMLEditorKit().createDefaultDocument(),
                            0);
            DefaultXYDataset d = new DefaultXYDataset();
            double[][] xy = new double[2][500];
            for (int i = 0; i < 500; i++) {
                xy[0][i] = i;
                xy[1][i] = Math.sin(i / 10.0);
            }
            d.addSeries("a", xy);
            // the kinds of plot, renderer, marker and title the Plots tab draws
            CombinedDomainXYPlot combined = new CombinedDomainXYPlot(new NumberAxis("t"));
            for (int i = 0; i < 3; i++) {
                XYPlot p = new XYPlot(d, null, new NumberAxis("v"), new XYLineAndShapeRenderer(true, true));
                p.addDomainMarker(new ValueMarker(100));
                p.addDomainMarker(new IntervalMarker(200, 250));
                combined.add(p);
            }
            JFreeChart time = new JFreeChart(null, JFreeChart.DEFAULT_TITLE_FONT, combined, true);
            time.getLegend().setPosition(RectangleEdge.TOP);
            XYPlot hxHy = new XYPlot(d, new NumberAxis("x"), new NumberAxis("y"), new XYLineAndShapeRenderer());
            hxHy.setOrientation(PlotOrientation.VERTICAL);
            JFreeChart field = new JFreeChart("warm-up", JFreeChart.DEFAULT_TITLE_FONT, hxHy, true);
            BufferedImage img = new BufferedImage(800, 600, BufferedImage.TYPE_INT_ARGB);
            for (int i = 0; i < 3; i++) {
                for (JFreeChart chart : new JFreeChart[] {time, field}) {
                    Graphics2D g = img.createGraphics();
                    chart.draw(g, new java.awt.geom.Rectangle2D.Double(0, 0, 800, 600));
                    g.dispose();
                }
            }
        } catch (Exception | LinkageError e) {
            // only a head start: the real use will load what is missing
        }
    }
}
