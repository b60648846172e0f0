package org.netconsole.app.gui;

import java.awt.BorderLayout;
import java.awt.Cursor;
import java.awt.FlowLayout;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.List;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComponent;
import javax.swing.JPanel;
import org.netconsole.app.session.Format;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.Viewport;

/**
 * Trajectory tab: the walk over the map image, re-drawn on every knob move (the map layer is
 * cached, only the overlay is redrawn). Drag the start marker to move the start; drag elsewhere
 * to pan, wheel to zoom, double-click to fit. All methods run on the EDT.
 */
public final class TrajectoryView extends JPanel {

    /** Called on the EDT while the start marker is dragged (adjusting) and when it is dropped. */
    public interface StartDragListener {
        void onStartDragged(double east, double north, boolean adjusting);
    }

    /**
     * The operator's gestures on control points, called on the EDT; the view shows the points it is
     * given ({@link #setControlPoints}), so the listener decides what they become.
     */
    public interface ControlPointListener {
        /** A drag from the walk (or the start marker) to where it really was, released. */
        void added(ControlPoint p);

        /** Point {@code index} dragged to {@code to}; {@code adjusting} until it is dropped. */
        void moved(int index, ControlPoint to, boolean adjusting);

        /** Point {@code index} right-clicked away. */
        void removed(int index);
    }

    private final Canvas canvas = new Canvas();
    private final javax.swing.JToggleButton cpTool = new javax.swing.JToggleButton("Control points");
    private List<ControlPoint> controlPoints = List.of();
    private ControlPointListener controlPointListener = new ControlPointListener() {
        @Override
        public void added(ControlPoint p) {}

        @Override
        public void moved(int index, ControlPoint to, boolean adjusting) {}

        @Override
        public void removed(int index) {}
    };
    private java.util.function.DoubleConsumer cursorListener = t -> {};
    private final FittingLabel info = new FittingLabel();
    private final JCheckBox follow = new JCheckBox("Follow live", true);
    private final JPanel actions = new JPanel(new FlowLayout(FlowLayout.LEFT, 6, 4));
    private Trajectory trajectory;
    private List<Stop> stops = List.of();
    private MapBackdrop map;
    private Palette palette = Palette.LIGHT;
    private double cursorTimeS = Double.NaN;
    private String message = "Select a session and press Reconstruct (Data tab), or open the demo.";
    private StartDragListener startListener = (e, n, a) -> {};
    private long lastPaintNanos;
    private boolean draft;
    private TrajectoryPainter.LoopMark loopMark;

    public TrajectoryView() {
        super(new BorderLayout());
        JButton fit = new JButton("Fit view");
        fit.addActionListener(e -> {
            canvas.fitPending = true;
            canvas.repaint();
        });
        follow.setName("followLive");
        follow.setToolTipText("Keep the end of a growing walk in view and reconstruct as lines arrive");
        actions.add(fit);
        actions.add(follow);
        cpTool.setName("controlPointTool");
        cpTool.setToolTipText("<html>Drag from a point of the walk to where it really was on the map; then Fit."
                + "<br>Drag a cross to move it, right-click it to remove it (undoable)</html>");
        actions.add(cpTool);
        info.setName("trajectoryInfo");
        info.setMinimumSize(new java.awt.Dimension(40, info.getPreferredSize().height)); // elided, whole in its tooltip
        info.setBorder(javax.swing.BorderFactory.createEmptyBorder(0, 6, 0, 6));
        JPanel top = new JPanel(new BorderLayout());
        top.add(actions, BorderLayout.WEST);
        top.add(info, BorderLayout.CENTER);
        add(top, BorderLayout.NORTH);
        canvas.setName("trajectoryCanvas");
        add(canvas, BorderLayout.CENTER);
    }

    /** The control points shown (time on the walk, true position); EDT only. */
    public List<ControlPoint> controlPoints() {
        return controlPoints;
    }

    /** The control points to show (the session document's). */
    public void setControlPoints(List<ControlPoint> points) {
        controlPoints = List.copyOf(points);
        canvas.repaint();
    }

