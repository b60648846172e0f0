package org.netconsole.app.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Stroke;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.util.List;
import org.netconsole.app.session.Format;
import org.netconsole.core.trajectory.Stop;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.matching.ControlPoint;
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.Viewport;

/**
 * Draws a trajectory over its map with plain Java2D (no Swing), so the window, PNG export and
 * the knob-to-repaint benchmark share one painter. Received steps solid, interpolated steps
 * dashed and lighter, magnetically disturbed stretches shaded under the line and their bridged steps
 * dotted in the disturbance hue, stops marked, start and end markers, scale bar, north arrow. Points closer
 * than a pixel to the last drawn one are skipped: a 2-hour walk is up to 25 000 steps, far more
 * than a view has pixels along the path. Joins are bevelled: between sub-pixel segments a round
 * join costs the stroker time and shows nothing.
 */
public final class TrajectoryPainter {
    /** Drawn path within this of every step position: invisible under a 2.2 px line. */
    private static final double TOLERANCE_PX = 0.35;
    /** While a knob is dragged: coarser, and no halo; the full drawing follows on release. */
    private static final double DRAFT_TOLERANCE_PX = 0.8;
    /** The start and end markers' radius, pixels. */
    static final int MARKER_RADIUS_PX = 8;

    private TrajectoryPainter() {}

    /**
     * What a loop closure removed, for the map: where the open walk ended (local metres) and the
     * misclosure's length. Drawn as the end marker's outline there and an arrow to the start.
     */
    public record LoopMark(double openEndEast, double openEndNorth, double misclosureM) {}

    /** World bounds of the trajectory (start included), metres. */
    public static Rectangle2D bounds(Trajectory t) {
        Rectangle2D r = new Rectangle2D.Double(t.startEast(), t.startNorth(), 0, 0);
        for (int i = 0; i < t.count(); i++) {
            r.add(t.east()[i], t.north()[i]);
        }
        return r;
    }

    /**
     * A walk's bounds, at least 40 m across: about what a walker covers in the first half minute,
     * so the first reconstruction of a live session is not drawn at a few metres per screen.
     */
    public static Rectangle2D atLeast(Rectangle2D b) {
        double min = 40;
        double w = Math.max(b.getWidth(), min);
        double h = Math.max(b.getHeight(), min);
        return new Rectangle2D.Double(b.getCenterX() - w / 2, b.getCenterY() - h / 2, w, h);
    }

    /** The index of the last step at or before {@code timeS}, or -1 before the first step. */
    public static int stepAt(Trajectory t, double timeS) {
        int lo = 0;
        int hi = t.count() - 1;
        int best = -1;
        while (lo <= hi) {
            int mid = (lo + hi) >>> 1;
            if (t.timeS()[mid] <= timeS) {
                best = mid;
                lo = mid + 1;
            } else {
                hi = mid - 1;
            }
        }
        return best;
    }

    public static Point2D positionAt(Trajectory t, double timeS) {
        int i = stepAt(t, timeS);
        return i < 0
                ? new Point2D.Double(t.startEast(), t.startNorth())
                : new Point2D.Double(t.east()[i], t.north()[i]);
    }

    /**
     * @param cursorTimeS the linked time cursor, s since the session start, or NaN for none
     */
    public static void paint(
            Graphics2D g,
            int width,
            int height,
            Viewport vp,
            Palette p,
            Trajectory t,
            List<Stop> stops,
            MapBackdrop map,
            double cursorTimeS) {
        paint(g, width, height, vp, p, t, stops, map, cursorTimeS, false);
    }

    /** {@code draft}: the quicker drawing used while a knob is being dragged. */
    public static void paint(
            Graphics2D g,
            int width,
            int height,
            Viewport vp,
            Palette p,
            Trajectory t,
            List<Stop> stops,
            MapBackdrop map,
            double cursorTimeS,
            boolean draft) {
        paint(g, width, height, vp, p, t, stops, map, cursorTimeS, draft, null);
    }

