package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.geom.Rectangle2D;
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
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.ui.RectangleEdge;
import org.netconsole.app.session.SessionAnalysis;
import org.netconsole.core.dr.TimeSpan;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.toolkit.Palette;

/**
 * Plots tab, in the paper's vocabulary: filtered vertical acceleration with accepted and rejected
 * extrema (Figs. 9-10), heading over time (Fig. 12, magnetically disturbed stretches shaded, bridged
 * headings in the disturbance hue) and step length with stops as notches
 * (Figs. 11, 16) on one shared, zoomable time axis with a linked cursor; and the Hx-Hy scatter
 * before and after static calibration with the fitted circle (Fig. 13). The charts themselves are
 * {@link PaperCharts} (the field-test report draws the same); this view adds the panels, mouse,
 * zoom and readout. EDT only.
 */
public final class PlotsView extends JPanel {
    /** The time plots open on this many seconds of walking: a few dozen steps, as in Figs. 9-10. */
    static final double FIRST_WINDOW_S = PaperCharts.FIRST_WINDOW_S;

    private final PaperCharts charts = new PaperCharts();
    private final ChartPanel timePanel;
    private final ChartPanel fieldPanel;
    private static final String HINT =
            "click: time cursor · drag right: zoom in · drag left: whole session · wheel: zoom";
    private final JLabel readout = new JLabel(HINT);
    private final JLabel fieldNote = new JLabel(" ");
    private DoubleConsumer cursorListener = t -> {};
    private SessionAnalysis analysis;
    /** Times of all extrema (s, ascending), to count how many the visible window holds. */
    private double[] extremaTimes = new double[0];
    /** The window {@link #showFirstSteps} set last, to tell it from the operator's own zoom. */
    private org.jfree.data.Range firstWindow;

    public PlotsView() {
        super(new BorderLayout());
        timePanel = panel(charts.timeChart());
        timePanel.setName("timePlots");
        fieldPanel = panel(charts.fieldChart());
        fieldPanel.setName("fieldPlot");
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
        // the line through all extrema is only readable when steps span many pixels (the charts re-fit
        // their value axes to the zoom themselves)
        charts.timePlots().getDomainAxis().addChangeListener(e -> charts.setExtremaLineVisible(extremaLineVisible()));
        setPalette(Palette.LIGHT);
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
        charts.setCursorTime(t);
    }

    private XYPlot subplotAt(ChartMouseEvent e) {
        var info = timePanel.getChartRenderingInfo().getPlotInfo();
        var pt = timePanel.translateScreenToJava2D(e.getTrigger().getPoint());
        for (int i = 0; i < info.getSubplotCount(); i++) {
            if (info.getSubplotInfo(i).getDataArea().contains(pt)) {
                return (XYPlot) charts.timePlots().getSubplots().get(i);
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
        return charts.timePlots().getDomainAxis().java2DToValue(pt.getX(), area, RectangleEdge.BOTTOM);
    }

    private String readoutAt(ChartMouseEvent e) {
        double t = timeAt(e);
        XYPlot p = subplotAt(e);
        if (Double.isNaN(t) || p == null) {
            return HINT;
        }
        var info = timePanel.getChartRenderingInfo().getPlotInfo();
        int idx = charts.timePlots().getSubplots().indexOf(p);
        Rectangle2D area = info.getSubplotInfo(idx).getDataArea();
        var pt = timePanel.translateScreenToJava2D(e.getTrigger().getPoint());
        double v = p.getRangeAxis().java2DToValue(pt.getY(), area, RectangleEdge.LEFT);
        String unit = p == charts.azPlot() ? "m/s²" : p == charts.headingPlot() ? "°" : "m";
        String name = p == charts.azPlot() ? "a_z" : p == charts.headingPlot() ? "heading" : "step length";
        return String.format("t = %.2f s   %s = %.2f %s", t, name, v, unit);
    }

    public void setPalette(Palette p) {
        charts.setStyle(p, getFont());
        charts.setExtremaLineVisible(extremaLineVisible());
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
        extremaTimes = a == null
                ? charts.setExtrema(null, null, 1)
                : charts.setExtrema(a.candidates(), a::isAccepted, a.sampleRateHz());
        if (a == null) {
            return;
        }
        charts.setExtremaLineVisible(extremaLineVisible());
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
        firstWindow = PaperCharts.firstWindow(
                extremaTimes, analysis.prepared().calibrationSpanS().map(TimeSpan::toS));
        charts.timePlots().getDomainAxis().setRange(firstWindow);
    }

    /** Shows the time plots from {@code fromS} to {@code toS}, seconds since the session start. */
    public void showTime(double fromS, double toS) {
        charts.timePlots().getDomainAxis().setRange(new org.jfree.data.Range(fromS, toS));
    }

    /** Zooms the time plots out to everything received. */
    public void showWholeSession() {
        timePanel.restoreAutoBounds();
    }

    /** The heading plot's shaded disturbed stretches, {from, to} seconds (for tests). */
    List<double[]> disturbanceShading() {
        return charts.disturbanceShading();
    }

    /** Points in the heading plot's series {@code key} (0 when it is not shown; for tests). */
    int headingSeriesCount(String key) {
        return charts.headingSeriesCount(key);
    }

    XYPlot azPlotForTest() {
        return charts.azPlot();
    }

    /** The visible time window, seconds since the session start (for tests). */
    public org.jfree.data.Range visibleTime() {
        return charts.timePlots().getDomainAxis().getRange();
    }

    /** True when the visible window is sparse enough for the thin line through all extrema. */
    boolean extremaLineVisible() {
        return PaperCharts.extremaLineVisible(
                extremaTimes, visibleTime(), Math.max(100, timePanel.getWidth() - 80)); // minus the range axis
    }

    /** The knob-dependent plots: heading, step length, calibrated field. */
    public void setTrajectory(Trajectory t, List<Stop> stops, CompassCalibration cal) {
        if (t == null || analysis == null) {
            charts.setTrajectory(null, stops, null, cal);
            return;
        }
        PaperCharts.Circle c =
                charts.setTrajectory(t, stops, analysis.prepared().horizontalField(), cal);
        fieldNote.setText(String.format(
                "<html>%s<br>offsets Xoff %.2f µT, Yoff %.2f µT<br>"
                        + "circle radius %.1f µT (median of %d samples)</html>",
                analysis.calibrationNote(), cal.xoff(), cal.yoff(), c.radius(), c.samples()));
        charts.setExtremaLineVisible(extremaLineVisible());
    }

    /**
     * Time plots on the left with all the height; the Hx-Hy chart square on the right (its side at
     * most 40 % of the width), at the top, with the calibration note filling the rest of the column.
     */
    private static final class PlotsLayout implements java.awt.LayoutManager {
        @Override
        public void addLayoutComponent(String name, java.awt.Component c) {}

        @Override
        public void removeLayoutComponent(java.awt.Component c) {}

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