    /**
     * The residual drawn beside each control point, metres: from the walk shown (the closed walk when the
     * loop is closed) at the point's time to where the operator put it. EDT only.
     */
    public double[] residualsM() {
        double[] r = new double[trajectory == null ? 0 : controlPoints.size()];
        for (int i = 0; i < r.length; i++) {
            var cp = controlPoints.get(i);
            r[i] = TrajectoryPainter.positionAt(trajectory, cp.timeS())
                    .distance(cp.position().east(), cp.position().north());
        }
        return r;
    }

    public void setControlPointListener(ControlPointListener l) {
        controlPointListener = l;
    }

    /** Screen point of control point {@code i}'s cross, for tests driving the mouse. */
    Point2D screenOfControlPoint(int i) {
        var p = controlPoints.get(i).position();
        return screenOf(p.east(), p.north());
    }

    public void addAction(JComponent c) {
        actions.add(c);
        actions.revalidate();
    }

    public void setStartDragListener(StartDragListener l) {
        startListener = l;
    }

    public boolean followLive() {
        return follow.isSelected();
    }

    public void setPalette(Palette p) {
        palette = p;
        canvas.repaint();
    }

    public void setMap(MapBackdrop m) {
        map = m;
        canvas.fitPending = true;
        canvas.repaint();
    }

    public MapBackdrop map() {
        return map;
    }

    public void setMessage(String m) {
        message = m;
        canvas.repaint();
    }

    /**
     * What the loop closure removed from the walk set next (the mark drawn from the open end to the
     * start), or null when the loop is open. Set it before {@link #setTrajectory}, which repaints.
     */
    public void setLoopMark(TrajectoryPainter.LoopMark m) {
        loopMark = m;
    }

    public TrajectoryPainter.LoopMark loopMark() {
        return loopMark;
    }

    /** A new or re-computed trajectory (its arrays may be reused by the next computation). */
    public void setTrajectory(Trajectory t, List<Stop> stops, String note, boolean newSession) {
        setTrajectory(t, stops, note, newSession, false);
    }

    /** {@code draft} while a knob is dragged: drawn quicker, redrawn in full on release. */
    public void setTrajectory(Trajectory t, List<Stop> stops, String note, boolean newSession, boolean draft) {
        this.draft = draft;
        boolean grew = trajectory != null && t != null && t.count() > trajectory.count();
        trajectory = t;
        this.stops = stops;
        if (newSession || canvas.vp == null) {
            canvas.fitPending = true;
        } else if (grew && follow.isSelected()) {
            canvas.keepEndInView = true;
        }
        if (t != null) {
            // the whole summary, and shorter wordings of it for a narrow window (the whole one stays in the tooltip)
            int disturbed = t.disturbedCount();
            String distance = Format.metres(t.distanceM());
            String stopText = String.format("%d stop%s", stops.size(), stops.size() == 1 ? "" : "s");
            String duration = Format.duration(t.count() == 0 ? 0 : t.timeS()[t.count() - 1]);
            String text = String.format(
                    "%s · %d steps, %d interpolated%s · %s · %s",
                    distance,
                    t.count(),
                    t.interpolatedCount(),
                    disturbed == 0 ? "" : String.format(" · %d disturbed, %d bridged", disturbed, t.bridgedCount()),
                    stopText,
                    duration);
            String shorter = String.format(
                    "%s · %d steps (%d interp.%s) · %s · %s",
                    distance,
                    t.count(),
                    t.interpolatedCount(),
                    disturbed == 0 ? "" : String.format(", %d disturbed", disturbed),
                    stopText,
                    duration);
            // disturbed steps matter more to the operator than the duration
            String fewer = disturbed == 0
                    ? String.format("%s · %d steps · %s · %s", distance, t.count(), stopText, duration)
                    : String.format("%s · %d steps · %d disturbed", distance, t.count(), disturbed);
            String shortest = String.format("%s · %d steps · %s", distance, t.count(), duration);
            info.setTexts(List.of(text, shorter, fewer, shortest));
            info.setToolTipText("<html>" + text + " walked"
                    + (disturbed == 0
                            ? ""
                            : String.format(
                                    "<br>%d steps magnetically disturbed (shaded), %d of them bridged with the heading around them"
                                            + " (dotted)",
                                    disturbed, t.bridgedCount()))
                    + (loopMark == null
                            ? ""
                            : String.format("<br>loop closed: %.2f m misclosure removed", loopMark.misclosureM()))
                    + "<br>" + note + "</html>");
        } else {
            info.setTexts(List.of(" "));
            info.setToolTipText(null);
        }
        canvas.repaint();
    }

