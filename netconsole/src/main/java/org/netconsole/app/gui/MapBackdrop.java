package org.netconsole.app.gui;

import java.awt.AlphaComposite;
import java.awt.Color;
import java.awt.Composite;
import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;

/**
 * A map image placed in world metres (its sidecar's transform), drawn under a view. In dark mode
 * it is dimmed with a translucent veil of the background, never inverted, so its colours still read.
 *
 * @param image the bitmap
 * @param world the rectangle it covers, metres east/north (x = west edge, y = south edge)
 * @param name  shown in the legend
 */
public record MapBackdrop(BufferedImage image, Rectangle2D world, String name) {

    public void paint(Graphics2D g, Viewport vp, Palette p) {
        int x0 = (int) Math.round(vp.toScreenX(world.getMinX()));
        int y0 = (int) Math.round(vp.toScreenY(world.getMaxY()));
        int x1 = (int) Math.round(vp.toScreenX(world.getMaxX()));
        int y1 = (int) Math.round(vp.toScreenY(world.getMinY()));
        g.drawImage(image, x0, y0, x1 - x0, y1 - y0, null);
        if (p.mapDim() > 0) {
            Composite c = g.getComposite();
            g.setComposite(AlphaComposite.getInstance(AlphaComposite.SRC_OVER, p.mapDim()));
            g.setColor(new Color(p.background().getRGB()));
            g.fillRect(x0, y0, x1 - x0, y1 - y0);
            g.setComposite(c);
        }
    }
}
