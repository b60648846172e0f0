package org.netconsole.app.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import java.util.function.Predicate;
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
import org.jfree.data.xy.DefaultXYDataset;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.HorizontalField;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.toolkit.Palette;

/**
 * The paper's figures as JFreeChart charts, with no Swing: filtered vertical acceleration at the
 * reported extrema with the accepted maxima and minima and the rejected extrema (Figs. 9-10), heading
 * over time (Fig. 12, magnetically disturbed stretches shaded, bridged headings in the disturbance hue) and
 * step length with the stops as notches to 0 (Figs. 11, 16) on one time axis,
 * and Hx-Hy before and after the static calibration with the fitted circle (Fig. 13). The Plots tab
 * wraps one in chart panels; the field-test report draws its own into images. Data and styling live
 * here only, so both look the same. Not thread-safe: one thread at a time (the EDT for the tab).
 */
public final class PaperCharts {
    /** The time plots, top to bottom in this order. */
    public enum TimePlot {
        AZ,
        HEADING,
        STEP_LENGTH
    }

    /** The time plots open on this many seconds of walking: a few dozen steps, as in Figs. 9-10. */
    public static final double FIRST_WINDOW_S = 30;
    /** The "all extrema" line is drawn only when neighbouring extrema are at least this far apart. */
    private static final double LINE_MIN_PX_PER_EXTREMUM = 2;

    private final DefaultXYDataset az = new DefaultXYDataset();
    private final DefaultXYDataset heading = new DefaultXYDataset();
    private final DefaultXYDataset steps = new DefaultXYDataset();
    private final DefaultXYDataset field = new DefaultXYDataset();
    // a dataset of its own, drawn after the points: one renderer draws all its series' lines before any shapes
    private final DefaultXYDataset fittedCircle = new DefaultXYDataset();
    private final XYPlot azPlot;
    private final XYPlot headingPlot;
    private final XYPlot stepPlot;
    private final XYPlot fieldPlot;
    private final CombinedDomainXYPlot timePlots;
    private final JFreeChart timeChart;
    private final JFreeChart fieldChart;
    private final List<ValueMarker> cursors = new ArrayList<>();
    private Palette palette = Palette.LIGHT;
    private Font font = new Font(Font.SANS_SERIF, Font.PLAIN, 13);
    private boolean extremaLine = true;
    /** Scatter series (headings, Hx-Hy samples) plot at most this many points each; the rest by a stride. */
    private int maxScatter = Integer.MAX_VALUE;

    /**
     * The calibrated field's circle, for the note under the Hx-Hy chart.
     *
     * @param radius  median radius of the calibrated samples, µT
     * @param samples horizontal-field samples (one per step extremum)
     * @param stride  every stride-th sample and heading is plotted (1: all; see {@link #setMaxScatterPoints})
     */
    public record Circle(double radius, int samples, int stride) {}

    /** All three time plots stacked, as the Plots tab shows them. */
    public PaperCharts() {
        this(EnumSet.allOf(TimePlot.class));
    }

    /** The time chart with the {@code shown} plots only (a report figure holds one). */
    public PaperCharts(Set<TimePlot> shown) {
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
        if (shown.contains(TimePlot.AZ)) {
            timePlots.add(azPlot, 3);
        }
        if (shown.contains(TimePlot.HEADING)) {
            timePlots.add(headingPlot, 2);
        }
        if (shown.contains(TimePlot.STEP_LENGTH)) {
            timePlots.add(stepPlot, 2);
        }
        timeChart = new JFreeChart(null, JFreeChart.DEFAULT_TITLE_FONT, timePlots, true);
        fieldPlot =
                new XYPlot(field, new NumberAxis("Hx (µT)"), new NumberAxis("Hy (µT)"), new XYLineAndShapeRenderer());
        fieldPlot.setOrientation(PlotOrientation.VERTICAL);
        fieldPlot.setSeriesRenderingOrder(org.jfree.chart.plot.SeriesRenderingOrder.FORWARD);
        fieldPlot.setDataset(1, fittedCircle);
        fieldPlot.setRenderer(1, new XYLineAndShapeRenderer());
        fieldPlot.setDatasetRenderingOrder(org.jfree.chart.plot.DatasetRenderingOrder.FORWARD);
        fieldChart = new JFreeChart("Hx-Hy before / after calibration", JFreeChart.DEFAULT_TITLE_FONT, fieldPlot, true);
        for (XYPlot p : new XYPlot[] {azPlot, headingPlot, stepPlot}) {
            ValueMarker m = new ValueMarker(Double.NaN);
            cursors.add(m);
            p.addDomainMarker(m);
        }
        // a zoom re-fits each value axis to what is visible (a_z of a few steps, not of the whole session)
        timePlots.getDomainAxis().addChangeListener(e -> {
            for (XYPlot p : new XYPlot[] {azPlot, headingPlot, stepPlot}) {
                p.configureRangeAxes();
            }
        });
        setStyle(palette, font);
    }

