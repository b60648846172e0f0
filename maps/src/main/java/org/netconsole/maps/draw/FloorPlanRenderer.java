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
 * openings with leaf and swing arc, room labels with their floor area, a grid and a title block.
 */
public final class FloorPlanRenderer {

    private FloorPlanRenderer() {
    }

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
            for (LocalPoint p : s.outline()) {
                minE = Math.min(minE, p.east());
                minN = Math.min(minN, p.north());
                maxE = Math.max(maxE, p.east());
                maxN = Math.max(maxN, p.north());
            }
        }
        double titleM = 2.2 * (notes.length + 2) * 0.9;
        PlanCanvas c = new PlanCanvas(Math.floor(minE - marginM), Math.floor(minN - marginM - titleM),
                Math.ceil(maxE + marginM), Math.ceil(maxN + marginM), metresPerPixel);
        c.background(Palette.PAPER);
        c.grid(5, Palette.GRID, 0.8);

        for (FloorPlan.Space s : plan.spaces()) {
            c.fill(PlanCanvas.polygon(s.outline()), s.corridor() ? Palette.FLOOR_CORRIDOR : Palette.FLOOR_ROOM);
        }
        // walls as one area, minus the door openings
        Area walls = new Area();
        for (FloorPlan.Wall w : plan.walls()) {
            BasicStroke st = new BasicStroke((float) w.thicknessM(), BasicStroke.CAP_SQUARE, BasicStroke.JOIN_MITER);
            walls.add(new Area(st.createStrokedShape(new Line2D.Double(w.a().east(), w.a().north(), w.b().east(), w.b().north()))));
        }
        for (FloorPlan.Door d : plan.doors()) {
            walls.subtract(new Area(opening(d, 1.0)));
        }
        c.fill(walls, Palette.WALL);
        for (FloorPlan.Door d : plan.doors()) {
            door(c, d);
        }
        for (FloorPlan.Space s : plan.spaces()) {
            LocalPoint ctr = centroid(s);
            double area = Math.abs(signedArea(s));
            c.label(s.label(), new LocalPoint(ctr.east(), ctr.north() + 0.35), s.corridor() ? 0.7 : 0.85, Palette.INK,
                    true, PlanCanvas.Anchor.CENTER, null);
            if (!s.corridor()) {
                c.label(String.format(Locale.ROOT, "%.1f m\u00b2", area), new LocalPoint(ctr.east(), ctr.north() - 0.6),
                        0.6, Palette.INK_SOFT, false, PlanCanvas.Anchor.CENTER, null);
            }
        }
        TrackRenderer.origin(c);
        TrackRenderer.titleBlock(c, plan.title(), notes);
        return c;
    }

    /** The door's opening as a rectangle through the wall, {@code depth} metres deep. */
    static Shape opening(FloorPlan.Door d, double depth) {
        double b = Math.toRadians(d.wallBearingDeg());
        double ue = Math.sin(b), un = Math.cos(b); // along the wall
        double ve = -un, vn = ue; // left of the wall
        java.awt.geom.AffineTransform t = new java.awt.geom.AffineTransform(ue, un, ve, vn, d.centre().east(), d.centre().north());
        return t.createTransformedShape(new Rectangle2D.Double(-d.widthM() / 2, -depth / 2, d.widthM(), depth));
    }

    private static void door(PlanCanvas c, FloorPlan.Door d) {
        double b = Math.toRadians(d.wallBearingDeg());
        double ue = Math.sin(b), un = Math.cos(b);
        double side = d.swingLeft() ? 1 : -1;
        double ve = -un * side, vn = ue * side;
        double hw = d.widthM() / 2;
        LocalPoint hinge = new LocalPoint(d.centre().east() - ue * hw, d.centre().north() - un * hw);
        LocalPoint tip = new LocalPoint(hinge.east() + ve * d.widthM(), hinge.north() + vn * d.widthM());
        c.line(hinge, tip, Palette.DOOR, 0.05);
        // swing arc from the open leaf to the closed position at the far jamb
        double startDeg = Math.toDegrees(Math.atan2(vn, ve));
        double endDeg = Math.toDegrees(Math.atan2(un, ue));
        double extent = ((endDeg - startDeg + 540) % 360) - 180;
        c.stroke(new Arc2D.Double(hinge.east() - d.widthM(), hinge.north() - d.widthM(), 2 * d.widthM(), 2 * d.widthM(),
                -startDeg, -extent, Arc2D.OPEN), Palette.DOOR, 0.03, new float[] {0.12f, 0.08f});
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
