package org.netconsole.maps.draw;

import java.awt.BasicStroke;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.util.Locale;
import org.netconsole.maps.LocalPoint;

/**
 * Draws an {@link AreaPlan} like a site survey: lawns, paved walkways with kerb lines, buildings,
 * water, tree crowns, the measured course with distance marks, labelled markers and a grid of crosses (the views draw coordinates and the map's name at screen size;
 * {@code notes} only size the room left for that legend).
 */
public final class AreaRenderer {

    private AreaRenderer() {}

    public static PlanCanvas render(AreaPlan a, double metresPerPixel, String[] notes) {
        double titleM = (notes.length + 3) * 24 * metresPerPixel + 4;
        PlanCanvas c = new PlanCanvas(
                a.min().east(),
                a.min().north() - titleM,
                a.max().east(),
                a.max().north(),
                metresPerPixel);
        c.background(Palette.PAPER);
        for (AreaPlan.Polygon p : a.lawns()) {
            c.fill(PlanCanvas.polygon(p.outline()), Palette.GRASS);
        }
        for (AreaPlan.Polygon p : a.water()) {
            c.fill(PlanCanvas.polygon(p.outline()), Palette.WATER);
        }
        c.grid(10, Palette.GRID);
        for (AreaPlan.Walkway w : a.walkways()) {
            Path2D line = polyline(w.line());
            // kerb lines: the path drawn wider in the edge colour, then the surface on top
            c.fill(
                    new BasicStroke((float) (w.widthM() + 0.3), BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND)
                            .createStrokedShape(line),
                    Palette.PATH_EDGE);
            c.fill(
                    new BasicStroke((float) w.widthM(), BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND)
                            .createStrokedShape(line),
                    Palette.PATH);
        }
        for (AreaPlan.Polygon p : a.buildings()) {
            c.fill(PlanCanvas.polygon(p.outline()), Palette.BUILDING);
            c.stroke(PlanCanvas.polygon(p.outline()), Palette.INK, 0.25);
            c.label(
                    p.label(),
                    FloorPlanRenderer.centroid(new FloorPlan.Space(p.label(), false, p.outline())),
                    1.8,
                    Palette.INK,
                    true,
                    PlanCanvas.Anchor.CENTER,
                    null);
        }
        for (LocalPoint t : a.trees()) {
            c.fill(new Ellipse2D.Double(t.east() - 2.2, t.north() - 2.2, 4.4, 4.4), Palette.TREE);
            c.stroke(new Ellipse2D.Double(t.east() - 2.2, t.north() - 2.2, 4.4, 4.4), Palette.INK_SOFT, 0.08);
        }
        for (AreaPlan.Course k : a.courses()) {
            c.line(k.from(), k.to(), Palette.MEASURING_LINE, 0.12);
            double len = k.lengthM();
            double ue = (k.to().east() - k.from().east()) / len,
                    un = (k.to().north() - k.from().north()) / len;
            for (double d = 0; d <= len + 1e-6; d += k.markEveryM()) {
                LocalPoint p = new LocalPoint(k.from().east() + ue * d, k.from().north() + un * d);
                double tick = (Math.abs(d) < 1e-6 || Math.abs(d - len) < 1e-6) ? 1.6 : 0.8;
                c.line(
                        new LocalPoint(p.east() - un * tick, p.north() + ue * tick),
                        new LocalPoint(p.east() + un * tick, p.north() - ue * tick),
                        Palette.MEASURING_LINE,
                        0.12);
                c.label(
                        String.format(Locale.ROOT, "%.0f m", d),
                        new LocalPoint(p.east() + un * 2.6, p.north() - ue * 2.6),
                        1.1,
                        Palette.MEASURING_LINE,
                        true,
                        PlanCanvas.Anchor.CENTER,
                        Palette.PAPER);
            }
            LocalPoint mid = new LocalPoint(
                    (k.from().east() + k.to().east()) / 2, (k.from().north() + k.to().north()) / 2);
            c.label(
                    k.label(),
                    new LocalPoint(mid.east() - un * 2.8, mid.north() + ue * 2.8),
                    1.3,
                    Palette.MEASURING_LINE,
                    true,
                    PlanCanvas.Anchor.CENTER,
                    Palette.PAPER);
        }
        for (AreaPlan.Marker m : a.markers()) {
            c.fill(new Ellipse2D.Double(m.at().east() - 0.6, m.at().north() - 0.6, 1.2, 1.2), Palette.INK);
            c.label(
                    m.label(),
                    new LocalPoint(m.at().east() + 1.2, m.at().north() + 1.0),
                    1.3,
                    Palette.INK,
                    false,
                    PlanCanvas.Anchor.LEFT,
                    Palette.PAPER);
        }
        TrackRenderer.origin(c);
        return c;
    }

    static Path2D polyline(java.util.List<LocalPoint> pts) {
        Path2D p = new Path2D.Double();
        for (int i = 0; i < pts.size(); i++) {
            if (i == 0) {
                p.moveTo(pts.get(i).east(), pts.get(i).north());
            } else {
                p.lineTo(pts.get(i).east(), pts.get(i).north());
            }
        }
        return p;
    }
}