    /**
     * The first {@value #FIRST_WINDOW_S} s of walking after the calibration walk ending at {@code calibrationEndS}
     * (from the first extremum without one), within the extrema's times (ascending, not empty).
     */
    public static org.jfree.data.Range firstWindow(double[] extremaTimes, java.util.Optional<Double> calibrationEndS) {
        double first = extremaTimes[0];
        double last = extremaTimes[extremaTimes.length - 1];
        double from = calibrationEndS.orElse(first);
        from = Math.max(first, Math.min(from, last - FIRST_WINDOW_S));
        return new org.jfree.data.Range(from, Math.min(last, from + FIRST_WINDOW_S));
    }

    /**
     * True when the extrema inside {@code r}, drawn over {@code widthPx}, are sparse enough for the thin line
     * through all of them (over a whole session it would be a solid band).
     */
    public static boolean extremaLineVisible(double[] extremaTimes, org.jfree.data.Range r, double widthPx) {
        if (extremaTimes.length < 2) {
            return true;
        }
        int from = Arrays.binarySearch(extremaTimes, r.getLowerBound());
        int to = Arrays.binarySearch(extremaTimes, r.getUpperBound());
        from = from < 0 ? -from - 1 : from;
        to = to < 0 ? -to - 1 : to;
        int visible = Math.max(1, to - from);
        return widthPx / visible >= LINE_MIN_PX_PER_EXTREMUM;
    }

    private static XYPlot plot(DefaultXYDataset d, String label) {
        NumberAxis y = new NumberAxis(label);
        y.setAutoRangeIncludesZero(false);
        XYPlot p = new XYPlot(d, null, y, new XYLineAndShapeRenderer());
        // later series on top: markers over the thin line, rejected crosses over all
        p.setSeriesRenderingOrder(org.jfree.chart.plot.SeriesRenderingOrder.FORWARD);
        return p;
    }

    public JFreeChart timeChart() {
        return timeChart;
    }

    public JFreeChart fieldChart() {
        return fieldChart;
    }

    public CombinedDomainXYPlot timePlots() {
        return timePlots;
    }

    public XYPlot azPlot() {
        return azPlot;
    }

    public XYPlot headingPlot() {
        return headingPlot;
    }

    public XYPlot stepPlot() {
        return stepPlot;
    }

    public Palette palette() {
        return palette;
    }

    /** The linked time cursor on every time plot, s since the session start (NaN: none). */
    public void setCursorTime(double t) {
        for (ValueMarker m : cursors) {
            m.setValue(t);
        }
    }

    /** Whether the thin line through all extrema is drawn (only readable while extrema are a few px apart). */
    public void setExtremaLineVisible(boolean visible) {
        extremaLine = visible;
        styleRenderers();
    }

    /**
     * Plots at most {@code n} points of each scatter series (every k-th): a day's 350 000 headings and 700 000
     * field samples are a solid band at a figure's size anyway, and cost seconds to draw dot by dot. The line
     * series (a_z's extrema, step length with its stop notches) are always drawn whole.
     */
    public void setMaxScatterPoints(int n) {
        maxScatter = Math.max(1, n);
    }

