package org.netconsole.listener.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntConsumer;
import javax.swing.JComponent;
import javax.swing.UIManager;
import org.netconsole.link.heard.NetMoteActivity;
import org.netconsole.listener.control.PaPower;
import org.netconsole.listener.map.Deployment;
import org.netconsole.maps.GeoMap;
import org.netconsole.maps.PixelTransform;
import org.netconsole.toolkit.PanZoom;
import org.netconsole.toolkit.Viewport;

/**
 * NetMotes on the deployment grid (SerialID id = 100*col + row), optionally over a map image; each
 * shows what it was last heard doing and its RF power. North is up. Click a NetMote to select it; drag to pan,
 * wheel to zoom, double-click to fit (the toolkit's {@link PanZoom}, as NetConsole's map views).
 * EDT only.
 */
final class NetMoteMap extends JComponent {
    // NetConsole's hues: received data, healthy link, stale / quiet node
    private static final Color STORING = org.netconsole.toolkit.Palette.LIGHT.received();
    private static final Color EXFIL = org.netconsole.toolkit.Palette.LIGHT.healthy();
    private static final Color OTHER = org.netconsole.toolkit.Palette.LIGHT.stale();
    private static final int R = 9;

    private final Deployment deployment;
    private final GeoMap map;
    private Map<Integer, NetMoteActivity> nodes = new LinkedHashMap<>();
    private int selected = -1;
    private final List<IntConsumer> selectionListeners = new ArrayList<>();
    private final PanZoom panZoom;
    // metres -> screen: fitted to the grid and the map, or as the operator panned and zoomed
    private Viewport vp = Viewport.IDENTITY;