    public Trajectory trajectory() {
        return trajectory;
    }

    /** The summary above the map: its tooltip (distance, steps, stops, duration, loop closure, compass). */
    public String trajectoryInfo() {
        return info.getToolTipText();
    }

    /** Called on the EDT when the operator clicks a point of the walk: its time, s since the session start. */
    public void setCursorListener(java.util.function.DoubleConsumer l) {
        cursorListener = l;
    }

    /** The linked time cursor from the plots, s since the session start (NaN: none). */
    public void setCursorTime(double t) {
        cursorTimeS = t;
        canvas.repaint();
    }

    /** Screen point (canvas coordinates) of a world position, for tests driving the mouse. */
    Point2D screenOf(double east, double north) {
        return canvas.vp == null ? null : new Point2D.Double(canvas.vp.toScreenX(east), canvas.vp.toScreenY(north));
    }

    JComponent canvas() {
        return canvas;
    }

    /** Nanoseconds the last paint took (shown in the tooltip; the benchmark measures properly). */
    public long lastPaintNanos() {
        return lastPaintNanos;
    }

    /** The view as a picture, for PNG export. */
    public BufferedImage image() {
        BufferedImage img = new BufferedImage(
                Math.max(1, canvas.getWidth()), Math.max(1, canvas.getHeight()), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setFont(getFont());
        canvas.paintAll(g);
        g.dispose();
        return img;
    }

    /** A walk's bounds, at least 40 m across ({@link TrajectoryPainter#atLeast}). */
    static Rectangle2D atLeast(Rectangle2D b) {
        return TrajectoryPainter.atLeast(b);
    }

    private final class Canvas extends JComponent {
        private Viewport vp;
        private boolean fitPending = true;
        /** The operator panned or zoomed since the last fit: a resize keeps the view. */
        private boolean moved;

        private int fittedWidth;
        private int fittedHeight;
        private boolean keepEndInView;
        private Point2D dragFrom;
        private boolean draggingStart;
        /** The control point being placed: its time and where the walk is then (world), or NaN / null. */
        private double pendingTime = Double.NaN;

        private Point2D pendingFrom;
        private Point2D pendingTo;
        /** The control point whose cross is being dragged, or -1. */
        private int movingPoint = -1;

        /** The control point whose cross is within 10 px of (x, y), or -1. */
        int controlPointAt(int x, int y) {
            for (int i = controlPoints.size() - 1; i >= 0; i--) {
                var p = controlPoints.get(i).position();
                if (Point2D.distance(x, y, vp.toScreenX(p.east()), vp.toScreenY(p.north())) <= 10) {
                    return i;
                }
            }
            return -1;
        }

        /**
         * Where a control point drag starts: the start marker when the press is on it (it is drawn over
         * the steps, and a walk that ends where it started has steps under it) or nearer than any step
         * (time 0, before the first step: the start mark, which the fit keeps exact), else the nearest
         * step within 15 px.
         */
        void pickControlPointOrigin(int x, int y) {
            int i = nearestStep(x, y);
            double ds =
                    Point2D.distance(x, y, vp.toScreenX(trajectory.startEast()), vp.toScreenY(trajectory.startNorth()));
            double di = i < 0
                    ? Double.POSITIVE_INFINITY
                    : Point2D.distance(
                            x,
                            y,
                            vp.toScreenX(trajectory.east()[i]),
                            vp.toScreenY(trajectory.north()[i]));
            if ((ds <= TrajectoryPainter.MARKER_RADIUS_PX || ds < 15 && ds <= di)
                    && (trajectory.count() == 0 || trajectory.timeS()[0] > 0)) {
                pendingTime = 0;
                pendingFrom = new Point2D.Double(trajectory.startEast(), trajectory.startNorth());
            } else if (i >= 0) {
                pendingTime = Math.max(0, trajectory.timeS()[i]);
                pendingFrom =
                        new Point2D.Double(trajectory.east()[i], trajectory.north()[i]);
            } else {
                pendingTime = Double.NaN;
                pendingFrom = null;
            }
        }

        /** The step drawn nearest to screen (x, y) within 15 px, or -1. */
        int nearestStep(int x, int y) {
            int best = -1;
            double bd = 15;
            for (int i = 0; i < trajectory.count(); i++) {
                double d = Point2D.distance(
                        x,
                        y,
                        vp.toScreenX(trajectory.east()[i]),
                        vp.toScreenY(trajectory.north()[i]));
                if (d < bd) {
                    bd = d;
                    best = i;
                }
            }
            return best;
        }

        /** Control point {@code i} (its time on the walk kept) at the mouse. */
        private ControlPoint movedTo(int i, MouseEvent e) {
            Point2D w = vp.toWorld(e.getX(), e.getY());
            ControlPoint p = controlPoints.get(i);
            return new ControlPoint(p.label(), p.timeS(), new org.netconsole.maps.LocalPoint(w.getX(), w.getY()));
        }

        private void paintControlPoints(Graphics2D g) {
            if (trajectory == null) {
                return;
            }
            TrajectoryPainter.controlPoints(g, vp, palette, trajectory, controlPoints);
            if (pendingFrom != null && pendingTo != null) {
                g.setColor(palette.cursor());
                TrajectoryPainter.controlPointLink(g, vp, pendingFrom, pendingTo);
            }
        }

        Canvas() {
            MouseAdapter m = new MouseAdapter() {
                @Override
                public void mousePressed(MouseEvent e) {
                    dragFrom = e.getPoint();
                    if (cpTool.isSelected() && trajectory != null && vp != null) {
                        int at = controlPointAt(e.getX(), e.getY());
                        if (at >= 0 && javax.swing.SwingUtilities.isRightMouseButton(e)) {
                            dragFrom = null;
                            controlPointListener.removed(at);
                            return;
                        }
                        if (at >= 0) {
                            movingPoint = at;
                            return;
                        }
                        pickControlPointOrigin(e.getX(), e.getY());
                        pendingTo = pendingFrom != null ? vp.toWorld(e.getX(), e.getY()) : null;
                        if (pendingFrom != null) {
                            return;
                        }
                    }
                    draggingStart = trajectory != null
                            && vp != null
                            && Point2D.distance(
                                            e.getX(),
                                            e.getY(),
                                            vp.toScreenX(trajectory.startEast()),
                                            vp.toScreenY(trajectory.startNorth()))
                                    < 12;
                }

                @Override
                public void mouseDragged(MouseEvent e) {
                    if (dragFrom == null || vp == null) {
                        return;
                    }
                    if (movingPoint >= 0) {
                        controlPointListener.moved(movingPoint, movedTo(movingPoint, e), true);
                    } else if (pendingFrom != null) {
                        pendingTo = vp.toWorld(e.getX(), e.getY());
                        repaint();
                    } else if (draggingStart) {
                        Point2D w = vp.toWorld(e.getX(), e.getY());
                        startListener.onStartDragged(w.getX(), w.getY(), true);
                    } else {
                        vp = vp.pan(e.getX() - dragFrom.getX(), e.getY() - dragFrom.getY());
                        moved = true;
                        dragFrom = e.getPoint();
                        repaint();
                    }
                }

                @Override
                public void mouseReleased(MouseEvent e) {
                    if (movingPoint >= 0 && vp != null) {
                        int i = movingPoint;
                        movingPoint = -1;
                        dragFrom = null;
                        controlPointListener.moved(i, movedTo(i, e), false);
                        return;
                    }
                    if (pendingFrom != null && trajectory != null && vp != null) {
                        Point2D w = vp.toWorld(e.getX(), e.getY());
                        double t = pendingTime;
                        pendingTime = Double.NaN;
                        pendingFrom = null;
                        pendingTo = null;
                        controlPointListener.added(ControlPoint.at(t, w.getX(), w.getY()));
                        repaint();
                        dragFrom = null;
                        return;
                    }
                    if (draggingStart && vp != null) {
                        Point2D w = vp.toWorld(e.getX(), e.getY());
                        startListener.onStartDragged(w.getX(), w.getY(), false);
                    }
                    draggingStart = false;
                    dragFrom = null;
                }

                @Override
                public void mouseMoved(MouseEvent e) {
                    boolean onStart = trajectory != null
                            && vp != null
                            && Point2D.distance(
                                            e.getX(),
                                            e.getY(),
                                            vp.toScreenX(trajectory.startEast()),
                                            vp.toScreenY(trajectory.startNorth()))
                                    < 12;
                    setCursor(Cursor.getPredefinedCursor(onStart ? Cursor.MOVE_CURSOR : Cursor.DEFAULT_CURSOR));
                }

                @Override
                public void mouseWheelMoved(MouseWheelEvent e) {
                    if (vp != null) {
                        vp = vp.zoomAt(e.getX(), e.getY(), Math.pow(1.15, -e.getPreciseWheelRotation()));
                        moved = true;
                        repaint();
                    }
                }

                @Override
                public void mouseClicked(MouseEvent e) {
                    if (e.getClickCount() == 2) {
                        fitPending = true;
                        repaint();
                    } else if (!cpTool.isSelected() && trajectory != null && vp != null) {
                        int i = nearestStep(e.getX(), e.getY());
                        if (i >= 0) {
                            setCursorTime(trajectory.timeS()[i]);
                            cursorListener.accept(trajectory.timeS()[i]);
                        }
                    }
                }
            };
            addMouseListener(m);
            addMouseMotionListener(m);
            addMouseWheelListener(m);
        }

        @Override
        protected void paintComponent(Graphics g0) {
            long t0 = System.nanoTime();
            Graphics2D g = (Graphics2D) g0.create();
            if (!moved && getWidth() > 0 && (getWidth() != fittedWidth || getHeight() != fittedHeight)) {
                fitPending = true; // the window was resized: fit again, unless the operator moved the view
            }
            if (fitPending || vp == null) {
                Rectangle2D b = trajectory != null
                        ? atLeast(TrajectoryPainter.bounds(trajectory))
                        : map != null ? map.world() : new Rectangle2D.Double(-50, -50, 100, 100);
                vp = Viewport.fit(b, getWidth(), getHeight(), 40);
                fitPending = false;
                moved = false;
                fittedWidth = getWidth();
                fittedHeight = getHeight();
            } else if (keepEndInView && trajectory != null) {
                double x = vp.toScreenX(trajectory.endEast());
                double y = vp.toScreenY(trajectory.endNorth());
                double margin = 40;
                if (x < margin || y < margin || x > getWidth() - margin || y > getHeight() - margin) {
                    // the walk left the view: zoom out to what was shown plus the whole walk, never in
                    Rectangle2D shown = new Rectangle2D.Double();
                    shown.setFrameFromDiagonal(vp.toWorld(0, 0), vp.toWorld(getWidth(), getHeight()));
                    shown.add(TrajectoryPainter.bounds(trajectory));
                    vp = Viewport.fit(shown, getWidth(), getHeight(), 40);
                }
            }
            keepEndInView = false;
            TrajectoryPainter.paint(
                    g, getWidth(), getHeight(), vp, palette, trajectory, stops, map, cursorTimeS, draft, loopMark);
            paintControlPoints(g);
            if (trajectory == null) {
                g.setColor(palette.textDim());
                int w = g.getFontMetrics().stringWidth(message);
                g.drawString(message, (getWidth() - w) / 2, getHeight() / 2);
            }
            g.dispose();
            lastPaintNanos = System.nanoTime() - t0;
        }
    }
}
