package org.netconsole.maps.draw;

import java.awt.BasicStroke;
import java.awt.Shape;
import java.awt.geom.Arc2D;
import java.awt.geom.Area;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.util.Locale;
import org.netconsole.maps.LocalPoint;

/**
 * Draws a {@link FloorPlan} as an architect's plan: room and corridor floors, solid walls, door
 * openings with leaf and swing arc, room labels with their floor area and a grid of crosses (the views draw coordinates and the
 * map's name at screen size; {@code notes} only size the room left for that legend).
 */
public final class FloorPlanRenderer {

    private FloorPlanRenderer() {}

    public static PlanCanvas render(FloorPlan plan, double metresPerPixel, double marginM, String[] notes) {
        double minE = Double.MAX_VALUE, minN = Double.MAX_VALUE, maxE = -Double.MAX_VALUE, maxN = -Double.MAX_VALUE;
        for (FloorPlan.Wall w : plan.walls()) {
            for (LocalPoint p : new LocalPoint[] {w.a(), w.b()}) {
                minE = Math.min(minE, p.east());
                minN = Math.min(minN, p.north());
                maxE = Math.max(maxE, p.east());
                maxN = Math.max(maxN, p.north());
            }
        }
        for (FloorPlan.Space s : plan.spaces()) {
            for (LocalPoint p : concat(s.outline(), plan.outline())) {
                minE = Math.min(minE, p.east());
                minN = Math.min(minN, p.north());
                maxE = Math.max(maxE, p.east());
                maxN = Math.max(maxN, p.north());
            }
        }
        // room for a legend: (notes + 3) lines of about 23 px
        double titleM = (notes.length + 3) * 24 * metresPerPixel + marginM;
        PlanCanvas c = new PlanCanvas(
                Math.floor(minE - marginM),
                Math.floor(minN - marginM - titleM),
                Math.ceil(maxE + marginM),
                Math.ceil(maxN + marginM),
                metresPerPixel);
        c.background(Palette.PAPER);
        c.grid(5, Palette.GRID);

        if (!plan.outline().isEmpty()) {
            c.fill(PlanCanvas.polygon(plan.outline()), Palette.BUILDING);
        }
        for (FloorPlan.Space s : plan.spaces()) {
            c.fill(PlanCanvas.polygon(s.outline()), s.corridor() ? Palette.FLOOR_CORRIDOR : Palette.FLOOR_ROOM);
        }
        // walls as one area, minus the door openings
        Area walls = new Area();
        for (FloorPlan.Wall w : plan.walls()) {
            BasicStroke st = new BasicStroke((float) w.thicknessM(), BasicStroke.CAP_SQUARE, BasicStroke.JOIN_MITER);
            walls.add(new Area(st.createStrokedShape(
                    new Line2D.Double(w.a().east(), w.a().north(), w.b().east(), w.b().north()))));
        }
        for (FloorPlan.Door d : plan.doors()) {
            walls.subtract(new Area(opening(d, 1.0)));
        }
        // corridors are open where they meet: another space's wall across a corridor's floor is not drawn
        double thickest = plan.walls().stream()
                .mapToDouble(FloorPlan.Wall::thicknessM)
                .max()
                .orElse(0);
        for (FloorPlan.Space s : plan.spaces()) {
            if (s.corridor()) {
                java.awt.geom.Rectangle2D r = PlanCanvas.polygon(s.outline()).getBounds2D();
                walls.subtract(new Area(new java.awt.geom.Rectangle2D.Double(
                        r.getX() + thickest,
                        r.getY() + thickest,
                        r.getWidth() - 2 * thickest,
                        r.getHeight() - 2 * thickest)));
            }
        }
        c.fill(walls, Palette.WALL);
        for (FloorPlan.Door d : plan.doors()) {
            door(c, d);
        }
        for (FloorPlan.Space s : plan.spaces()) {
            LocalPoint ctr = centroid(s);
            double area = Math.abs(signedArea(s));
            // labels in mid grey: lighter than the wall threshold, so walks through a room's middle stay walkable
            c.label(
                    s.label(),
                    new LocalPoint(ctr.east(), ctr.north() + 0.35),
                    s.corridor() ? 0.7 : 0.85,
                    Palette.INK_SOFT,
                    true,
                    PlanCanvas.Anchor.CENTER,
                    null);
            if (!s.corridor()) {
                c.label(
                        String.format(Locale.ROOT, "%.1f m\u00b2", area),
                        new LocalPoint(ctr.east(), ctr.north() - 0.6),
                        0.6,
                        Palette.INK_SOFT,
                        false,
                        PlanCanvas.Anchor.CENTER,
                        null);
            }
        }
        TrackRenderer.origin(c);
        return c;
    }

