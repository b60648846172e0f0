package org.netconsole.toolkit;

import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;

/**
 * World (metres east, north) to screen (pixels, y down) for the map views: fit, pan, zoom about a
 * point. Immutable; the views keep the current one. North is up, one scale for both axes.
 *
 * @param scale   pixels per metre
 * @param originX screen x of east = 0
 * @param originY screen y of north = 0
 */
public record Viewport(double scale, double originX, double originY) {
    public static final Viewport IDENTITY = new Viewport(1, 0, 0);

    /** Shows {@code world} (metres) centred in a {@code width} x {@code height} pixel area with a margin. */
    public static Viewport fit(Rectangle2D world, double width, double height, double marginPx) {
        double w = Math.max(world.getWidth(), 1);
        double h = Math.max(world.getHeight(), 1);
        double s = Math.min((width - 2 * marginPx) / w, (height - 2 * marginPx) / h);
        if (!(s > 0)) {
            s = 1;
        }
        double cx = world.getCenterX();
        double cy = world.getCenterY();
        return new Viewport(s, width / 2 - cx * s, height / 2 + cy * s);
    }

    public double toScreenX(double east) {
        return originX + east * scale;
    }

    public double toScreenY(double north) {
        return originY - north * scale;
    }

    public Point2D toWorld(double x, double y) {
        return new Point2D.Double((x - originX) / scale, (originY - y) / scale);
    }

    public Viewport pan(double dx, double dy) {
        return new Viewport(scale, originX + dx, originY + dy);
    }

    /** Zooms by {@code factor} keeping the world point under screen ({@code x}, {@code y}) in place. */
    public Viewport zoomAt(double x, double y, double factor) {
        double s = scale * factor;
        return new Viewport(s, x - (x - originX) * factor, y - (y - originY) * factor);
    }
}
