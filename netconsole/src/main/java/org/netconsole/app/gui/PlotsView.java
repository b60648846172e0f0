package org.netconsole.app.gui;

import java.awt.BasicStroke;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Font;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.DoubleConsumer;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import org.jfree.chart.ChartMouseEvent;
import org.jfree.chart.ChartMouseListener;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.IntervalMarker;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.title.LegendTitle;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.data.xy.DefaultXYDataset;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.app.session.SessionAnalysis;

/**
 * Plots tab, in the paper's vocabulary: filtered vertical acceleration with accepted and rejected
 * extrema (Figs. 9-10), heading over time (Fig. 12, magnetically disturbed stretches shaded, bridged
 * headings in the disturbance hue) and step length with stops as notches
 * (Figs. 11, 16) on one shared, zoomable time axis with a linked cursor; and the Hx-Hy scatter
 * before and after static calibration with the fitted circle (Fig. 13). EDT only.
 */
public final class PlotsView extends JPanel {
    /** The time plots open on this many seconds of walking: a few dozen steps, as in Figs. 9-10. */
    static final double FIRST_WINDOW_S = 30;
    /** The "all extrema" line is drawn only when neighbouring extrema are at least this far apart. */
    private static final double LINE_MIN_PX_PER_EXTREMUM = 2;

    private final DefaultXYDataset az = new DefaultXYDataset();
    private final DefaultXYDataset heading = new DefaultXYDataset();
    private final DefaultXYDataset steps = new DefaultXYDataset();
    private final DefaultXYDataset field = new DefaultXYDataset();
    private final XYPlot azPlot;
    private final XYPlot headingPlot;
    private final XYPlot stepPlot;
    private final XYPlot fieldPlot;
    private final CombinedDomainXYPlot timePlots;
    private final JFreeChart timeChart;
    private final JFreeChart fieldChart;
    private final ChartPanel timePanel;
    private final ChartPanel fieldPanel;
    private static final String HINT = "click: time cursor · drag right: zoom in · drag left: whole session · wheel: zoom";
    private final JLabel readout = new JLabel(HINT);
    private final JLabel fieldNote = new JLabel(" ");
    private final List<ValueMarker> cursors = new ArrayList<>();
    private DoubleConsumer cursorListener = t -> { };
    private Palette palette = Palette.LIGHT;
    private SessionAnalysis analysis;
    /** Times of all extrema (s, ascending), to count how many the visible window holds. */
    private double[] extremaTimes = new double[0];
    /** The window {@link #showFirstSteps} set last, to tell it from the operator's own zoom. */
    private org.jfree.data.Range firstWindow;