    /** {@code loop}: the misclosure a loop closure removed from {@code t}, or null when the loop is open. */
    public static void paint(
            Graphics2D g,
            int width,
            int height,
            Viewport vp,
            Palette p,
            Trajectory t,
            List<Stop> stops,
            MapBackdrop map,
            double cursorTimeS,
            boolean draft,
            LoopMark loop) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setColor(p.background());
        g.fillRect(0, 0, width, height);
        Font base = g.getFont();
        if (map != null) {
            map.paint(g, vp, p, width, height);
        } else {
            grid(g, width, height, vp, p);
        }
        if (t == null) {
            decorations(g, width, height, vp, p, map);
            return;
        }
        Path2D.Float solid = new Path2D.Float(Path2D.WIND_NON_ZERO, 1024);
        Path2D.Float dashed = new Path2D.Float();
        Path2D.Float bridged = new Path2D.Float();
        simplify(t, vp, draft ? DRAFT_TOLERANCE_PX : TOLERANCE_PX, solid, dashed, bridged);
        paintDisturbances(g, vp, p, t);
        if (map != null && !draft) {
            g.setColor(Palette.alpha(p.background(), 0.7));
            g.setStroke(new BasicStroke(5f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_BEVEL));
            g.draw(solid); // a halo keeps the line readable over a busy map
        }
        g.setColor(p.received());
        g.setStroke(new BasicStroke(2.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_BEVEL));
        g.draw(solid);
        g.setColor(p.interpolated());
        g.setStroke(new BasicStroke(2.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_BEVEL, 10f, new float[] {8f, 6f}, 0f));
        g.draw(dashed);
        // bridged over a disturbance: the heading is the undisturbed neighbours', not measured
        g.setColor(p.disturbed());
        g.setStroke(new BasicStroke(2.6f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_BEVEL, 10f, new float[] {3f, 3f}, 0f));
        g.draw(bridged);
        paintStops(g, vp, p, t, stops);
        g.setFont(base);
        double sx = vp.toScreenX(t.startEast());
        double sy = vp.toScreenY(t.startNorth());
        double ex = vp.toScreenX(t.endEast());
        double ey = vp.toScreenY(t.endNorth());
        if (loop != null) {
            misclosure(g, vp, p, loop, sx, sy, width, height);
            g.setFont(base);
        }
        if (Math.hypot(ex - sx, ey - sy) < 1.5) {
            // the walk ends where it starts (a closed loop): one marker, S ringed in the end's colour
            marker(g, sx, sy, p, true);
            g.setColor(p.background());
            g.setStroke(new BasicStroke(4.5f));
            g.draw(new Ellipse2D.Double(sx - 12, sy - 12, 24, 24));
            g.setColor(p.end());
            g.setStroke(new BasicStroke(2.5f));
            g.draw(new Ellipse2D.Double(sx - 12, sy - 12, 24, 24));
        } else {
            marker(g, sx, sy, p, true);
            marker(g, ex, ey, p, false);
        }
        if (!Double.isNaN(cursorTimeS)) {
            Point2D c = positionAt(t, cursorTimeS);
            double cx = vp.toScreenX(c.getX());
            double cy = vp.toScreenY(c.getY());
            g.setColor(p.cursor());
            g.setStroke(Palette.solid(2f));
            g.draw(new Ellipse2D.Double(cx - 9, cy - 9, 18, 18));
            g.drawLine((int) cx - 13, (int) cy, (int) cx - 5, (int) cy);
            g.drawLine((int) cx + 5, (int) cy, (int) cx + 13, (int) cy);
        }
        g.setFont(base);
        decorations(g, width, height, vp, p, map);
    }

    /** Scale bar, north arrow, the map's name and the coordinates along the edges, at screen size. */
    static void decorations(Graphics2D g, int width, int height, Viewport vp, Palette p, MapBackdrop map) {
        List<Rectangle2D> corners = new java.util.ArrayList<>();
        corners.add(MapDecorations.scaleBar(g, vp, p, height));
        corners.add(MapDecorations.northArrow(g, p, width));
        if (map != null) {
            corners.add(MapDecorations.legend(g, p, width, height, map.name(), map.detail()));
        }
        MapDecorations.coordinates(g, vp, p, width, height, corners);
    }

    /**
     * The control points over the walk {@code t}: a dashed link from where the walk is at each point's time
     * to the cross where the operator put it, with the residual (metres between the two) beside the cross.
     */
    public static void controlPoints(Graphics2D g, Viewport vp, Palette p, Trajectory t, List<ControlPoint> points) {
        g.setColor(p.cursor());
        for (ControlPoint cp : points) {
            Point2D from = positionAt(t, cp.timeS());
            Point2D to = new Point2D.Double(cp.position().east(), cp.position().north());
            controlPointLink(g, vp, from, to);
            residualLabel(g, vp, p, to, from.distance(to));
        }
    }

    /** The residual beside a control point's cross, in the current colour on a veil of the background. */
    private static void residualLabel(Graphics2D g, Viewport vp, Palette p, Point2D toW, double metres) {
        Font f = g.getFont();
        g.setFont(f.deriveFont(Font.PLAIN, f.getSize2D() - 1f));
        FontMetrics fm = g.getFontMetrics();
        String s = String.format("%.2f m", metres);
        int x = (int) vp.toScreenX(toW.getX()) + 10;
        int y = (int) vp.toScreenY(toW.getY()) - 8;
        Color c = g.getColor();
        g.setColor(Palette.alpha(p.background(), 0.85));
        g.fillRoundRect(x - 3, y - fm.getAscent(), fm.stringWidth(s) + 6, fm.getHeight(), 6, 6);
        g.setColor(c);
        g.drawString(s, x, y);
        g.setFont(f);
    }

    /** A control point's link, in the current colour: a ring on the walk, a dashed line, the cross (world points). */
    public static void controlPointLink(Graphics2D g, Viewport vp, Point2D fromW, Point2D toW) {
        double fx = vp.toScreenX(fromW.getX());
        double fy = vp.toScreenY(fromW.getY());
        double tx = vp.toScreenX(toW.getX());
        double ty = vp.toScreenY(toW.getY());
        g.setStroke(Palette.dashed(1.5f));
        g.draw(new Line2D.Double(fx, fy, tx, ty));
        g.setStroke(Palette.solid(2f));
        g.draw(new Ellipse2D.Double(fx - 4, fy - 4, 8, 8));
        g.draw(new Line2D.Double(tx - 7, ty, tx + 7, ty));
        g.draw(new Line2D.Double(tx, ty - 7, tx, ty + 7));
    }

    /** Band under a disturbed stretch, px: wide enough to see under the 2.2 px line at any zoom. */
    static final float DISTURBANCE_BAND_PX = 11f;

    /**
     * The magnetically disturbed stretches shaded under the walk: a translucent band along each run of
     * disturbed steps, from the position before its first step to its last. Points closer than a pixel to the
     * last one drawn are skipped, as for the walk itself.
     */
    static void paintDisturbances(Graphics2D g, Viewport vp, Palette p, Trajectory t) {
        int n = t.count();
        boolean[] d = t.disturbed();
        Path2D.Float band = new Path2D.Float();
        boolean open = false;
        double lx = 0;
        double ly = 0;
        for (int i = 0; i < n; i++) {
            if (!d[i]) {
                open = false;
                continue;
            }
            double x = vp.toScreenX(t.east()[i]);
            double y = vp.toScreenY(t.north()[i]);
            if (!open) {
                double px = vp.toScreenX(i == 0 ? t.startEast() : t.east()[i - 1]);
                double py = vp.toScreenY(i == 0 ? t.startNorth() : t.north()[i - 1]);
                band.moveTo((float) px, (float) py);
                lx = px;
                ly = py;
                open = true;
            }
            boolean runEnds = i == n - 1 || !d[i + 1];
            if (runEnds || Math.abs(x - lx) + Math.abs(y - ly) >= 1) {
                band.lineTo((float) x, (float) y);
                lx = x;
                ly = y;
            }
        }
        if (band.getCurrentPoint() == null) {
            return;
        }
        g.setColor(Palette.alpha(p.disturbed(), p.dark() ? 0.5 : 0.32));
        g.setStroke(new BasicStroke(DISTURBANCE_BAND_PX, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(band);
    }

    private static void paintStops(Graphics2D g, Viewport vp, Palette p, Trajectory t, List<Stop> stops) {
        g.setFont(MapDecorations.text(g.getFont()));
        FontMetrics fm = g.getFontMetrics();
        for (Stop s : stops) {
            Point2D w = positionAt(t, s.startS());
            double x = vp.toScreenX(w.getX());
            double y = vp.toScreenY(w.getY());
            double r = 4 + Math.min(6, Math.sqrt(s.durationS()) / 2);
            g.setColor(Palette.alpha(p.stop(), 0.85));
            g.fill(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r));
            g.setColor(p.background());
            g.setStroke(new BasicStroke(1.2f));
            g.draw(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r));
            if (s.durationS() >= 10) {
                String label = Format.duration(s.durationS());
                g.setColor(Palette.alpha(p.background(), 0.75));
                g.fillRoundRect(
                        (int) (x + r + 2),
                        (int) y - fm.getAscent() + 3,
                        fm.stringWidth(label) + 6,
                        fm.getHeight() - 2,
                        6,
                        6);
                g.setColor(p.text());
                g.drawString(label, (int) (x + r + 5), (int) y + 3);
            }
        }
    }

    /**
     * The loop closure's correction: the end marker's square outlined where the open walk ended and an
     * arrow from there to the start, with the misclosure's length beyond the open end. A gap too small
     * for an arrow between the markers (a few metres over a whole stadium) gets its label up-right of the
     * start instead, on a leader line, and the outline only where the start's ring does not hide it.
     */
    private static void misclosure(
            Graphics2D g, Viewport vp, Palette p, LoopMark m, double sx, double sy, int width, int height) {
        double ox = vp.toScreenX(m.openEndEast());
        double oy = vp.toScreenY(m.openEndNorth());
        double dx = sx - ox;
        double dy = sy - oy;
        double d = Math.hypot(dx, dy);
        Color c = p.end();
        Stroke halo = new BasicStroke(4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
        double ring = 14; // the start marker with its "closed" ring, plus a pixel
        if (d > ring) {
            Rectangle2D box = new Rectangle2D.Double(ox - 6, oy - 6, 12, 12);
            g.setColor(Palette.alpha(p.background(), 0.8));
            g.setStroke(halo);
            g.draw(box);
            g.setColor(c);
            g.setStroke(
                    new BasicStroke(1.6f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {3f, 2f}, 0f));
            g.draw(box);
        }
        g.setFont(MapDecorations.text(g.getFont()));
        FontMetrics fm = g.getFontMetrics();
        String text = String.format("misclosure %.2f m removed", m.misclosureM());
        int w = fm.stringWidth(text) + 10;
        int h = fm.getHeight() + 2;
        double bx;
        double by;
        if (d > 9 + ring + 10) {
            double ux = dx / d;
            double uy = dy / d;
            double x0 = ox + ux * 9;
            double y0 = oy + uy * 9;
            double x1 = sx - ux * ring;
            double y1 = sy - uy * ring;
            Line2D shaft = new Line2D.Double(x0, y0, x1 - ux * 6, y1 - uy * 6);
            g.setColor(Palette.alpha(p.background(), 0.8));
            g.setStroke(halo);
            g.draw(shaft);
            g.setColor(c);
            g.setStroke(new BasicStroke(1.6f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER));
            g.draw(shaft);
            Path2D.Double head = new Path2D.Double();
            head.moveTo(x1, y1);
            head.lineTo(x1 - ux * 8 - uy * 4, y1 - uy * 8 + ux * 4);
            head.lineTo(x1 - ux * 8 + uy * 4, y1 - uy * 8 - ux * 4);
            head.closePath();
            g.fill(head);
            // beyond the open end, away from the start
            double ax = ox - ux * 14;
            double ay = oy - uy * 14;
            bx = ux <= 0 ? ax : ax - w;
            by = Math.abs(uy) < 0.4 ? ay - h / 2.0 : uy <= 0 ? ay : ay - h;
        } else {
            // up-right of the start, on a leader from its ring
            bx = sx + 26;
            by = sy - 26 - h;
            g.setColor(Palette.alpha(p.background(), 0.8));
            g.setStroke(halo);
            g.draw(new Line2D.Double(sx + ring * 0.71, sy - ring * 0.71, bx, by + h));
            g.setColor(c);
            g.setStroke(new BasicStroke(1.2f));
            g.draw(new Line2D.Double(sx + ring * 0.71, sy - ring * 0.71, bx, by + h));
        }
        // inside the view, even when the open end is near its edge
        bx = Math.max(4, Math.min(width - w - 4, bx));
        by = Math.max(4, Math.min(height - h - 4, by));
        RoundRectangle2D label = new RoundRectangle2D.Double(bx, by, w, h, 6, 6);
        g.setColor(Palette.alpha(p.background(), 0.9));
        g.fill(label);
        g.setColor(c);
        g.setStroke(new BasicStroke(1.2f));
        g.draw(label);
        g.setColor(p.text());
        g.drawString(text, (float) bx + 5, (float) by + 1 + fm.getAscent());
    }

    private static void marker(Graphics2D g, double x, double y, Palette p, boolean start) {
        int r = MARKER_RADIUS_PX;
        g.setColor(start ? p.start() : p.end());
        if (start) {
            g.fillOval((int) x - r, (int) y - r, 2 * r, 2 * r);
        } else {
            g.fillRect((int) x - r + 1, (int) y - r + 1, 2 * r - 2, 2 * r - 2);
        }
        g.setColor(p.background());
        g.setStroke(new BasicStroke(2f));
        if (start) {
            g.drawOval((int) x - r, (int) y - r, 2 * r, 2 * r);
        } else {
            g.drawRect((int) x - r + 1, (int) y - r + 1, 2 * r - 2, 2 * r - 2);
        }
        Font base = g.getFont();
        g.setFont(base.deriveFont(Font.BOLD, 11f));
        String s = start ? "S" : "E";
        FontMetrics fm = g.getFontMetrics();
        g.drawString(s, (int) x - fm.stringWidth(s) / 2, (int) y + fm.getAscent() / 2 - 1);
        g.setFont(base);
    }

    /**
     * Builds the screen paths, received steps into {@code solid} and interpolated ones into
     * {@code dashed}, keeping only the vertices needed to stay within {@code tol} pixels of every
     * step position (a streaming "cone" simplification: a point is skipped while some ray from the
     * last kept vertex passes within {@code tol / 2} of all points since and the walk keeps moving
     * away from that vertex; the segment then drawn to the last such point stays within {@code tol}
     * of them). A smooth walk of 25 000 steps becomes a few hundred segments, which is what makes a
     * repaint per knob move cheap.
     */
    static void simplify(Trajectory t, Viewport vp, double tol, Path2D.Float solid, Path2D.Float dashed) {
        simplify(t, vp, tol, solid, dashed, solid);
    }

    /** As above, with the bridged steps (headings bridged over a magnetic disturbance) into {@code bridgedPath}. */
    static void simplify(
            Trajectory t, Viewport vp, double tol, Path2D.Float solid, Path2D.Float dashed, Path2D.Float bridgedPath) {
        int n = t.count();
        double[] e = t.east();
        double[] no = t.north();
        boolean[] interp = t.interpolated();
        boolean[] bridged = t.bridged();
        double ax = vp.toScreenX(t.startEast());
        double ay = vp.toScreenY(t.startNorth());
        double px = ax;
        double py = ay;
        double lo = Double.NEGATIVE_INFINITY;
        double hi = Double.POSITIVE_INFINITY;
        double far = 0;
        double half0 = tol / 2;
        boolean open = false;
        for (int i = 0; i < n; i++) {
            double x = vp.toScreenX(e[i]);
            double y = vp.toScreenY(no[i]);
            Path2D.Float path = interp[i] ? dashed : bridged[i] ? bridgedPath : solid;
            boolean styleEnds = i == n - 1 || interp[i + 1] != interp[i] || bridged[i + 1] != bridged[i];
            double dx = x - ax;
            double dy = y - ay;
            double d = Math.hypot(dx, dy);
            boolean fits = d >= far;
            if (fits && d > half0) {
                double ang = Math.atan2(dy, dx);
                double half = Math.asin(half0 / d);
                double base = Double.isInfinite(lo) ? ang : (lo + hi) / 2;
                // unwrap the angle next to the current cone
                while (ang - base > Math.PI) {
                    ang -= 2 * Math.PI;
                }
                while (ang - base < -Math.PI) {
                    ang += 2 * Math.PI;
                }
                double nlo = Math.max(lo, ang - half);
                double nhi = Math.min(hi, ang + half);
                if (nlo > nhi) {
                    fits = false;
                } else {
                    lo = nlo;
                    hi = nhi;
                }
            }
            if (!fits) {
                // the previous point becomes a vertex; the cone restarts from it
                if (!open) {
                    path.moveTo((float) ax, (float) ay);
                    open = true;
                }
                path.lineTo((float) px, (float) py);
                ax = px;
                ay = py;
                dx = x - ax;
                dy = y - ay;
                d = Math.hypot(dx, dy);
                if (d > half0) {
                    double ang = Math.atan2(dy, dx);
                    double half = Math.asin(half0 / d);
                    lo = ang - half;
                    hi = ang + half;
                } else {
                    lo = Double.NEGATIVE_INFINITY;
                    hi = Double.POSITIVE_INFINITY;
                }
            }
            far = Math.max(far, d);
            if (!fits) {
                far = d;
            }
            px = x;
            py = y;
            if (styleEnds) {
                if (!open) {
                    path.moveTo((float) ax, (float) ay);
                }
                path.lineTo((float) x, (float) y);
                open = false;
                ax = x;
                ay = y;
                far = 0;
                lo = Double.NEGATIVE_INFINITY;
                hi = Double.POSITIVE_INFINITY;
            }
        }
    }

    /** The smallest 1-2-5 step of at least {@code min}. */
    static double niceStep(double min) {
        double pow = Math.pow(10, Math.floor(Math.log10(Math.max(min, 1e-6))));
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * pow >= min) {
                return m * pow;
            }
        }
        return 10 * pow;
    }

    private static void grid(Graphics2D g, int width, int height, Viewport vp, Palette p) {
        double spacing = niceStep(40 / vp.scale());
        g.setColor(p.grid());
        g.setStroke(new BasicStroke(1f));
        Point2D tl = vp.toWorld(0, 0);
        Point2D br = vp.toWorld(width, height);
        for (double e = Math.floor(tl.getX() / spacing) * spacing; e <= br.getX(); e += spacing) {
            int x = (int) Math.round(vp.toScreenX(e));
            g.drawLine(x, 0, x, height);
        }
        for (double n = Math.floor(br.getY() / spacing) * spacing; n <= tl.getY(); n += spacing) {
            int y = (int) Math.round(vp.toScreenY(n));
            g.drawLine(0, y, width, y);
        }
    }
}
