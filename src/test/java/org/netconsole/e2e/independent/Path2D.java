package org.netconsole.e2e.independent;

import java.util.ArrayList;
import java.util.List;

/**
 * A walked path in local metres (east, north), made of straight and circular pieces, parameterised
 * by distance along it. Headings are degrees from true north, clockwise.
 */
final class Path2D {
    /** One piece: start point, start heading, length, curvature (1/m, + turns right). */
    private record Piece(double e0, double n0, double h0Deg, double length, double curvature) {}

    private final List<Piece> pieces = new ArrayList<>();
    private double e;
    private double n;
    private double h;
    private double total;

    Path2D(double startEast, double startNorth, double headingDeg) {
        e = startEast;
        n = startNorth;
        h = headingDeg;
    }

    Path2D straight(double length) {
        return add(length, 0);
    }

    /** A circular arc turning {@code angleDeg} (positive right / clockwise) on radius {@code r}. */
    Path2D arc(double r, double angleDeg) {
        double len = r * Math.toRadians(Math.abs(angleDeg));
        return add(len, Math.signum(angleDeg) / r);
    }

    private Path2D add(double length, double curvature) {
        pieces.add(new Piece(e, n, h, length, curvature));
        double[] end = at(pieces.get(pieces.size() - 1), length);
        e = end[0];
        n = end[1];
        h = end[2];
        total += length;
        return this;
    }

    private static double[] at(Piece p, double s) {
        double h0 = Math.toRadians(p.h0Deg);
        if (p.curvature == 0) {
            return new double[] {p.e0 + s * Math.sin(h0), p.n0 + s * Math.cos(h0), p.h0Deg};
        }
        double k = p.curvature;
        double dh = k * s;
        // integral of (sin, cos)(h0 + k u) du from 0 to s
        double de = (Math.cos(h0) - Math.cos(h0 + dh)) / k;
        double dn = (Math.sin(h0 + dh) - Math.sin(h0)) / k;
        return new double[] {p.e0 + de, p.n0 + dn, p.h0Deg + Math.toDegrees(dh)};
    }

    double length() {
        return total;
    }

    /** {east, north, headingDeg, curvature} at distance s (clamped to the path). */
    double[] at(double s) {
        double rest = Math.max(0, Math.min(s, total));
        for (Piece p : pieces) {
            if (rest <= p.length || p == pieces.get(pieces.size() - 1)) {
                double[] r = at(p, Math.min(rest, p.length));
                return new double[] {r[0], r[1], r[2], p.curvature};
            }
            rest -= p.length;
        }
        return new double[] {e, n, h, 0};
    }

    /** Lane 1 of a 400 m track: straights 84.39 m, bends of radius 36.8 m, counter-clockwise laps. */
    static Path2D track(double startEast, double startNorth, double axisDeg, int laps) {
        Path2D p = new Path2D(startEast, startNorth, axisDeg);
        for (int i = 0; i < laps; i++) {
            p.straight(84.39).arc(36.8, -180).straight(84.39).arc(36.8, -180);
        }
        return p;
    }
}
