package org.netconsole.maps.draw;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.List;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.PixelPoint;
import org.netconsole.maps.PixelTransform;

/**
 * A north-up drawing surface in local metres for the bundled plans: shapes are given in metres
 * east/north, the canvas turns them into pixels with its {@link PixelTransform}. Text is drawn
 * upright in pixel space. Java2D only (no Swing); run headless. Not thread-safe.
 */
public final class PlanCanvas implements AutoCloseable {

    /** Label placement relative to its point. */
    public enum Anchor {
        CENTER,
        LEFT,
        RIGHT
    }

    private final BufferedImage image;
    private final Graphics2D g;
    private final PixelTransform transform;
    private final AffineTransform world;
    private final double metresPerPixel;

    /** A canvas covering east [minE, maxE] x north [minN, maxN] at {@code metresPerPixel}. */
    public PlanCanvas(double minE, double minN, double maxE, double maxN, double metresPerPixel) {
        int w = (int) Math.ceil((maxE - minE) / metresPerPixel);
        int h = (int) Math.ceil((maxN - minN) / metresPerPixel);
        this.metresPerPixel = metresPerPixel;
        this.image = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        this.transform = PixelTransform.similarity(
                new PixelPoint(-minE / metresPerPixel, maxN / metresPerPixel), metresPerPixel, 0);
        this.world = new AffineTransform(
                1 / metresPerPixel, 0, 0, -1 / metresPerPixel, -minE / metresPerPixel, maxN / metresPerPixel);
        this.g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setRenderingHint(RenderingHints.KEY_RENDERING, RenderingHints.VALUE_RENDER_QUALITY);
        g.setRenderingHint(RenderingHints.KEY_FRACTIONALMETRICS, RenderingHints.VALUE_FRACTIONALMETRICS_ON);
    }

    public BufferedImage image() {
        return image;
    }

    public PixelTransform transform() {
        return transform;
    }

    public double metresPerPixel() {
        return metresPerPixel;
    }

    public void background(Color c) {
        g.setTransform(new AffineTransform());
        g.setColor(c);
        g.fillRect(0, 0, image.getWidth(), image.getHeight());
    }

    /** Fills a shape given in metres. */
    public void fill(Shape metres, Color c) {
        g.setTransform(new AffineTransform());
        g.setColor(c);
        g.fill(world.createTransformedShape(metres));
    }

    /** Strokes a shape given in metres with a line {@code widthM} wide (at least one pixel). */
    public void stroke(Shape metres, Color c, double widthM) {
        stroke(metres, c, widthM, null);
    }

    public void stroke(Shape metres, Color c, double widthM, float[] dashM) {
        g.setTransform(new AffineTransform());
        g.setColor(c);
        float w = (float) Math.max(1.0, widthM / metresPerPixel);
        float[] dash = null;
        if (dashM != null) {
            dash = new float[dashM.length];
            for (int i = 0; i < dash.length; i++) {
                dash[i] = (float) (dashM[i] / metresPerPixel);
            }
        }
        g.setStroke(new BasicStroke(w, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, dash, 0f));
        g.draw(world.createTransformedShape(metres));
    }

    public void line(LocalPoint a, LocalPoint b, Color c, double widthM) {
        stroke(new Line2D.Double(a.east(), a.north(), b.east(), b.north()), c, widthM);
    }

    public static Path2D polygon(List<LocalPoint> pts) {
        Path2D p = new Path2D.Double();
        for (int i = 0; i < pts.size(); i++) {
            if (i == 0) {
                p.moveTo(pts.get(i).east(), pts.get(i).north());
            } else {
                p.lineTo(pts.get(i).east(), pts.get(i).north());
            }
        }
        p.closePath();
        return p;
    }