    public PlotsView() {
        super(new BorderLayout());
        NumberAxis time = new NumberAxis("time since session start (s)");
        timePlots = new CombinedDomainXYPlot(time);
        timePlots.setGap(8);
        azPlot = plot(az, "a_z filtered (m/s²)");
        headingPlot = plot(heading, "heading (° from N)");
        ((NumberAxis) headingPlot.getRangeAxis()).setRange(0, 360);
        ((NumberAxis) headingPlot.getRangeAxis()).setTickUnit(new NumberTickUnit(90));
        stepPlot = plot(steps, "step length (m)");
        ((NumberAxis) stepPlot.getRangeAxis()).setAutoRangeIncludesZero(true); // the stop notches go to 0
        ((NumberAxis) stepPlot.getRangeAxis()).setNumberFormatOverride(new java.text.DecimalFormat("0.00"));
        ((NumberAxis) azPlot.getRangeAxis()).setNumberFormatOverride(new java.text.DecimalFormat("0.0"));
        timePlots.add(azPlot, 3);
        timePlots.add(headingPlot, 2);
        timePlots.add(stepPlot, 2);
        timeChart = new JFreeChart(null, JFreeChart.DEFAULT_TITLE_FONT, timePlots, true);
        fieldPlot = new XYPlot(field, new NumberAxis("Hx (µT)"), new NumberAxis("Hy (µT)"), new XYLineAndShapeRenderer());
        fieldPlot.setOrientation(PlotOrientation.VERTICAL);
        fieldPlot.setSeriesRenderingOrder(org.jfree.chart.plot.SeriesRenderingOrder.FORWARD);
        fieldChart = new JFreeChart("Hx-Hy before / after calibration", JFreeChart.DEFAULT_TITLE_FONT, fieldPlot, true);
        timePanel = panel(timeChart);
        timePanel.setName("timePlots");
        fieldPanel = panel(fieldChart);
        fieldPanel.setName("fieldPlot");
        for (XYPlot p : new XYPlot[] {azPlot, headingPlot, stepPlot}) {
            ValueMarker m = new ValueMarker(Double.NaN);
            cursors.add(m);
            p.addDomainMarker(m);
        }
        timePanel.addChartMouseListener(new ChartMouseListener() {
            /** Called on the EDT. */
            @Override
            public void chartMouseClicked(ChartMouseEvent e) {
                double t = timeAt(e);
                if (!Double.isNaN(t)) {
                    setCursorTime(t);
                    cursorListener.accept(t);
                }
            }

            /** Called on the EDT. */
            @Override
            public void chartMouseMoved(ChartMouseEvent e) {
                readout.setText(readoutAt(e));
            }
        });
        // time plots take all the height on the left; Hx-Hy keeps a square plot on the right (a
        // circle must look like one), at the top with the calibration note under it
        fieldNote.setName("fieldNote");
        fieldNote.setVerticalAlignment(JLabel.TOP);
        fieldNote.setBorder(BorderFactory.createEmptyBorder(6, 12, 6, 12));
        JPanel grid = new JPanel(new PlotsLayout());
        grid.add(timePanel);
        grid.add(fieldPanel);
        grid.add(fieldNote);
        readout.setBorder(BorderFactory.createEmptyBorder(4, 10, 4, 10));
        readout.setName("plotReadout");

        JButton first = new JButton("First steps");
        first.setName("plotsFirstSteps");
        first.setToolTipText("the first " + (int) FIRST_WINDOW_S + " s of walking after the calibration walk");
        first.addActionListener(e -> showFirstSteps());
        JButton whole = new JButton("Whole session");
        whole.setName("plotsWhole");
        whole.setToolTipText("zoom out to everything received");
        whole.addActionListener(e -> showWholeSession());
        JPanel top = new JPanel(new BorderLayout());
        JPanel buttons = new JPanel(new java.awt.FlowLayout(java.awt.FlowLayout.RIGHT, 6, 2));
        buttons.add(first);
        buttons.add(whole);
        top.add(readout, BorderLayout.CENTER);
        top.add(buttons, BorderLayout.EAST);
        add(top, BorderLayout.NORTH);
        add(grid, BorderLayout.CENTER);
        // a zoom re-fits each value axis to what is visible (a_z of a few steps, not of the whole
        // session), and the line through all extrema is only readable when steps span many pixels
        timePlots.getDomainAxis().addChangeListener(e -> {
            for (XYPlot p : new XYPlot[] {azPlot, headingPlot, stepPlot}) {
                p.configureRangeAxes();
            }
            styleRenderers();
        });
        setPalette(palette);
    }

    private static XYPlot plot(DefaultXYDataset d, String label) {
        NumberAxis y = new NumberAxis(label);
        y.setAutoRangeIncludesZero(false);
        XYPlot p = new XYPlot(d, null, y, new XYLineAndShapeRenderer());
        // later series on top: markers over the thin line, rejected crosses over all
        p.setSeriesRenderingOrder(org.jfree.chart.plot.SeriesRenderingOrder.FORWARD);
        return p;
    }

    private static ChartPanel panel(JFreeChart chart) {
        ChartPanel p = new ChartPanel(chart, false, true, false, true, true);
        p.setMouseWheelEnabled(true);
        p.setMouseZoomable(true);
        p.setMaximumDrawWidth(4000);
        p.setMaximumDrawHeight(3000);
        p.setMinimumDrawWidth(10);
        p.setMinimumDrawHeight(10);
        return p;
    }

    /** Called on the EDT when the user clicks a time on a plot. */
    public void setCursorListener(DoubleConsumer l) {
        cursorListener = l;
    }

    public void setCursorTime(double t) {
        for (ValueMarker m : cursors) {
            m.setValue(t);
        }
    }

    private XYPlot subplotAt(ChartMouseEvent e) {
        var info = timePanel.getChartRenderingInfo().getPlotInfo();
        var pt = timePanel.translateScreenToJava2D(e.getTrigger().getPoint());
        for (int i = 0; i < info.getSubplotCount(); i++) {
            if (info.getSubplotInfo(i).getDataArea().contains(pt)) {
                return (XYPlot) timePlots.getSubplots().get(i);
            }
        }
        return null;
    }

