package org.netconsole.core.heading;

/** Angle helpers; radians inside, degrees at the interfaces. */
public final class Angles {
    private Angles() {
    }

    /** The signed difference b - a along the shorter arc, in (-pi, pi]. */
    public static double shortestArc(double a, double b) {
        double d = Math.IEEEremainder(b - a, 2 * Math.PI);
        return d == -Math.PI ? Math.PI : d;
    }

    /** Circular mean of two angles (the midpoint of the shorter arc between them). */
    public static double mean2(double a, double b) {
        return a + shortestArc(a, b) / 2;
    }

    /** Normalises to [0, 360). */
    public static double deg360(double deg) {
        double d = deg % 360.0;
        return d < 0 ? d + 360.0 : d;
    }
}
