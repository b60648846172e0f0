package org.netconsole.maps.draw;

import java.awt.Color;
import java.awt.Shape;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import org.netconsole.maps.LocalPoint;

/**
 * Draws a standard athletics track as a surveyed plan: apron, polyurethane lanes with white lane
 * lines, kerb, infield grass with mowing stripes and a football pitch, finish line and lane numbers,
 * the lane-1 measuring line with 50 m marks (good control points) and a grid of crosses. Coordinates,
 * north arrow, scale bar and the map's name are the views', drawn at screen size (text drawn into the
 * image would be a few pixels high when a view shows the whole plan).
 */
public final class TrackRenderer {

    private TrackRenderer() {}

    /**
     * The smallest north-up box holding the track, its 2 m apron and {@code marginM} around it,
     * with room below for the legend a view draws there.
     */
    public static LocalPoint[] extent(TrackLayout t, double marginM, double metresPerPixel) {
        double b = Math.toRadians(t.axisBearingDeg());
        double halfU = t.straightM() / 2 + t.outerRadiusM() + 2 + marginM, halfV = t.outerRadiusM() + 2 + marginM;
        double hx = Math.abs(Math.sin(b)) * halfU + Math.abs(Math.cos(b)) * halfV;
        double hy = Math.abs(Math.cos(b)) * halfU + Math.abs(Math.sin(b)) * halfV;
        double titleM = 6 * 24 * metresPerPixel;
        return new LocalPoint[] {
            new LocalPoint(
                    Math.floor(t.centre().east() - hx), Math.floor(t.centre().north() - hy - titleM)),
            new LocalPoint(
                    Math.ceil(t.centre().east() + hx), Math.ceil(t.centre().north() + hy))
        };
    }