    private double timeAt(ChartMouseEvent e) {
        var info = timePanel.getChartRenderingInfo().getPlotInfo();
        var pt = timePanel.translateScreenToJava2D(e.getTrigger().getPoint());
        Rectangle2D area = info.getDataArea();
        if (!area.contains(pt)) {
            return Double.NaN;
        }
        return timePlots.getDomainAxis().java2DToValue(pt.getX(), area, RectangleEdge.BOTTOM);
    }

    private String readoutAt(ChartMouseEvent e) {
        double t = timeAt(e);
        XYPlot p = subplotAt(e);
        if (Double.isNaN(t) || p == null) {
            return HINT;
        }
        var info = timePanel.getChartRenderingInfo().getPlotInfo();
        int idx = timePlots.getSubplots().indexOf(p);
        Rectangle2D area = info.getSubplotInfo(idx).getDataArea();
        var pt = timePanel.translateScreenToJava2D(e.getTrigger().getPoint());
        double v = p.getRangeAxis().java2DToValue(pt.getY(), area, RectangleEdge.LEFT);
        String unit = p == azPlot ? "m/s²" : p == headingPlot ? "°" : "m";
        String name = p == azPlot ? "a_z" : p == headingPlot ? "heading" : "step length";
        return String.format("t = %.2f s   %s = %.2f %s", t, name, v, unit);
    }

    public void setPalette(Palette p) {
        palette = p;
        for (JFreeChart ch : new JFreeChart[] {timeChart, fieldChart}) {
            ch.setBackgroundPaint(p.background());
            if (ch.getTitle() != null) {
                ch.getTitle().setPaint(p.text());
                ch.getTitle().setFont(getFont().deriveFont(Font.BOLD));
            }
            LegendTitle l = ch.getLegend();
            if (l != null) {
                l.setBackgroundPaint(p.background());
                l.setItemPaint(p.text());
                l.setItemFont(getFont());
            }
        }
        for (XYPlot x : new XYPlot[] {azPlot, headingPlot, stepPlot, fieldPlot}) {
            x.setBackgroundPaint(p.background());
            x.setDomainGridlinePaint(p.grid());
            x.setRangeGridlinePaint(p.grid());
            x.setOutlinePaint(p.grid());
            for (var a : new org.jfree.chart.axis.ValueAxis[] {x.getRangeAxis(), x.getDomainAxis()}) {
                if (a != null) {
                    a.setLabelPaint(p.text());
                    a.setTickLabelPaint(p.textDim());
                    a.setAxisLinePaint(p.grid());
                    a.setLabelFont(getFont());
                    a.setTickLabelFont(getFont().deriveFont(getFont().getSize2D() - 1));
                }
            }
        }
        var da = timePlots.getDomainAxis();
        da.setLabelPaint(p.text());
        da.setTickLabelPaint(p.textDim());
        da.setLabelFont(getFont());
        for (ValueMarker m : cursors) {
            m.setPaint(p.cursor());
            m.setStroke(new BasicStroke(1.5f));
        }
        styleRenderers();
    }

    /**
     * The session's extrema (they do not depend on the knobs). A new session opens on its first
     * steps; the same session grown keeps the operator's zoom (or grows the first window while it
     * is still shorter than {@value #FIRST_WINDOW_S} s).
     */
    public void setAnalysis(SessionAnalysis a) {
        boolean sameSession = analysis != null && a != null && analysis.key().equals(a.key());
        boolean keepZoom = sameSession && (firstWindow == null || !firstWindow.equals(visibleTime()));
        analysis = a;
        for (String k : new String[] {"all extrema", "accepted maxima", "accepted minima", "rejected"}) {
            az.removeSeries(k);
        }
        if (a == null) {
            extremaTimes = new double[0];
            return;
        }
        List<Extremum> c = a.candidates();
        double rate = a.sampleRateHz();
        double[][] all = new double[2][c.size()];
        List<double[]> max = new ArrayList<>();
        List<double[]> min = new ArrayList<>();
        List<double[]> rej = new ArrayList<>();
        for (int i = 0; i < c.size(); i++) {
            Extremum e = c.get(i);
            double t = e.tick() / rate;
            all[0][i] = t;
            all[1][i] = e.az();
            double[] pt = {t, e.az()};
            if (!a.isAccepted(e)) {
                rej.add(pt);
            } else if (e.max()) {
                max.add(pt);
            } else {
                min.add(pt);
            }
        }
        az.addSeries("all extrema", all);
        az.addSeries("accepted maxima", columns(max));
        az.addSeries("accepted minima", columns(min));
        az.addSeries("rejected", columns(rej));
        extremaTimes = all[0];
        styleRenderers();
        if (!keepZoom) {
            showFirstSteps();
        }
    }

