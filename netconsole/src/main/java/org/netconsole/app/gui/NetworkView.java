package org.netconsole.app.gui;

import java.awt.BasicStroke;
import java.awt.BorderLayout;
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
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.util.ArrayList;
import java.util.List;
import java.util.function.IntConsumer;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.ListSelectionModel;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.NavMoteInfo;
import org.netconsole.app.model.NetworkSnapshot;
import org.netconsole.app.model.NodeInfo;
import org.netconsole.app.session.Format;
import org.netconsole.core.msg.Message;
import org.netconsole.link.cli.types.Plural;
import org.netconsole.link.dump.PacketSummaries;
import org.netconsole.toolkit.ColumnTableModel.Column;
import org.netconsole.toolkit.ListTableModel;
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.PanZoom;
import org.netconsole.toolkit.Viewport;

/**
 * Network tab: the backbone over the map (parent links as arrows, neighbour links by quality,
 * NavMotes near the NetMotes that hear them, stale nodes grey), node details on click, and a
 * sortable node table. All methods run on the EDT.
 */
public final class NetworkView extends JPanel {
    private final Canvas canvas = new Canvas();
    private final ListTableModel<NodeInfo> tableModel = nodeModel();
    private final JTable table = new JTable(tableModel);
    private final JTextArea details = new JTextArea();
    private NetworkSnapshot net = NetworkSnapshot.EMPTY;
    private NetworkLayout layout = new NetworkLayout(NetworkSnapshot.EMPTY, NetworkLayout.DEFAULT_SPACING_M);
    private Palette palette = Palette.LIGHT;
    private MapBackdrop map;
    private int selected = -1;
    private IntConsumer selectionListener = id -> {};
    private boolean syncing;