    /** The door's opening as a rectangle through the wall, {@code depth} metres deep. */
    static Shape opening(FloorPlan.Door d, double depth) {
        double b = Math.toRadians(d.wallBearingDeg());
        double ue = Math.sin(b), un = Math.cos(b); // along the wall
        double ve = -un, vn = ue; // left of the wall
        java.awt.geom.AffineTransform t = new java.awt.geom.AffineTransform(
                ue, un, ve, vn, d.centre().east(), d.centre().north());
        return t.createTransformedShape(new Rectangle2D.Double(-d.widthM() / 2, -depth / 2, d.widthM(), depth));
    }

    /** Doors of 1.2 m and more are drawn as double doors (two leaves), as fire doors are. */
    private static void door(PlanCanvas c, FloorPlan.Door d) {
        double b = Math.toRadians(d.wallBearingDeg());
        double ue = Math.sin(b), un = Math.cos(b);
        double hw = d.widthM() / 2;
        LocalPoint j0 = new LocalPoint(d.centre().east() - ue * hw, d.centre().north() - un * hw);
        LocalPoint j1 = new LocalPoint(d.centre().east() + ue * hw, d.centre().north() + un * hw);
        if (d.widthM() >= 1.2) {
            leaf(c, j0, ue, un, hw, d.swingLeft());
            leaf(c, j1, -ue, -un, hw, !d.swingLeft());
        } else {
            leaf(c, j0, ue, un, d.widthM(), d.swingLeft());
        }
    }

    /** One leaf hinged at {@code hinge}, closed along (ue, un), drawn open 90 deg with its swing arc. */
    private static void leaf(PlanCanvas c, LocalPoint hinge, double ue, double un, double len, boolean left) {
        double side = left ? 1 : -1;
        double ve = -un * side, vn = ue * side;
        LocalPoint tip = new LocalPoint(hinge.east() + ve * len, hinge.north() + vn * len);
        c.line(hinge, tip, Palette.DOOR, 0.05);
        double startDeg = Math.toDegrees(Math.atan2(vn, ve));
        double endDeg = Math.toDegrees(Math.atan2(un, ue));
        double extent = ((endDeg - startDeg + 540) % 360) - 180;
        // Arc2D measures angles with y down; the world transform flips y, hence the negations
        c.stroke(
                new Arc2D.Double(
                        hinge.east() - len, hinge.north() - len, 2 * len, 2 * len, -startDeg, -extent, Arc2D.OPEN),
                Palette.DOOR,
                0.03,
                new float[] {0.12f, 0.08f});
    }

    private static java.util.List<LocalPoint> concat(java.util.List<LocalPoint> a, java.util.List<LocalPoint> b) {
        java.util.List<LocalPoint> out = new java.util.ArrayList<>(a);
        out.addAll(b);
        return out;
    }

    static double signedArea(FloorPlan.Space s) {
        double a = 0;
        var p = s.outline();
        for (int i = 0; i < p.size(); i++) {
            LocalPoint u = p.get(i), v = p.get((i + 1) % p.size());
            a += u.east() * v.north() - v.east() * u.north();
        }
        return a / 2;
    }

    static LocalPoint centroid(FloorPlan.Space s) {
        double a = signedArea(s), cx = 0, cy = 0;
        var p = s.outline();
        for (int i = 0; i < p.size(); i++) {
            LocalPoint u = p.get(i), v = p.get((i + 1) % p.size());
            double cr = u.east() * v.north() - v.east() * u.north();
            cx += (u.east() + v.east()) * cr;
            cy += (u.north() + v.north()) * cr;
        }
        return Math.abs(a) < 1e-9 ? p.get(0) : new LocalPoint(cx / (6 * a), cy / (6 * a));
    }
}