    NetMoteMap(Deployment deployment, GeoMap map) {
        this.deployment = deployment;
        this.map = map;
        setPreferredSize(new Dimension(640, 480));
        setToolTipText("");
        panZoom = PanZoom.install(this);
        addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                int hit = hit(e.getX(), e.getY());
                select(hit);
            }
        });
    }

    void onSelect(IntConsumer l) {
        selectionListeners.add(l);
    }

    void select(int id) {
        selected = id;
        selectionListeners.forEach(l -> l.accept(id));
        repaint();
    }

    int selected() {
        return selected;
    }

    void setNodes(List<NetMoteActivity> heard) {
        Map<Integer, NetMoteActivity> m = new LinkedHashMap<>();
        for (int id : deployment.netmotes()) {
            m.put(id, null);
        }
        for (NetMoteActivity a : heard) {
            m.put(a.id(), a);
        }
        if (!m.keySet().equals(nodes.keySet())) {
            panZoom.refit(); // new NetMotes heard: show them all
        }
        nodes = m;
        repaint();
    }

    NetMoteActivity activity(int id) {
        return nodes.get(id);
    }

    private int hit(int x, int y) {
        for (int id : nodes.keySet()) {
            double sx = sx(deployment.east(id));
            double sy = sy(deployment.north(id));
            if ((x - sx) * (x - sx) + (y - sy) * (y - sy) <= (R + 4) * (R + 4)) {
                return id;
            }
        }
        return -1;
    }

    /** Where NetMote {@code id} is drawn now, in pixels. */
    java.awt.Point screen(int id) {
        return new java.awt.Point(
                (int) Math.round(sx(deployment.east(id))), (int) Math.round(sy(deployment.north(id))));
    }

    private double sx(double east) {
        return vp.toScreenX(east);
    }

    private double sy(double north) {
        return vp.toScreenY(north);
    }

    @Override
    public String getToolTipText(MouseEvent e) {
        int id = hit(e.getX(), e.getY());
        if (id < 0) {
            return PanZoom.TOOLTIP;
        }
        NetMoteActivity a = nodes.get(id);
        return String.format(
                "<html><b>NetMote %d</b> (col %d, row %d)<br>%s<br>RF power %s</html>",
                id,
                id / 100,
                id % 100,
                a == null ? "not heard" : "last heard " + ControlPanel.when(a) + ": " + a.lastActivity(),
                a == null ? "unknown" : PaPower.describe(a.rfPower()));
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        Color bg = UIManager.getColor("Panel.background");
        Color fg = UIManager.getColor("Label.foreground");
        g.setColor(bg == null ? Color.WHITE : bg);
        g.fillRect(0, 0, getWidth(), getHeight());
        vp = panZoom.fit(this::world, 30);
        if (map != null) {
            drawMap(g);
        }
        drawGrid(g, fg);
        Font base = getFont() == null ? new Font(Font.SANS_SERIF, Font.PLAIN, 12) : getFont();
        Font small = base.deriveFont(base.getSize2D() - 1f);
        for (Map.Entry<Integer, NetMoteActivity> e : nodes.entrySet()) {
            drawNode(g, e.getKey(), e.getValue(), base, small, fg);
        }
        drawScaleBar(g, fg, small);
        if (nodes.isEmpty()) {
            g.setColor(OTHER);
            g.setFont(base);
            String msg = "No NetMote heard yet. Connect to the sniffer or open a capture.";
            FontMetrics fm = g.getFontMetrics();
            g.drawString(msg, (getWidth() - fm.stringWidth(msg)) / 2, getHeight() / 2);
        }
        g.dispose();
    }

    /** The grid cells in use (plus a margin cell) and the whole map image, in metres. */
    private Rectangle2D world() {
        double minE = deployment.originEast();
        double maxE = minE + deployment.spacing();
        double minN = deployment.originNorth();
        double maxN = minN + deployment.spacing();
        boolean first = true;
        for (int id : nodes.keySet()) {
            double e = deployment.east(id);
            double n = deployment.north(id);
            if (first) {
                minE = maxE = e;
                minN = maxN = n;
                first = false;
            }
            minE = Math.min(minE, e);
            maxE = Math.max(maxE, e);
            minN = Math.min(minN, n);
            maxN = Math.max(maxN, n);
        }
        if (map != null) {
            // the whole map image in view, so the NetMotes are seen in their place
            PixelTransform t = map.transform();
            int w = map.image().getWidth();
            int h = map.image().getHeight();
            for (int[] c : new int[][] {{0, 0}, {w, 0}, {0, h}, {w, h}}) {
                var p = t.toLocal(c[0], c[1]);
                if (first) {
                    minE = maxE = p.east();
                    minN = maxN = p.north();
                    first = false;
                }
                minE = Math.min(minE, p.east());
                maxE = Math.max(maxE, p.east());
                minN = Math.min(minN, p.north());
                maxN = Math.max(maxN, p.north());
            }
        }
        double margin = deployment.spacing();
        minE -= margin;
        maxE += margin;
        minN -= margin;
        maxN += margin;
        return new Rectangle2D.Double(minE, minN, maxE - minE, maxN - minN);
    }

    private void drawMap(Graphics2D g) {
        PixelTransform t = map.transform();
        // image pixel -> metres is affine (east = ex*x + ey*y + e0, north = nx*x + ny*y + n0); then metres -> screen
        AffineTransform toMetres = new AffineTransform(t.ex(), t.nx(), t.ey(), t.ny(), t.e0(), t.n0());
        AffineTransform toScreen = new AffineTransform(vp.scale(), 0, 0, -vp.scale(), vp.originX(), vp.originY());
        toScreen.concatenate(toMetres);
        java.awt.Composite c = g.getComposite();
        g.setComposite(java.awt.AlphaComposite.getInstance(java.awt.AlphaComposite.SRC_OVER, 0.55f));
        g.drawImage(map.image(), toScreen, null);
        g.setComposite(c);
    }

    private void drawGrid(Graphics2D g, Color fg) {
        Color line = new Color(fg.getRed(), fg.getGreen(), fg.getBlue(), 28);
        g.setColor(line);
        g.setStroke(new BasicStroke(1f));
        double s = deployment.spacing();
        double e0 = vp.toWorld(0, 0).getX();
        double e1 = vp.toWorld(getWidth(), 0).getX();
        double n1 = vp.toWorld(0, 0).getY();
        double n0 = vp.toWorld(0, getHeight()).getY();
        for (double e = deployment.originEast() + Math.floor((e0 - deployment.originEast()) / s) * s; e <= e1; e += s) {
            g.drawLine((int) Math.round(sx(e)), 0, (int) Math.round(sx(e)), getHeight());
        }
        for (double n = deployment.originNorth() + Math.floor((n0 - deployment.originNorth()) / s) * s;
                n <= n1;
                n += s) {
            g.drawLine(0, (int) Math.round(sy(n)), getWidth(), (int) Math.round(sy(n)));
        }
    }

    private void drawNode(Graphics2D g, int id, NetMoteActivity a, Font base, Font small, Color fg) {
        double x = sx(deployment.east(id));
        double y = sy(deployment.north(id));
        Color c = a == null
                ? OTHER
                : a.lastActivity().startsWith("exfil")
                        ? EXFIL
                        : a.linesStored() > 0 || a.lastActivity().startsWith("receiving") ? STORING : OTHER;
        Ellipse2D dot = new Ellipse2D.Double(x - R, y - R, 2 * R, 2 * R);
        if (id == selected) {
            g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 60));
            g.fill(new Ellipse2D.Double(x - R - 6, y - R - 6, 2 * R + 12, 2 * R + 12));
        }
        if (a == null) {
            g.setColor(OTHER);
            g.setStroke(new BasicStroke(1.5f));
            g.draw(dot);
        } else {
            g.setColor(c);
            g.fill(dot);
        }
        // short labels so neighbours stay readable; the tooltip and the side panel say more
        String[] text = {
            Integer.toString(id),
            a == null ? "not heard" : "RF " + (a.rfPower() < 0 ? "?" : PaPower.describe(a.rfPower())),
            a != null && a.linesStored() > 0 ? String.format("%,d lines", a.linesStored()) : null
        };
        Font[] fonts = {base.deriveFont(Font.BOLD), small, small};
        Color[] colors = {fg, OTHER.darker(), OTHER.darker()};
        double cellPx = deployment.spacing() * vp.scale();
        boolean crowded = cellPx < 110;
        float lh = small.getSize2D() + 3;
        if (!crowded) {
            for (int i = 0; i < text.length; i++) {
                if (text[i] != null) {
                    g.setFont(fonts[i]);
                    g.setColor(colors[i]);
                    g.drawString(text[i], (float) (x + R + 4), (float) (y - 1 + i * lh));
                }
            }
            return;
        }
        // crowded grid: labels centred on the dot, above and below in turn along the row and column;
        // very crowded: the SerialID only (hover or select for the rest)
        boolean below = ((id / 100) + (id % 100)) % 2 == 1;
        int lines = cellPx < 48 ? 1 : text[2] == null ? 2 : 3;
        float top = below ? (float) (y + R + 4 + lh) : (float) (y - R - 6 - (lines - 1) * lh);
        Color bg = UIManager.getColor("Panel.background");
        for (int i = 0; i < lines; i++) {
            g.setFont(fonts[i]);
            FontMetrics fm = g.getFontMetrics();
            float tx = (float) (x - fm.stringWidth(text[i]) / 2.0);
            if (map != null && bg != null) {
                g.setColor(new Color(bg.getRed(), bg.getGreen(), bg.getBlue(), 200));
                g.fillRoundRect(
                        (int) tx - 3,
                        (int) (top + i * lh - fm.getAscent()),
                        fm.stringWidth(text[i]) + 6,
                        fm.getAscent() + fm.getDescent(),
                        6,
                        6);
            }
            g.setColor(colors[i]);
            g.drawString(text[i], tx, top + i * lh);
        }
    }

    private void drawScaleBar(Graphics2D g, Color fg, Font small) {
        double metres = deployment.spacing();
        int px = (int) Math.round(metres * vp.scale());
        int x = 16;
        int y = getHeight() - 16;
        g.setColor(fg);
        g.setStroke(new BasicStroke(2f));
        g.drawLine(x, y, x + px, y);
        g.drawLine(x, y - 4, x, y + 1);
        g.drawLine(x + px, y - 4, x + px, y + 1);
        g.setFont(small);
        g.drawString(String.format("%.0f m (grid spacing)", metres), x + px + 8, y + 4);
        // legend, right-aligned
        g.setFont(small);
        FontMetrics fm = g.getFontMetrics();
        String[] texts = {"stored dump lines", "exfiltrating", "heard, no dump", "not heard"};
        Color[] colors = {STORING, EXFIL, OTHER, null};
        int total = 0;
        for (String t : texts) {
            total += 13 + fm.stringWidth(t) + 18;
        }
        int lx = getWidth() - total - 8;
        int ly = 22;
        for (int i = 0; i < texts.length; i++) {
            lx = legend(g, lx, ly, colors[i], texts[i], fm);
        }
    }

    private static int legend(Graphics2D g, int x, int y, Color c, String text, FontMetrics fm) {
        Ellipse2D dot = new Ellipse2D.Double(x, y - 8, 9, 9);
        if (c == null) {
            g.setColor(OTHER);
            g.setStroke(new BasicStroke(1.2f));
            g.draw(dot);
        } else {
            g.setColor(c);
            g.fill(dot);
        }
        g.setColor(OTHER.darker());
        g.drawString(text, x + 13, y + 1);
        return x + 13 + fm.stringWidth(text) + 18;
    }
}