    public NetworkView() {
        super(new BorderLayout());
        table.setAutoCreateRowSorter(true);
        table.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        table.setFillsViewportHeight(true);
        table.setName("nodeTable");
        // the neighbour list is the long one; the numbers need little
        int[] widths = {60, 55, 65, 45, 50, 300, 80, 85, 70, 75, 70, 55};
        for (int i = 0; i < widths.length; i++) {
            table.getColumnModel().getColumn(i).setPreferredWidth(widths[i]);
        }
        table.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting() && !syncing && table.getSelectedRow() >= 0) {
                int row = table.convertRowIndexToModel(table.getSelectedRow());
                select(tableModel.row(row).id(), true);
            }
        });
        details.setEditable(false);
        details.setLineWrap(true);
        details.setWrapStyleWord(true);
        details.setFont(new Font(Font.MONOSPACED, Font.PLAIN, details.getFont().getSize()));
        details.setBorder(BorderFactory.createEmptyBorder(8, 10, 8, 10));
        details.setText("Click a node for its details.");
        details.setName("nodeDetails");
        JScrollPane detailScroll = new JScrollPane(details);
        detailScroll.setPreferredSize(new Dimension(260, 200));
        JSplitPane top = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, canvas, detailScroll);
        top.setResizeWeight(1.0);
        top.setBorder(null);
        top.setName("networkSplit");
        JScrollPane tableScroll = new JScrollPane(table);
        tableScroll.setPreferredSize(new Dimension(400, 170));
        JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, top, tableScroll);
        split.setResizeWeight(0.72);
        split.setBorder(null);
        split.setName("networkTableSplit");
        add(split, BorderLayout.CENTER);
        canvas.setName("networkCanvas");
    }

    /** Called on the EDT when the user selects a node here; the id of the node. */
    public void setSelectionListener(IntConsumer l) {
        selectionListener = l;
    }

    public void setPalette(Palette p) {
        palette = p;
        canvas.repaint();
    }

    public void setMap(MapBackdrop m) {
        map = m;
        canvas.panZoom.refit();
    }

    public void update(ModelSnapshot s) {
        boolean firstNodes = net.nodes().isEmpty() && !s.network().nodes().isEmpty();
        net = s.network();
        layout = new NetworkLayout(net, NetworkLayout.DEFAULT_SPACING_M);
        if (firstNodes || net.nodes().size() != tableModel.getRowCount()) {
            canvas.panZoom.refit();
        }
        syncing = true;
        try {
            tableModel.update(net.nodes());
            restoreTableSelection();
        } finally {
            syncing = false;
        }
        updateDetails();
        canvas.repaint();
    }

    /** Selects node {@code id} (from the left panel or a click). */
    public void select(int id, boolean fromUser) {
        selected = id;
        syncing = true;
        try {
            restoreTableSelection();
        } finally {
            syncing = false;
        }
        updateDetails();
        canvas.repaint();
        if (fromUser) {
            selectionListener.accept(id);
        }
    }

    public int selected() {
        return selected;
    }

    private void restoreTableSelection() {
        for (int i = 0; i < tableModel.getRowCount(); i++) {
            if (tableModel.row(i).id() == selected) {
                int v = table.convertRowIndexToView(i);
                if (v >= 0 && table.getSelectedRow() != v) {
                    table.setRowSelectionInterval(v, v);
                }
                return;
            }
        }
        table.clearSelection();
    }

    private void updateDetails() {
        NodeInfo n = net.node(selected);
        if (n == null) {
            NavMoteInfo nav = net.navMotes().stream()
                    .filter(x -> x.id() == selected)
                    .findFirst()
                    .orElse(null);
            details.setText(nav == null ? "Click a node for its details." : NodeDetails.navMote(nav));
            return;
        }
        details.setText(NodeDetails.node(n, net.nowMicros()));
        details.setCaretPosition(0);
    }

    /** Paints the network; the viewport is kept across snapshots so the operator's zoom stays. */
    private final class Canvas extends JComponent {
        private final PanZoom panZoom;
        private Viewport vp = Viewport.IDENTITY;

        Canvas() {
            setPreferredSize(new Dimension(640, 420));
            panZoom = PanZoom.install(this);
            addMouseListener(new MouseAdapter() {
                @Override
                public void mousePressed(MouseEvent e) {
                    int hit = hit(e.getX(), e.getY());
                    if (hit != Integer.MIN_VALUE) {
                        select(hit, true);
                    }
                }
            });
            setToolTipText(PanZoom.TOOLTIP);
        }

        int hit(int x, int y) {
            double best = 14;
            int id = Integer.MIN_VALUE;
            for (var e : layout.nodes().entrySet()) {
                double d = Point2D.distance(
                        x,
                        y,
                        vp.toScreenX(e.getValue().getX()),
                        vp.toScreenY(e.getValue().getY()));
                if (d < best) {
                    best = d;
                    id = e.getKey();
                }
            }
            for (NavMoteInfo nav : net.navMotes()) {
                Point2D p = navScreen(nav.id());
                if (p != null && p.distance(x, y) < best) {
                    best = p.distance(x, y);
                    id = nav.id();
                }
            }
            return id;
        }

        /** NavMotes sit beside the centroid of their NetMotes, so they never cover a node. */
        Point2D navScreen(int id) {
            Point2D w = layout.navMote(id);
            return w == null ? null : new Point2D.Double(vp.toScreenX(w.getX()) + 16, vp.toScreenY(w.getY()) - 16);
        }

        @Override
        protected void paintComponent(Graphics g0) {
            Graphics2D g = (Graphics2D) g0.create();
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(palette.background());
            g.fillRect(0, 0, getWidth(), getHeight());
            vp = panZoom.fit(
                    () -> {
                        var b = layout.bounds();
                        if (map != null) {
                            b.add(map.world());
                        }
                        return b;
                    },
                    72);
            if (map != null) {
                map.paint(g, vp, palette, getWidth(), getHeight());
            } else {
                paintGrid(g);
            }
            if (net.nodes().isEmpty()) {
                g.setColor(palette.textDim());
                String s = "No nodes yet: connect a RelayMote or open a capture.";
                g.drawString(s, (getWidth() - g.getFontMetrics().stringWidth(s)) / 2, getHeight() / 2);
                g.dispose();
                return;
            }
            placer = new LabelPlacer();
            paintNeighbourLinks(g);
            paintParentLinks(g);
            paintNodes(g);
            paintNavMotes(g);
            // the overlays before the labels, so no label is placed under them (under the map's legend)
            List<Rectangle2D> overlays = new ArrayList<>();
            overlays.add(paintLegend(g));
            overlays.add(MapDecorations.scaleBar(g, vp, palette, getHeight()));
            overlays.add(MapDecorations.northArrow(g, palette, getWidth()));
            if (map != null) {
                overlays.add(MapDecorations.legend(g, palette, getWidth(), getHeight(), map.name(), map.detail()));
            }
            overlays.addAll(MapDecorations.coordinates(g, vp, palette, getWidth(), getHeight(), overlays));
            overlays.forEach(placer::block);
            // labels last, so that every marker is known before any label claims space
            paintNodeLabels(g);
            paintNavMoteLabels(g);
            g.dispose();
        }

        private void paintGrid(Graphics2D g) {
            double spacing = NetworkLayout.DEFAULT_SPACING_M;
            while (spacing * vp.scale() < 24) {
                spacing *= 5;
            }
            g.setColor(palette.grid());
            g.setStroke(new BasicStroke(1f));
            Point2D tl = vp.toWorld(0, 0);
            Point2D br = vp.toWorld(getWidth(), getHeight());
            for (double e = Math.floor(tl.getX() / spacing) * spacing; e <= br.getX(); e += spacing) {
                int x = (int) Math.round(vp.toScreenX(e));
                g.drawLine(x, 0, x, getHeight());
            }
            for (double n = Math.floor(br.getY() / spacing) * spacing; n <= tl.getY(); n += spacing) {
                int y = (int) Math.round(vp.toScreenY(n));
                g.drawLine(0, y, getWidth(), y);
            }
        }

        private Point2D screen(int id) {
            Point2D w = layout.node(id);
            return w == null ? null : new Point2D.Double(vp.toScreenX(w.getX()), vp.toScreenY(w.getY()));
        }

        private void paintNeighbourLinks(Graphics2D g) {
            for (NodeInfo n : net.nodes()) {
                Point2D a = screen(n.id());
                for (Message.Neighbour nb : n.neighbours()) {
                    Point2D b = nb.isNavMote() ? null : screen(nb.id());
                    if (a == null || b == null || nb.id() == n.parent()) {
                        continue;
                    }
                    double q = nb.quality() / 255.0;
                    g.setColor(Palette.alpha(palette.neighbour(), 0.25 + 0.6 * q));
                    g.setStroke(Palette.solid((float) (0.8 + 2.2 * q)));
                    g.draw(new Line2D.Double(a, b));
                }
            }
        }

        private void paintParentLinks(Graphics2D g) {
            for (NodeInfo n : net.nodes()) {
                Point2D a = screen(n.id());
                Point2D b = n.parent() >= 0 ? screen(n.parent()) : null;
                if (a == null || b == null) {
                    continue;
                }
                g.setColor(n.stale() ? palette.stale() : palette.parentLink());
                g.setStroke(Palette.solid(1.6f));
                arrow(g, a, b, 11);
            }
        }

        private void arrow(Graphics2D g, Point2D from, Point2D to, double inset) {
            double dx = to.getX() - from.getX();
            double dy = to.getY() - from.getY();
            double len = Math.hypot(dx, dy);
            if (len < 2 * inset) {
                return;
            }
            double ux = dx / len;
            double uy = dy / len;
            Point2D a = new Point2D.Double(from.getX() + ux * inset, from.getY() + uy * inset);
            Point2D b = new Point2D.Double(to.getX() - ux * inset, to.getY() - uy * inset);
            g.draw(new Line2D.Double(a, b));
            Path2D head = new Path2D.Double();
            head.moveTo(0, 0);
            head.lineTo(-9, -4);
            head.lineTo(-9, 4);
            head.closePath();
            AffineTransform at = AffineTransform.getTranslateInstance(b.getX(), b.getY());
            at.rotate(Math.atan2(uy, ux));
            g.fill(at.createTransformedShape(head));
        }

        private void paintNavMotes(Graphics2D g) {
            for (NavMoteInfo nav : net.navMotes()) {
                Point2D p = navScreen(nav.id());
                if (p == null) {
                    continue;
                }
                g.setStroke(Palette.dashed(1f));
                g.setColor(Palette.alpha(nav.stale() ? palette.stale() : palette.navMote(), 0.7));
                for (NavMoteInfo.Sighting s : nav.heardBy()) {
                    Point2D q = screen(s.netmote());
                    if (q != null) {
                        g.draw(new Line2D.Double(p, q));
                    }
                }
                Path2D d = new Path2D.Double();
                d.moveTo(p.getX(), p.getY() - 8);
                d.lineTo(p.getX() + 8, p.getY());
                d.lineTo(p.getX(), p.getY() + 8);
                d.lineTo(p.getX() - 8, p.getY());
                d.closePath();
                g.setColor(nav.stale() ? palette.stale() : palette.navMote());
                g.fill(d);
                if (nav.id() == selected) {
                    g.setColor(palette.selection());
                    g.setStroke(Palette.solid(2.5f));
                    g.draw(d);
                }
                placer.block(new Rectangle2D.Double(p.getX() - 9, p.getY() - 9, 18, 18));
            }
        }

        private void paintNavMoteLabels(Graphics2D g) {
            for (NavMoteInfo nav : net.navMotes()) {
                Point2D p = navScreen(nav.id());
                if (p == null) {
                    continue;
                }
                List<Point2D> ends = new ArrayList<>();
                for (NavMoteInfo.Sighting s : nav.heardBy()) {
                    ends.add(screen(s.netmote()));
                }
                label(g, p, 8, angles(p, ends), new String[] {PacketSummaries.id(nav.id())}, palette.text());
            }
        }

        private void paintNodes(Graphics2D g) {
            for (NodeInfo n : net.nodes()) {
                Point2D p = screen(n.id());
                if (p == null) {
                    continue;
                }
                Color fill = n.stale() ? palette.stale() : n.isRelay() ? palette.relay() : palette.healthy();
                int r = n.isRelay() ? 8 : 7;
                g.setColor(fill);
                if (n.isRelay()) {
                    g.fillRect((int) p.getX() - r, (int) p.getY() - r, 2 * r, 2 * r);
                } else {
                    g.fillOval((int) p.getX() - r, (int) p.getY() - r, 2 * r, 2 * r);
                }
                g.setColor(palette.background());
                g.setStroke(Palette.solid(1.5f));
                if (n.isRelay()) {
                    g.drawRect((int) p.getX() - r, (int) p.getY() - r, 2 * r, 2 * r);
                } else {
                    g.drawOval((int) p.getX() - r, (int) p.getY() - r, 2 * r, 2 * r);
                }
                if (n.id() == selected) {
                    g.setColor(palette.selection());
                    g.setStroke(Palette.solid(2.5f));
                    g.drawOval((int) p.getX() - r - 4, (int) p.getY() - r - 4, 2 * r + 8, 2 * r + 8);
                }
                placer.block(new Rectangle2D.Double(p.getX() - r - 2, p.getY() - r - 2, 2 * r + 4, 2 * r + 4));
            }
        }

        /**
         * Each node's id, with its hop count on a second line, on the side away from its links; when
         * that does not fit anywhere the id alone, else nothing (zoom in, or read the node table).
         */
        private void paintNodeLabels(Graphics2D g) {
            for (NodeInfo n : net.nodes()) {
                Point2D p = screen(n.id());
                if (p == null) {
                    continue;
                }
                List<Point2D> ends = new ArrayList<>();
                ends.add(n.parent() >= 0 ? screen(n.parent()) : null);
                for (NodeInfo c : net.nodes()) {
                    if (c.parent() == n.id()) {
                        ends.add(screen(c.id()));
                    }
                }
                for (Message.Neighbour nb : n.neighbours()) {
                    ends.add(nb.isNavMote() ? null : screen(nb.id()));
                }
                String name = (n.isRelay() ? "Relay " : "") + n.id();
                double[] links = angles(p, ends);
                int r = n.isRelay() ? 8 : 7;
                Color c = n.stale() ? palette.textDim() : palette.text();
                if (n.hops() <= 0 || !label(g, p, r, links, new String[] {name, "hop " + n.hops()}, c)) {
                    label(g, p, r, links, new String[] {name}, c);
                }
            }
        }

        /** Screen angles from {@code p} to each of {@code ends} (nulls skipped). */
        private double[] angles(Point2D p, List<Point2D> ends) {
            return ends.stream()
                    .filter(e -> e != null && e.distance(p) > 1)
                    .mapToDouble(e -> Math.atan2(e.getY() - p.getY(), e.getX() - p.getX()))
                    .toArray();
        }

        /** Labels drawn this paint, and the markers they must not cover. */
        private LabelPlacer placer = new LabelPlacer();

        /** Draws {@code lines} (the first in {@code c}, the rest dimmer) beside a marker; false if there was no room. */
        private boolean label(Graphics2D g, Point2D p, double r, double[] links, String[] lines, Color c) {
            FontMetrics fm = g.getFontMetrics();
            int w = 0;
            for (String s : lines) {
                w = Math.max(w, fm.stringWidth(s));
            }
            Rectangle2D box =
                    placer.place(p.getX(), p.getY(), r, w + 6, lines.length * fm.getHeight(), fm.getHeight(), links);
            if (box == null) {
                return false;
            }
            g.setColor(Palette.alpha(palette.background(), 0.75));
            g.fill(new RoundRectangle2D.Double(box.getX(), box.getY(), box.getWidth(), box.getHeight(), 6, 6));
            for (int i = 0; i < lines.length; i++) {
                g.setColor(i == 0 ? c : palette.textDim());
                float x = (float) (box.getCenterX() - fm.stringWidth(lines[i]) / 2.0);
                g.drawString(lines[i], x, (float) (box.getY() + i * fm.getHeight() + fm.getAscent()));
            }
            return true;
        }

        /** The counts and what the lines mean, top left; returns its box. */
        private Rectangle2D paintLegend(Graphics2D g) {
            long stale = net.nodes().stream().filter(NodeInfo::stale).count();
            String s = String.format(
                    "%s (%d stale), %s · arrows: parent · amber: neighbour quality",
                    Plural.of(net.nodes().size(), "node"),
                    stale,
                    Plural.of(net.navMotes().size(), "NavMote"));
            Font base = g.getFont();
            g.setFont(MapDecorations.text(base));
            FontMetrics fm = g.getFontMetrics();
            String shown = MapDecorations.elide(s, fm, Math.max(100, getWidth() - 80));
            Rectangle2D box = new Rectangle2D.Double(6, 6, fm.stringWidth(shown) + 12, fm.getHeight() + 6);
            MapDecorations.backing(g, palette, box);
            g.setColor(palette.textDim());
            g.drawString(shown, 12, 9 + fm.getAscent());
            g.setFont(base);
            return box;
        }
    }

    /** Node table rows; columns sort by value, not by text. */
    private ListTableModel<NodeInfo> nodeModel() {
        return ListTableModel.of(
                Column.of("Node", Integer.class, NodeInfo::id),
                Column.text("Grid", n -> n.gridCol() + "," + n.gridRow()),
                Column.text("Parent", n -> n.parent() >= 0 ? PacketSummaries.id(n.parent()) : "-"),
                Column.of("Hops", Integer.class, n -> n.hops() >= 0 ? n.hops() : null),
                Column.text(
                        "RF",
                        n -> n.telemetry() != null
                                ? String.format("0x%02X", n.telemetry().rfPower())
                                : "-"),
                Column.text(
                        "Neighbours",
                        n -> n.telemetry() != null
                                ? n.telemetry().neighbours().stream()
                                        .map(nb -> PacketSummaries.id(nb.id()) + " q" + nb.quality())
                                        .reduce((x, y) -> x + ", " + y)
                                        .orElse("-")
                                : "-"),
                Column.text("Flags", n -> n.telemetry() != null ? NodeDetails.flags(n.telemetry()) : "-"),
                Column.text("Last heard", n -> Format.ago(n.lastHeardMicros(), net.nowMicros())),
                Column.text("Interval", n -> n.intervalMicros() > 0 ? Format.duration(n.intervalMicros() / 1e6) : "-"),
                Column.of("Telemetry", Integer.class, n -> (int) n.telemetryCount()),
                Column.of("Packets", Integer.class, n -> (int) n.packetCount()),
                Column.text("State", n -> n.stale() ? "stale" : "ok"));
    }
}
