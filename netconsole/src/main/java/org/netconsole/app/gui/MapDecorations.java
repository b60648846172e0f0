package org.netconsole.app.gui;

import java.awt.BasicStroke;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.app.session.Format;
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.Viewport;

/**
 * What the map views draw over the map at screen size, whatever the zoom: scale bar (bottom left),
 * north arrow (top right), the map's name (bottom right) and coordinates along the left and bottom
 * edges. Text is at least {@value #MIN_TEXT_PX} px (scaled with the screen on HiDPI). Each returns the
 * box it took, so node labels keep off it.
 */
final class MapDecorations {
    /** Smallest text on a map, at 1x: readable at arm's length. */
    static final float MIN_TEXT_PX = 12f;

    private MapDecorations() {}

    /** The map text font: the view's font one point smaller, never under {@link #MIN_TEXT_PX}. */
    static Font text(Font base) {
        return base.deriveFont(Font.PLAIN, Math.max(MIN_TEXT_PX, base.getSize2D() - 1));
    }

    /** A 1-2-5 scale bar about 120 px long at the bottom left; returns its box. */
    static Rectangle2D scaleBar(Graphics2D g, Viewport vp, Palette p, int height) {
        double target = 120 / vp.scale();
        double pow = Math.pow(10, Math.floor(Math.log10(target)));
        double len = pow;
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * pow <= target) {
                len = m * pow;
            }
        }
        Font base = g.getFont();
        g.setFont(text(base));
        FontMetrics fm = g.getFontMetrics();
        int px = (int) Math.round(len * vp.scale());
        int x = 14;
        int y = height - 16;
        String label = Format.metres(len);
        Rectangle2D box = new Rectangle2D.Double(
                x - 6, y - fm.getAscent() - 2, px + fm.stringWidth(label) + 18, fm.getHeight() + 6);
        backing(g, p, box);
        g.setStroke(new BasicStroke(2f));
        g.setColor(p.text());
        g.drawLine(x, y, x + px, y);
        g.drawLine(x, y - 5, x, y + 1);
        g.drawLine(x + px, y - 5, x + px, y + 1);
        g.drawString(label, x + px + 6, y + fm.getAscent() / 2 - 1);
        g.setFont(base);
        return box;
    }

    /** The north arrow at the top right; returns its box. */
    static Rectangle2D northArrow(Graphics2D g, Palette p, int width) {
        int cx = width - 24;
        int cy = 32;
        Font base = g.getFont();
        Polygon arrow = new Polygon(new int[] {cx, cx + 7, cx, cx - 7}, new int[] {cy - 14, cy + 8, cy + 3, cy + 8}, 4);
        g.setColor(p.text());
        g.fillPolygon(arrow);
        g.setFont(text(base).deriveFont(Font.BOLD));
        FontMetrics fm = g.getFontMetrics();
        g.drawString("N", cx - fm.stringWidth("N") / 2, cy - 17);
        g.setFont(base);
        return new Rectangle2D.Double(cx - 12, cy - 17 - fm.getAscent(), 24, fm.getAscent() + 30);
    }

    /** The map's name in a box at the bottom right (its sidecar's name: the image carries no text); returns the box. */
    static Rectangle2D legend(Graphics2D g, Palette p, int width, int height, String name, String detail) {
        Font base = g.getFont();
        Font bold = text(base).deriveFont(Font.BOLD);
        Font plain = text(base);
        g.setFont(bold);
        FontMetrics fb = g.getFontMetrics();
        FontMetrics fp = g.getFontMetrics(plain);
        int w = Math.max(fb.stringWidth(name), detail == null ? 0 : fp.stringWidth(detail)) + 16;
        w = Math.min(w, Math.max(120, width / 2));
        int h = fb.getHeight() + (detail == null ? 0 : fp.getHeight()) + 8;
        Rectangle2D box = new Rectangle2D.Double(width - w - 10, height - h - 8, w, h);
        backing(g, p, box);
        g.setColor(p.text());
        g.drawString(elide(name, fb, w - 16), (float) box.getX() + 8, (float) box.getY() + 4 + fb.getAscent());
        if (detail != null) {
            g.setFont(plain);
            g.setColor(p.textDim());
            g.drawString(
                    elide(detail, fp, w - 16),
                    (float) box.getX() + 8,
                    (float) box.getY() + 4 + fb.getHeight() + fp.getAscent());
        }
        g.setFont(base);
        return box;
    }

    /**
     * Coordinates in metres east along the bottom edge and north along the left one, every 1-2-5 step of at
     * least 90 px, kept off {@code avoid} (the scale bar, the legend); returns the boxes taken.
     */
    static List<Rectangle2D> coordinates(
            Graphics2D g, Viewport vp, Palette p, int width, int height, List<Rectangle2D> avoid) {
        List<Rectangle2D> taken = new ArrayList<>();
        Font base = g.getFont();
        g.setFont(text(base));
        FontMetrics fm = g.getFontMetrics();
        double step = TrajectoryPainter.niceStep(90 / vp.scale());
        Point2D tl = vp.toWorld(0, 0);
        Point2D br = vp.toWorld(width, height);
        for (double e = Math.ceil(tl.getX() / step) * step; e <= br.getX(); e += step) {
            String s = number(e) + " m E";
            double x = vp.toScreenX(e) - fm.stringWidth(s) / 2.0;
            Rectangle2D box = new Rectangle2D.Double(
                    x - 3, height - fm.getHeight() - 4, fm.stringWidth(s) + 6, fm.getHeight() + 2);
            draw(g, p, fm, s, box, width, height, avoid, taken);
        }
        for (double n = Math.ceil(br.getY() / step) * step; n <= tl.getY(); n += step) {
            String s = number(n) + " m N";
            double y = vp.toScreenY(n);
            Rectangle2D box =
                    new Rectangle2D.Double(4, y - fm.getHeight() / 2.0 - 1, fm.stringWidth(s) + 6, fm.getHeight() + 2);
            draw(g, p, fm, s, box, width, height, avoid, taken);
        }
        g.setFont(base);
        return taken;
    }

    private static void draw(
            Graphics2D g,
            Palette p,
            FontMetrics fm,
            String s,
            Rectangle2D box,
            int width,
            int height,
            List<Rectangle2D> avoid,
            List<Rectangle2D> taken) {
        if (box.getMinX() < 0 || box.getMaxX() > width || box.getMinY() < 0 || box.getMaxY() > height) {
            return;
        }
        for (Rectangle2D a : avoid) {
            if (a.intersects(box)) {
                return;
            }
        }
        for (Rectangle2D t : taken) {
            if (t.intersects(box)) {
                return;
            }
        }
        backing(g, p, box);
        g.setColor(p.textDim());
        g.drawString(s, (float) box.getX() + 3, (float) (box.getY() + 1 + fm.getAscent()));
        taken.add(box);
    }

    /** A translucent rounded box of the background under text, so it reads over a busy map. */
    static void backing(Graphics2D g, Palette p, Rectangle2D box) {
        g.setColor(Palette.alpha(p.background(), 0.8));
        g.fill(new RoundRectangle2D.Double(box.getX(), box.getY(), box.getWidth(), box.getHeight(), 6, 6));
    }

    private static String number(double v) {
        return Math.abs(v - Math.rint(v)) < 1e-9 ? Long.toString(Math.round(v)) : String.format("%.1f", v);
    }

    static String elide(String s, FontMetrics fm, int w) {
        if (fm.stringWidth(s) <= w) {
            return s;
        }
        String e = s;
        while (e.length() > 1 && fm.stringWidth(e + "...") > w) {
            e = e.substring(0, e.length() - 1);
        }
        return e + "...";
    }
}
