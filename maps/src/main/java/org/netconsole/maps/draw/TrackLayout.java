package org.netconsole.maps.draw;

import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.geom.RoundRectangle2D;
import org.netconsole.maps.LocalPoint;

/**
 * Where a standard athletics track lies in the local frame: the centre between its two bend
 * centres, the compass bearing of the home straight's running direction, the lane-1 measuring-line
 * geometry (straight length, radius) and the lane layout.
 *
 * <p>The home straight is on the right of the centre when looking along {@code axisBearingDeg}, so
 * running it in that direction and turning left into the bend is the standard anticlockwise lap.
 *
 * @param measuringOffsetM lane 1's measuring line lies this far outside the kerb (World Athletics:
 *        0.30 m with a raised kerb), so the kerb radius is {@code lane1RadiusM - measuringOffsetM}
 * @param zeroFromBendM where distance 0 of the lane-1 marks is (the walk's start line), measured
 *        back along the home straight from its end; the finish line itself is drawn at the end of
 *        the home straight, as in competition
 */
public record TrackLayout(
        LocalPoint centre,
        double axisBearingDeg,
        double straightM,
        double lane1RadiusM,
        int lanes,
        double laneWidthM,
        double measuringOffsetM,
        double zeroFromBendM) {

    /** World Athletics: lane 1 is measured 0.30 m outside a raised kerb. */
    public static final double KERB_TO_MEASURING_LINE_M = 0.30;
    /** World Athletics: lanes are 1.22 m wide (including the 50 mm line on the right). */
    public static final double LANE_WIDTH_M = 1.22;
    /** A standard track has 8 lanes. */
    public static final int LANES = 8;

    public double kerbRadiusM() {
        return lane1RadiusM - measuringOffsetM;
    }

    public double outerRadiusM() {
        return kerbRadiusM() + lanes * laneWidthM;
    }

    /** Lane 1 measuring-line length: two straights and a full circle. */
    public double lane1LengthM() {
        return 2 * straightM + 2 * Math.PI * lane1RadiusM;
    }

    /** Track-frame (u along the home straight's running direction, v to its left) to local metres. */
    public AffineTransform toLocal() {
        double b = Math.toRadians(axisBearingDeg);
        // unit u = (sin b, cos b) in east/north, unit v (left of u) = (-cos b, sin b)
        return new AffineTransform(Math.sin(b), Math.cos(b), -Math.cos(b), Math.sin(b), centre.east(), centre.north());
    }

    public LocalPoint at(double u, double v) {
        double b = Math.toRadians(axisBearingDeg);
        return new LocalPoint(
                centre.east() + u * Math.sin(b) - v * Math.cos(b), centre.north() + u * Math.cos(b) + v * Math.sin(b));
    }

    /** The stadium outline at distance r from the bend centres, in local metres. */
    public Shape outline(double r) {
        Shape s = new RoundRectangle2D.Double(-straightM / 2 - r, -r, straightM + 2 * r, 2 * r, 2 * r, 2 * r);
        return toLocal().createTransformedShape(s);
    }

    /**
     * Point on the lane-1 measuring line {@code d} metres after the zero (start line) in the running
     * direction, in track coordinates {u, v}.
     */
    public double[] alongLane1(double d) {
        double r = lane1RadiusM, s = straightM;
        double x = ((d % lane1LengthM()) + lane1LengthM()) % lane1LengthM();
        // start at the zero: home straight at v = -r, u = s/2 - zeroFromBend
        double u0 = s / 2 - zeroFromBendM;
        double rest = zeroFromBendM;
        if (x <= rest) {
            return new double[] {u0 + x, -r};
        }
        x -= rest;
        double bend = Math.PI * r;
        if (x <= bend) {
            double a = -Math.PI / 2 + x / r;
            return new double[] {s / 2 + r * Math.cos(a), r * Math.sin(a)};
        }
        x -= bend;
        if (x <= s) {
            return new double[] {s / 2 - x, r};
        }
        x -= s;
        if (x <= bend) {
            double a = Math.PI / 2 + x / r;
            return new double[] {-s / 2 + r * Math.cos(a), r * Math.sin(a)};
        }
        x -= bend;
        return new double[] {-s / 2 + x, -r};
    }

    /** {@link #alongLane1} in local metres. */
    public LocalPoint lane1Point(double d) {
        double[] p = alongLane1(d);
        return at(p[0], p[1]);
    }
}