    /**
     * Opens the time plots on the first {@value #FIRST_WINDOW_S} s of walking after the calibration
     * walk (or from the first extremum when the session marks none): over a whole session the
     * extrema are a solid band; "Whole session" zooms out to everything.
     */
    public void showFirstSteps() {
        if (analysis == null || extremaTimes.length == 0) {
            return;
        }
        double first = extremaTimes[0];
        double last = extremaTimes[extremaTimes.length - 1];
        double from = analysis.prepared().calibrationSpanS().map(s -> s[1]).orElse(first);
        from = Math.max(first, Math.min(from, last - FIRST_WINDOW_S));
        firstWindow = new org.jfree.data.Range(from, Math.min(last, from + FIRST_WINDOW_S));
        timePlots.getDomainAxis().setRange(firstWindow);
    }

    /** Shows the time plots from {@code fromS} to {@code toS}, seconds since the session start. */
    public void showTime(double fromS, double toS) {
        timePlots.getDomainAxis().setRange(new org.jfree.data.Range(fromS, toS));
    }

    /** Zooms the time plots out to everything received. */
    public void showWholeSession() {
        timePanel.restoreAutoBounds();
    }

    XYPlot azPlotForTest() {
        return azPlot;
    }

    /** The visible time window, seconds since the session start (for tests). */
    public org.jfree.data.Range visibleTime() {
        return timePlots.getDomainAxis().getRange();
    }

    /** True when the visible window is sparse enough for the thin line through all extrema. */
    boolean extremaLineVisible() {
        if (extremaTimes.length < 2) {
            return true;
        }
        org.jfree.data.Range r = timePlots.getDomainAxis().getRange();
        int from = Arrays.binarySearch(extremaTimes, r.getLowerBound());
        int to = Arrays.binarySearch(extremaTimes, r.getUpperBound());
        from = from < 0 ? -from - 1 : from;
        to = to < 0 ? -to - 1 : to;
        int visible = Math.max(1, to - from);
        double width = Math.max(100, timePanel.getWidth() - 80); // minus the range axis
        return width / visible >= LINE_MIN_PX_PER_EXTREMUM;
    }