    /**
     * Upright text at a point given in metres, {@code sizeM} tall (cap height about 0.7 of it),
     * optionally with a halo so it stays readable over lines.
     */
    public void label(String text, LocalPoint at, double sizeM, Color c, boolean bold, Anchor anchor, Color halo) {
        labelPx(text, transform.toPixel(at), (float) (sizeM / metresPerPixel), c, bold, anchor, halo, 0);
    }

    /** Text rotated by {@code angleDeg} (counter-clockwise on the page) about its anchor point. */
    public void labelRotated(String text, LocalPoint at, double sizeM, Color c, boolean bold, double angleDeg) {
        labelPx(text, transform.toPixel(at), (float) (sizeM / metresPerPixel), c, bold, Anchor.CENTER, null, angleDeg);
    }

    /** Text at a pixel position, {@code sizePx} tall. */
    public void labelPx(
            String text,
            PixelPoint at,
            float sizePx,
            Color c,
            boolean bold,
            Anchor anchor,
            Color halo,
            double angleDeg) {
        AffineTransform t = new AffineTransform();
        t.translate(at.x(), at.y());
        t.rotate(Math.toRadians(-angleDeg));
        g.setTransform(t);
        g.setFont(new Font(Font.SANS_SERIF, bold ? Font.BOLD : Font.PLAIN, 1).deriveFont(sizePx));
        FontMetrics fm = g.getFontMetrics();
        float w = fm.stringWidth(text);
        float x = switch (anchor) {
            case CENTER -> -w / 2;
            case LEFT -> 0;
            case RIGHT -> -w;
        };
        float y = (fm.getAscent() - fm.getDescent()) / 2f;
        if (halo != null) {
            g.setColor(halo);
            Shape outline = g.getFont()
                    .createGlyphVector(g.getFontRenderContext(), text)
                    .getOutline(x, y);
            g.setStroke(new BasicStroke(Math.max(2f, sizePx / 6f), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(outline);
        }
        g.setColor(c);
        g.drawString(text, x, y);
        g.setTransform(new AffineTransform());
    }

    /** Width in pixels of {@code text} at {@code sizePx}. */
    public int textWidthPx(String text, float sizePx, boolean bold) {
        g.setTransform(new AffineTransform());
        g.setFont(new Font(Font.SANS_SERIF, bold ? Font.BOLD : Font.PLAIN, 1).deriveFont(sizePx));
        return g.getFontMetrics().stringWidth(text);
    }

    /** Fills a rectangle in pixel space (title blocks). */
    public void fillPx(int x, int y, int w, int h, Color fill, Color border) {
        g.setTransform(new AffineTransform());
        g.setColor(fill);
        g.fillRect(x, y, w, h);
        if (border != null) {
            g.setColor(border);
            g.setStroke(new BasicStroke(1.5f));
            g.drawRect(x, y, w, h);
        }
    }

    /**
     * Survey-style grid: small crosses every {@code stepM} metres. No coordinate labels or title block
     * are drawn into the image: at the scale a view shows a whole plan they would be a few pixels high;
     * the views draw coordinates, scale bar and the map's name at screen size over it.
     */
    public void grid(double stepM, Color c) {
        LocalPoint lo = transform.toLocal(0, image.getHeight());
        LocalPoint hi = transform.toLocal(image.getWidth(), 0);
        double arm = 6 * metresPerPixel;
        for (double e = Math.ceil(lo.east() / stepM) * stepM; e <= hi.east(); e += stepM) {
            for (double n = Math.ceil(lo.north() / stepM) * stepM; n <= hi.north(); n += stepM) {
                line(new LocalPoint(e - arm, n), new LocalPoint(e + arm, n), c, metresPerPixel);
                line(new LocalPoint(e, n - arm), new LocalPoint(e, n + arm), c, metresPerPixel);
            }
        }
    }

    /** Size of annotation text in pixels: readable at 100 % zoom whatever the plan's scale. */
    public float textPx() {
        return (float) Math.max(12, Math.min(18, image.getWidth() / 80.0));
    }

    @Override
    public void close() {
        g.dispose();
    }
}
