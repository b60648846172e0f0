package org.netconsole.app.gui;

import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * Puts map labels beside their markers: on the side farthest from the marker's links, never over
 * another label or marker. A label that fits nowhere is left out (the node table and the details
 * pane still carry it). One instance per paint; used on the EDT only.
 */
final class LabelPlacer {
    /** Screen angles tried, in order of preference when equally clear of links: up, down, right, left, diagonals. */
    private static final double[] SIDES = {-90, 90, 0, 180, -45, -135, 45, 135};
    /** Clear space between a marker's edge and its label, so a selection ring stays visible. */
    static final double GAP = 6;

    private final List<Rectangle2D> taken = new ArrayList<>();

    /** Keeps labels off a marker (a node disc, a NavMote diamond). */
    void block(Rectangle2D r) {
        taken.add(r);
    }

    /**
     * Finds a free box of {@code w} x {@code h} beside a marker of radius {@code r} centred at
     * ({@code x}, {@code y}) and reserves it; {@code linkAngles} are the screen angles (radians,
     * y down) of the links leaving the marker. Returns null when every side is taken.
     */
    Rectangle2D place(double x, double y, double r, double w, double h, double... linkAngles) {
        return place(x, y, r, w, h, h, linkAngles);
    }

    /**
     * As {@link #place(double, double, double, double, double, double...)} for a label whose first
     * line is {@code firstH} high: beside the marker (left or right) that line sits level with it,
     * so a second line hangs below instead of reaching up into the neighbours' labels.
     */
    Rectangle2D place(double x, double y, double r, double w, double h, double firstH, double[] linkAngles) {
        List<Double> sides = new ArrayList<>();
        for (double s : SIDES) {
            sides.add(Math.toRadians(s));
        }
        // stable sort: the side with the widest clearance from every link first
        sides.sort(Comparator.comparingDouble((Double a) -> -Math.rint(clearance(a, linkAngles) * 1e6)));
        for (double a : sides) {
            double ux = Math.cos(a);
            double uy = Math.sin(a);
            double d = r + GAP + Math.abs(ux) * w / 2 + Math.abs(uy) * h / 2;
            double top = Math.abs(uy) < 1e-9 ? y - firstH / 2 : y + uy * d - h / 2;
            Rectangle2D box = new Rectangle2D.Double(x + ux * d - w / 2, top, w, h);
            if (free(box)) {
                taken.add(box);
                return box;
            }
        }
        return null;
    }

    private boolean free(Rectangle2D box) {
        for (Rectangle2D t : taken) {
            if (t.intersects(box)) {
                return false;
            }
        }
        return true;
    }

    /** Smallest angle between {@code a} and any link; pi when there are none. */
    static double clearance(double a, double[] linkAngles) {
        double best = Math.PI;
        for (double l : linkAngles) {
            double d = Math.abs(Math.IEEEremainder(a - l, 2 * Math.PI));
            best = Math.min(best, d);
        }
        return best;
    }
}