    /** Draws the track on a canvas covering {@code min}..{@code max} (see {@link #extent}). */
    public static PlanCanvas render(TrackLayout t, double metresPerPixel, LocalPoint min, LocalPoint max) {
        PlanCanvas c = new PlanCanvas(min.east(), min.north(), max.east(), max.north(), metresPerPixel);
        c.background(Palette.PAPER);
        c.grid(10, Palette.GRID);

        // apron and track surface
        c.fill(t.outline(t.outerRadiusM() + 2.0), Palette.PAVING);
        c.stroke(t.outline(t.outerRadiusM() + 2.0), Palette.PAVING_EDGE, 0.15);
        c.fill(t.outline(t.outerRadiusM()), Palette.TRACK);

        // infield grass, mown in 6 m stripes across the axis
        Shape infield = t.outline(t.kerbRadiusM());
        c.fill(infield, Palette.GRASS);
        Area inner = new Area(infield);
        for (double u = -t.straightM() / 2 - t.kerbRadiusM(); u < t.straightM() / 2 + t.kerbRadiusM(); u += 12) {
            Area stripe = new Area(t.toLocal()
                    .createTransformedShape(new Rectangle2D.Double(u, -t.kerbRadiusM(), 6, 2 * t.kerbRadiusM())));
            stripe.intersect(inner);
            c.fill(stripe, Palette.GRASS_STRIPE);
        }
        pitch(c, t);

        // lane lines (outer edge of every lane) and the kerb
        for (int i = 1; i <= t.lanes(); i++) {
            c.stroke(t.outline(t.kerbRadiusM() + i * t.laneWidthM()), Palette.TRACK_LINE, 0.05);
        }
        c.stroke(infield, Palette.KERB, 0.12);

        // finish line across all lanes at the end of the home straight, lane numbers before it
        double uf = t.straightM() / 2;
        c.line(t.at(uf, -t.kerbRadiusM()), t.at(uf, -t.outerRadiusM()), Palette.TRACK_LINE, 0.05);
        for (int i = 1; i <= t.lanes(); i++) {
            double v = -(t.kerbRadiusM() + (i - 0.5) * t.laneWidthM());
            // upright for a runner arriving: text up = running direction
            c.labelRotated(Integer.toString(i), t.at(uf - 1.6, v), 0.9, Palette.TRACK_LINE, true, -t.axisBearingDeg());
        }
        c.label(
                "FINISH",
                t.at(uf, -t.outerRadiusM() - 3.2),
                1.3,
                Palette.INK,
                true,
                PlanCanvas.Anchor.CENTER,
                Palette.PAPER);
        // the walk's start line (distance 0 of the marks), if not at the finish
        double[] z = t.alongLane1(0);
        if (Math.abs(z[0] - uf) > 0.5) {
            c.line(t.at(z[0], -t.kerbRadiusM()), t.at(z[0], -t.outerRadiusM()), Palette.TRACK_LINE, 0.05);
            c.label(
                    "START",
                    t.at(z[0], -t.outerRadiusM() - 3.2),
                    1.3,
                    Palette.INK,
                    true,
                    PlanCanvas.Anchor.CENTER,
                    Palette.PAPER);
        }

        // lane-1 measuring line and its 50 m marks
        Path2D ml = new Path2D.Double();
        int n = 800;
        for (int i = 0; i <= n; i++) {
            double[] p = t.alongLane1(t.lane1LengthM() * i / n);
            LocalPoint q = t.at(p[0], p[1]);
            if (i == 0) {
                ml.moveTo(q.east(), q.north());
            } else {
                ml.lineTo(q.east(), q.north());
            }
        }
        c.stroke(ml, Palette.MEASURING_LINE, 0.06, new float[] {1.0f, 0.6f});
        for (int d = 50; d < t.lane1LengthM() - 1; d += 50) {
            double[] p = t.alongLane1(d), p2 = t.alongLane1(d + 0.5);
            double du = p2[0] - p[0], dv = p2[1] - p[1], len = Math.hypot(du, dv);
            // tick across the lane (normal to the running direction), label on the infield side
            double nu = -dv / len, nv = du / len;
            c.line(
                    t.at(p[0] - 0.5 * nu, p[1] - 0.5 * nv),
                    t.at(p[0] + 0.5 * nu, p[1] + 0.5 * nv),
                    Palette.MEASURING_LINE,
                    0.12);
            c.label(
                    d + " m",
                    t.at(p[0] + 2.6 * nu, p[1] + 2.6 * nv),
                    1.3,
                    Palette.MEASURING_LINE,
                    true,
                    PlanCanvas.Anchor.CENTER,
                    Palette.GRASS);
        }

        origin(c);
        return c;
    }

    private static void pitch(PlanCanvas c, TrackLayout t) {
        // a 100 m x 64 m pitch fits inside the kerb of a standard track
        double l = 100, w = 64;
        Color line = new Color(255, 255, 255, 200);
        Shape outline = t.toLocal().createTransformedShape(new Rectangle2D.Double(-l / 2, -w / 2, l, w));
        c.stroke(outline, line, 0.12);
        c.line(t.at(0, -w / 2), t.at(0, w / 2), line, 0.12);
        c.stroke(t.toLocal().createTransformedShape(new Ellipse2D.Double(-9.15, -9.15, 18.3, 18.3)), line, 0.12);
        for (int s = -1; s <= 1; s += 2) {
            double x0 = s * l / 2, x1 = s * (l / 2 - 16.5);
            Path2D box = new Path2D.Double();
            box.moveTo(x0, -20.16);
            box.lineTo(x1, -20.16);
            box.lineTo(x1, 20.16);
            box.lineTo(x0, 20.16);
            c.stroke(t.toLocal().createTransformedShape(box), line, 0.12);
        }
    }

    /** The deployment origin as a surveyor's station mark, sized in pixels. */
    static void origin(PlanCanvas c) {
        double m = c.metresPerPixel();
        double r = 7 * m, arm = 13 * m;
        c.stroke(new Ellipse2D.Double(-r, -r, 2 * r, 2 * r), Palette.INK, 1.5 * m);
        c.line(new LocalPoint(-arm, 0), new LocalPoint(arm, 0), Palette.INK, 1.5 * m);
        c.line(new LocalPoint(0, -arm), new LocalPoint(0, arm), Palette.INK, 1.5 * m);
    }
}