    /** The knob-dependent plots: heading, step length, calibrated field. */
    public void setTrajectory(Trajectory t, List<Stop> stops, CompassCalibration cal) {
        for (String k : new String[] {"heading", "heading (interpolated)", "heading (bridged)"}) {
            heading.removeSeries(k);
        }
        headingPlot.clearDomainMarkers();
        headingPlot.addDomainMarker(cursors.get(1));
        for (String k : new String[] {"step length", "interpolated"}) {
            steps.removeSeries(k);
        }
        for (String k : new String[] {"before", "after", "fitted circle"}) {
            field.removeSeries(k);
        }
        stepPlot.clearDomainMarkers();
        for (ValueMarker m : cursors.subList(2, 3)) {
            stepPlot.addDomainMarker(m);
        }
        if (t == null || analysis == null) {
            return;
        }
        List<double[]> hr = new ArrayList<>();
        List<double[]> hi = new ArrayList<>();
        List<double[]> hb = new ArrayList<>();
        for (int i = 0; i < t.count(); i++) {
            (t.interpolated()[i] ? hi : t.bridged()[i] ? hb : hr).add(new double[] {t.timeS()[i], t.headingDeg()[i]});
        }
        heading.addSeries("heading", columns(hr));
        heading.addSeries("heading (interpolated)", columns(hi));
        if (!hb.isEmpty()) {
            heading.addSeries("heading (bridged)", columns(hb));
        }
        shadeDisturbances(t);
        // step length with the stops as notches down to 0. A stop starts at its bout's last extremum, which can
        // be a step's maximum while the step's time is its minimum: the notch starts after the bout's last step,
        // so the line drops at once instead of sloping down across the stop. Points are {time, length, rank}:
        // at one time a notch's end comes before a step, the step before a notch's start
        List<double[]> len = new ArrayList<>();
        List<double[]> li = new ArrayList<>();
        for (int i = 0; i < t.count(); i++) {
            len.add(new double[] {t.timeS()[i], t.lengthM()[i], 1});
            if (t.interpolated()[i]) {
                li.add(new double[] {t.timeS()[i], t.lengthM()[i]});
            }
        }
        int next = 0;
        for (Stop stop : stops) {
            while (next < t.count() && t.timeS()[next] < stop.endS()) {
                next++;
            }
            double lastInside = next > 0 ? t.timeS()[next - 1] : Double.NEGATIVE_INFINITY;
            len.add(new double[] {Math.max(stop.startS(), lastInside), 0, 2});
            len.add(new double[] {stop.endS(), 0, 0});
            IntervalMarker im = new IntervalMarker(stop.startS(), stop.endS());
            im.setPaint(Palette.alpha(palette.stop(), 0.18));
            stepPlot.addDomainMarker(im, org.jfree.chart.ui.Layer.BACKGROUND);
        }
        len.sort(java.util.Comparator.<double[]>comparingDouble(pt -> pt[0]).thenComparingDouble(pt -> pt[2]));
        steps.addSeries("step length", columns(len));
        steps.addSeries("interpolated", columns(li));
        double[][] hxy = analysis.prepared().horizontalField();
        int n = hxy[0].length;
        double[][] after = new double[2][n];
        double[] radius = new double[n];
        for (int i = 0; i < n; i++) {
            after[0][i] = cal.x(hxy[0][i], hxy[1][i]);
            after[1][i] = cal.y(hxy[0][i], hxy[1][i]);
            radius[i] = Math.hypot(after[0][i], after[1][i]);
        }
        Arrays.sort(radius);
        double r = n == 0 ? 0 : radius[n / 2];
        double[][] circle = new double[2][181];
        for (int i = 0; i <= 180; i++) {
            circle[0][i] = r * Math.cos(Math.toRadians(2 * i));
            circle[1][i] = r * Math.sin(Math.toRadians(2 * i));
        }
        field.addSeries("before", hxy);
        field.addSeries("after", after);
        field.addSeries("fitted circle", circle);
        double span = 1;
        for (double[] a : new double[][] {hxy[0], hxy[1], after[0], after[1]}) {
            for (double v : a) {
                span = Math.max(span, Math.abs(v));
            }
        }
        span *= 1.1;
        fieldPlot.getDomainAxis().setRange(-span, span);
        fieldPlot.getRangeAxis().setRange(-span, span);
        fieldNote.setText(String.format("<html>%s<br>offsets Xoff %.1f µT, Yoff %.1f µT<br>"
                + "circle radius %.1f µT (median of %d samples)</html>", analysis.calibrationNote(),
                cal.xoff(), cal.yoff(), r, n));
        styleRenderers();
    }

    /**
     * The magnetically disturbed stretches shaded on the heading plot, from the step before each run (its
     * heading window reaches back there; at most a step's time, not across a stop) to its last step.
     */
    private void shadeDisturbances(Trajectory t) {
        boolean[] d = t.disturbed();
        for (int i = 0; i < t.count(); i++) {
            if (!d[i]) {
                continue;
            }
            int j = i;
            while (j + 1 < t.count() && d[j + 1]) {
                j++;
            }
            double from = Math.max(i > 0 ? t.timeS()[i - 1] : Double.NEGATIVE_INFINITY, t.timeS()[i] - 0.6);
            IntervalMarker im = new IntervalMarker(from, t.timeS()[j]);
            im.setPaint(Palette.alpha(palette.disturbed(), palette.dark() ? 0.30 : 0.20));
            headingPlot.addDomainMarker(im, org.jfree.chart.ui.Layer.BACKGROUND);
            i = j;
        }
    }

    /** The heading plot's shaded disturbed stretches, {from, to} seconds (for tests). */
    List<double[]> disturbanceShading() {
        List<double[]> out = new ArrayList<>();
        var markers = headingPlot.getDomainMarkers(org.jfree.chart.ui.Layer.BACKGROUND);
        if (markers != null) {
            for (Object m : markers) {
                if (m instanceof IntervalMarker im) {
                    out.add(new double[] {im.getStartValue(), im.getEndValue()});
                }
            }
        }
        return out;
    }

    /** Points in the heading plot's series {@code key} (0 when it is not shown; for tests). */
    int headingSeriesCount(String key) {
        int i = heading.indexOf(key);
        return i < 0 ? 0 : heading.getItemCount(i);
    }

