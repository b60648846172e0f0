package org.netconsole.app.gui;

import java.awt.AlphaComposite;
import java.awt.Composite;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.AffineTransform;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.PixelTransform;
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.Viewport;

/**
 * A map image placed by its sidecar's pixel/metre transform, drawn under a view. The drawn layer
 * is cached per viewport, size and theme (GpsPrune's way): a knob change repaints only the overlay.
 * In dark mode the image is dimmed with a veil of the background, never inverted. EDT only.
 */
public final class MapBackdrop {
    private final GeoMap map;
    private final Rectangle2D world;
    private BufferedImage cache;
    private Viewport cachedVp;
    private Palette cachedPalette;

    public MapBackdrop(GeoMap map) {
        this.map = map;
        Rectangle2D r = null;
        for (LocalPoint c : map.definition().corners()) {
            if (r == null) {
                r = new Rectangle2D.Double(c.east(), c.north(), 0, 0);
            } else {
                r.add(c.east(), c.north());
            }
        }
        this.world = r;
    }

    public GeoMap map() {
        return map;
    }

    public String name() {
        return map.definition().name();
    }

    /** How far the map can be trusted, for its legend: "georeferenced" or "local metres". */
    public String detail() {
        return map.definition().hasAnchor() ? "georeferenced (lat/lon)" : "local metres";
    }

    /** The metres the image covers (its corners' bounding box). */
    public Rectangle2D world() {
        return (Rectangle2D) world.clone();
    }

    public void paint(Graphics2D g, Viewport vp, Palette p, int width, int height) {
        // the layer is drawn at the device's pixels (2 per unit under uiScale 2), not stretched
        double dev = Math.max(1, g.getTransform().getScaleX());
        if (cache == null
                || cache.getWidth() != (int) Math.ceil(width * dev)
                || cache.getHeight() != (int) Math.ceil(height * dev)
                || !vp.equals(cachedVp)
                || p != cachedPalette) {
            cache = render(vp, p, width, height, dev);
            cachedVp = vp;
            cachedPalette = p;
        }
        g.drawImage(cache, 0, 0, width, height, null);
    }

    private BufferedImage render(Viewport vp, Palette p, int width, int height, double dev) {
        BufferedImage out = new BufferedImage(
                Math.max(1, (int) Math.ceil(width * dev)),
                Math.max(1, (int) Math.ceil(height * dev)),
                BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = out.createGraphics();
        g.scale(dev, dev);
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        PixelTransform t = map.transform();
        double s = vp.scale();
        // pixel -> metres (sidecar) -> screen (viewport, y down)
        AffineTransform at = new AffineTransform(
                s * t.ex(), -s * t.nx(), s * t.ey(), -s * t.ny(), vp.originX() + s * t.e0(), vp.originY() - s * t.n0());
        g.drawImage(map.image(), at, null);
        if (p.mapDim() > 0) {
            Composite c = g.getComposite();
            g.setComposite(AlphaComposite.getInstance(AlphaComposite.SRC_ATOP, p.mapDim()));
            g.setColor(p.background());
            g.fillRect(0, 0, width, height);
            g.setComposite(c);
        }
        g.dispose();
        return out;
    }
}