    /** Colours from {@code p}, text in {@code f} (tick labels a point smaller). */
    public void setStyle(Palette p, Font f) {
        palette = p;
        font = f;
        for (JFreeChart ch : new JFreeChart[] {timeChart, fieldChart}) {
            ch.setBackgroundPaint(p.background());
            if (ch.getTitle() != null) {
                ch.getTitle().setPaint(p.text());
                ch.getTitle().setFont(f.deriveFont(Font.BOLD));
            }
            LegendTitle l = ch.getLegend();
            if (l != null) {
                l.setBackgroundPaint(p.background());
                l.setItemPaint(p.text());
                l.setItemFont(f);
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
                    a.setLabelFont(f);
                    a.setTickLabelFont(f.deriveFont(f.getSize2D() - 1));
                }
            }
        }
        var da = timePlots.getDomainAxis();
        da.setLabelPaint(p.text());
        da.setTickLabelPaint(p.textDim());
        da.setLabelFont(f);
        for (ValueMarker m : cursors) {
            m.setPaint(p.cursor());
            m.setStroke(new BasicStroke(1.5f));
        }
        styleRenderers();
    }

    /**
     * The session's candidate extrema (they do not depend on the knobs), accepted ones as maxima and
     * minima, the others as rejected. Null clears them.
     *
     * @return the extrema's times, s since the session start, ascending
     */
    public double[] setExtrema(List<Extremum> candidates, Predicate<Extremum> accepted, double rateHz) {
        for (String k : new String[] {"all extrema", "accepted maxima", "accepted minima", "rejected"}) {
            az.removeSeries(k);
        }
        if (candidates == null) {
            return new double[0];
        }
        double[][] all = new double[2][candidates.size()];
        List<double[]> max = new ArrayList<>();
        List<double[]> min = new ArrayList<>();
        List<double[]> rej = new ArrayList<>();
        for (int i = 0; i < candidates.size(); i++) {
            Extremum e = candidates.get(i);
            double t = e.tick() / rateHz;
            all[0][i] = t;
            all[1][i] = e.az();
            double[] pt = {t, e.az()};
            if (!accepted.test(e)) {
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
        styleRenderers();
        return all[0];
    }

    /**
     * The knob-dependent plots: heading, step length with the stops, the field before ({@code hxy}) and after {@code cal}. A null {@code t} clears them.
     *
     * @return the calibrated circle, or null when cleared
     */
    public Circle setTrajectory(Trajectory t, List<Stop> stops, HorizontalField hxy, CompassCalibration cal) {
        for (String k : new String[] {"heading", "heading (interpolated)", "heading (bridged)"}) {
            heading.removeSeries(k);
        }
        headingPlot.clearDomainMarkers();
        headingPlot.addDomainMarker(cursors.get(1));
        for (String k : new String[] {"step length", "interpolated"}) {
            steps.removeSeries(k);
        }
        for (String k : new String[] {"before", "after"}) {
            field.removeSeries(k);
        }
        fittedCircle.removeSeries("fitted circle");
        stepPlot.clearDomainMarkers();
        stepPlot.addDomainMarker(cursors.get(2));
        if (t == null) {
            return null;
        }
        int stride = Math.max(1, (int) Math.ceil(Math.max(t.count(), hxy.size()) / (double) maxScatter));
        List<double[]> hr = new ArrayList<>();
        List<double[]> hi = new ArrayList<>();
        List<double[]> hb = new ArrayList<>();
        for (int i = 0; i < t.count(); i += stride) {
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
        int n = hxy.size();
        double[][] after = new double[2][n];
        double[] radius = new double[n];
        for (int i = 0; i < n; i++) {
            after[0][i] = cal.x(hxy.x(i), hxy.y(i));
            after[1][i] = cal.y(hxy.x(i), hxy.y(i));
            radius[i] = Math.hypot(after[0][i], after[1][i]);
        }
        Arrays.sort(radius);
        double r = n == 0 ? 0 : radius[n / 2];
        double[][] circle = new double[2][181];
        for (int i = 0; i <= 180; i++) {
            circle[0][i] = r * Math.cos(Math.toRadians(2 * i));
            circle[1][i] = r * Math.sin(Math.toRadians(2 * i));
        }
        field.addSeries("before", every(hxy.series(), stride));
        field.addSeries("after", every(after, stride));
        fittedCircle.addSeries("fitted circle", circle);
        double span = 1;
        for (double[] a : new double[][] {hxy.hx(), hxy.hy(), after[0], after[1]}) {
            for (double v : a) {
                span = Math.max(span, Math.abs(v));
            }
        }
        span *= 1.1;
        fieldPlot.getDomainAxis().setRange(-span, span);
        fieldPlot.getRangeAxis().setRange(-span, span);
        styleRenderers();
        return new Circle(r, n, stride);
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
            im.setOutlinePaint(null); // a band, not a box: the edges are where the steps are
            headingPlot.addDomainMarker(im, org.jfree.chart.ui.Layer.BACKGROUND);
            i = j;
        }
    }

    /** The heading plot's shaded disturbed stretches, {from, to} seconds. */
    public List<double[]> disturbanceShading() {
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

    /** Points in the heading plot's series {@code key} (0 when it is not shown). */
    public int headingSeriesCount(String key) {
        int i = heading.indexOf(key);
        return i < 0 ? 0 : heading.getItemCount(i);
    }

    private static double[][] every(double[][] xy, int stride) {
        if (stride == 1) {
            return xy;
        }
        int n = (xy[0].length + stride - 1) / stride;
        double[][] out = new double[2][n];
        for (int i = 0; i < n; i++) {
            out[0][i] = xy[0][i * stride];
            out[1][i] = xy[1][i * stride];
        }
        return out;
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
        style(
                azPlot,
                az,
                "all extrema",
                Palette.alpha(palette.textDim(), 0.5),
                null,
                new BasicStroke(0.6f),
                extremaLine);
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
        style(fieldPlot, fittedCircle, "fitted circle", palette.maxima(), null, new BasicStroke(1.5f), true);
    }

    private static void style(
            XYPlot plot, DefaultXYDataset d, String key, Color c, Shape shape, java.awt.Stroke stroke, boolean line) {
        int i = d.indexOf(key);
        if (i < 0) {
            return;
        }
        XYLineAndShapeRenderer r = (XYLineAndShapeRenderer) plot.getRendererForDataset(d);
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
}