    private static double[][] columns(List<double[]> pts) {
        double[][] c = new double[2][pts.size()];
        for (int i = 0; i < pts.size(); i++) {
            c[0][i] = pts.get(i)[0];
            c[1][i] = pts.get(i)[1];
        }
        return c;
    }

    /** One hue per meaning, as on the map: accepted solid in their colours, rejected grey crosses. */
    private void styleRenderers() {
        Shape dot = new Ellipse2D.Double(-1.5, -1.5, 3, 3);
        Shape up = triangle(true);
        Shape down = triangle(false);
        Shape cross = cross();
        style(azPlot, az, "all extrema", Palette.alpha(palette.textDim(), 0.5), null, new BasicStroke(0.6f),
                extremaLineVisible());
        style(azPlot, az, "accepted maxima", palette.maxima(), up, null, false);
        style(azPlot, az, "accepted minima", palette.minima(), down, null, false);
        style(azPlot, az, "rejected", palette.rejected(), cross, null, false);
        style(headingPlot, heading, "heading", palette.received(), dot, null, false);
        style(headingPlot, heading, "heading (interpolated)", palette.interpolated(), dot, null, false);
        style(headingPlot, heading, "heading (bridged)", palette.disturbed(), dot, null, false);
        style(stepPlot, steps, "step length", palette.received(), null, new BasicStroke(1.2f), true);
        style(stepPlot, steps, "interpolated", palette.interpolated(), dot, null, false);
        style(fieldPlot, field, "before", palette.rejected(), dot, null, false);
        style(fieldPlot, field, "after", palette.received(), dot, null, false);
        style(fieldPlot, field, "fitted circle", palette.maxima(), null, new BasicStroke(1.5f), true);
    }

    private static void style(XYPlot plot, DefaultXYDataset d, String key, Color c, Shape shape,
                              java.awt.Stroke stroke, boolean line) {
        int i = d.indexOf(key);
        if (i < 0) {
            return;
        }
        XYLineAndShapeRenderer r = (XYLineAndShapeRenderer) plot.getRenderer();
        r.setSeriesPaint(i, c);
        r.setSeriesLinesVisible(i, line);
        r.setSeriesShapesVisible(i, shape != null);
        if (shape != null) {
            r.setSeriesShape(i, shape);
        }
        if (stroke != null) {
            r.setSeriesStroke(i, stroke);
        }
    }

    private static Shape triangle(boolean up) {
        Path2D p = new Path2D.Double();
        double s = up ? -1 : 1;
        p.moveTo(0, 4 * s);
        p.lineTo(3.5, -2.5 * s);
        p.lineTo(-3.5, -2.5 * s);
        p.closePath();
        return p;
    }

    private static Shape cross() {
        Path2D p = new Path2D.Double();
        p.append(new Line2D.Double(-3, -3, 3, 3), false);
        p.append(new Line2D.Double(-3, 3, 3, -3), false);
        return new BasicStroke(1.3f).createStrokedShape(p);
    }

    /**
     * Time plots on the left with all the height; the Hx-Hy chart square on the right (its side at
     * most 40 % of the width), at the top, with the calibration note filling the rest of the column.
     */
    private static final class PlotsLayout implements java.awt.LayoutManager {
        @Override
        public void addLayoutComponent(String name, java.awt.Component c) {
        }

        @Override
        public void removeLayoutComponent(java.awt.Component c) {
        }

        @Override
        public java.awt.Dimension preferredLayoutSize(java.awt.Container parent) {
            return new java.awt.Dimension(900, 600);
        }

        @Override
        public java.awt.Dimension minimumLayoutSize(java.awt.Container parent) {
            return new java.awt.Dimension(300, 200);
        }

        @Override
        public void layoutContainer(java.awt.Container parent) {
            java.awt.Insets in = parent.getInsets();
            int w = parent.getWidth() - in.left - in.right;
            int h = parent.getHeight() - in.top - in.bottom;
            int side = Math.max(0, Math.min(h, (int) (w * 0.4)));
            parent.getComponent(0).setBounds(in.left, in.top, w - side, h);
            parent.getComponent(1).setBounds(in.left + w - side, in.top, side, side);
            parent.getComponent(2).setBounds(in.left + w - side, in.top + side, side, h - side);
        }
    }
}
