package org.netconsole.app.gui;

import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.util.LinkedHashMap;
import java.util.Map;
import org.netconsole.app.model.NavMoteInfo;
import org.netconsole.app.model.NetworkSnapshot;
import org.netconsole.app.model.NodeInfo;

/**
 * Where the network view draws each mote, in metres east/north of the deployment origin:
 * a node with telemetry at its reported position; otherwise at its SerialID grid cell
 * (PROTOCOL.md section 3, {@code spacing} metres apart); a NavMote at the link-quality weighted
 * centroid of the NetMotes that hear it. Pure, so it is tested without a display.
 */
public final class NetworkLayout {
    /** The deployment file's default grid spacing (PROTOCOL.md section 3). */
    public static final double DEFAULT_SPACING_M = 10.0;

    private final Map<Integer, Point2D> nodes = new LinkedHashMap<>();
    private final Map<Integer, Point2D> navMotes = new LinkedHashMap<>();
    private final Rectangle2D bounds;

    public NetworkLayout(NetworkSnapshot net, double spacing) {
        Rectangle2D b = null;
        for (NodeInfo n : net.nodes()) {
            Point2D p = n.hasTelemetry()
                    ? new Point2D.Double(
                            n.telemetry().xDm() / 10.0, n.telemetry().yDm() / 10.0)
                    : new Point2D.Double(n.gridCol() * spacing, n.gridRow() * spacing);
            nodes.put(n.id(), p);
            b = grow(b, p);
        }
        for (NavMoteInfo nav : net.navMotes()) {
            double sw = 0;
            double x = 0;
            double y = 0;
            for (NavMoteInfo.Sighting s : nav.heardBy()) {
                Point2D p = nodes.get(s.netmote());
                double w = Math.max(1, s.quality());
                if (p != null) {
                    x += w * p.getX();
                    y += w * p.getY();
                    sw += w;
                }
            }
            if (sw > 0) {
                Point2D p = new Point2D.Double(x / sw, y / sw);
                navMotes.put(nav.id(), p);
                b = grow(b, p);
            }
        }
        bounds = b == null ? new Rectangle2D.Double(0, 0, spacing, spacing) : b;
    }

    private static Rectangle2D grow(Rectangle2D b, Point2D p) {
        if (b == null) {
            return new Rectangle2D.Double(p.getX(), p.getY(), 0, 0);
        }
        b.add(p);
        return b;
    }

    public Point2D node(int id) {
        return nodes.get(id);
    }

    /** The NavMote's estimated position, or null when no backbone node hears it now. */
    public Point2D navMote(int id) {
        return navMotes.get(id);
    }

    public Map<Integer, Point2D> nodes() {
        return nodes;
    }

    public Rectangle2D bounds() {
        return (Rectangle2D) bounds.clone();
    }
}
