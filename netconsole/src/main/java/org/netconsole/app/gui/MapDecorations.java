package org.netconsole.app.gui;

import java.awt.BasicStroke;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Polygon;
import org.netconsole.app.session.Format;

/** Scale bar and north arrow, shared by the map views. */
final class MapDecorations {
    private MapDecorations() {
    }

    /** A 1-2-5 scale bar about 120 px long at the bottom left. */
    static void scaleBar(Graphics2D g, Viewport vp, Palette p, int height) {
        double target = 120 / vp.scale();
        double pow = Math.pow(10, Math.floor(Math.log10(target)));
        double len = pow;
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * pow <= target) {
                len = m * pow;
            }
        }
        int px = (int) Math.round(len * vp.scale());
        int x = 14;
        int y = height - 18;
        g.setFont(g.getFont().deriveFont(Font.PLAIN, g.getFont().getSize2D() - 1));
        FontMetrics fm = g.getFontMetrics();
        String label = Format.metres(len);
        // on a veil of the background: a map's own grid labels may lie under the bar
        g.setColor(Palette.alpha(p.background(), 0.85));
        g.fillRoundRect(x - 6, y - fm.getAscent() - 2, px + fm.stringWidth(label) + 18, fm.getAscent() + 10, 6, 6);
        g.setStroke(new BasicStroke(2f));
        g.setColor(p.text());
        g.drawLine(x, y, x + px, y);
        g.drawLine(x, y - 5, x, y + 1);
        g.drawLine(x + px, y - 5, x + px, y + 1);
        g.drawString(label, x + px + 6, y + 4);
    }

    static void northArrow(Graphics2D g, Palette p, int width) {
        int cx = width - 24;
        int cy = 30;
        Polygon arrow = new Polygon(new int[] {cx, cx + 7, cx, cx - 7}, new int[] {cy - 14, cy + 8, cy + 3, cy + 8}, 4);
        g.setColor(p.text());
        g.fillPolygon(arrow);
        g.setFont(g.getFont().deriveFont(Font.BOLD));
        FontMetrics fm = g.getFontMetrics();
        g.drawString("N", cx - fm.stringWidth("N") / 2, cy - 17);
    }
}
