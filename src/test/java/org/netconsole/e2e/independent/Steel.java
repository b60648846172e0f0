package org.netconsole.e2e.independent;

import java.util.List;

/**
 * A magnetised steel member near the walk, in the magnetic-charge model of a bar magnet: a bar magnetised
 * along its length carries a pole of strength +q at one end and -q at the other, and each pole's field is
 * B = (mu0 / 4 pi) q r / |r|^3 (r from the pole to the point). mu0 / 4 pi = 1e-7 T m / A, so with q in A m and
 * r in metres B is 0.1 q / r^2 microtesla. Columns stand vertical (magnetised by the vertical field, north
 * pole at the floor), radiators and door frames lie along the wall, an elevator's rails run floor to ceiling.
 * Positions: metres east and north, height above the floor; the sensor is on the waist, 1 m up.
 *
 * @param e1 first pole (+q), east
 * @param n1 north
 * @param h1 height
 * @param e2 second pole (-q), east
 * @param n2 north
 * @param h2 height
 * @param q  pole strength, A m
 */
record Steel(double e1, double n1, double h1, double e2, double n2, double h2, double q) {
    static final double SENSOR_HEIGHT_M = 1.0;

    /** A vertical column from the floor to {@code height}, its north pole at the floor. */
    static Steel column(double e, double n, double height, double q) {
        return new Steel(e, n, 0, e, n, height, q);
    }

    /** A horizontal member along the wall (radiator, door frame, beam) from (e1, n1) to (e2, n2) at height h. */
    static Steel along(double e1, double n1, double e2, double n2, double h, double q) {
        return new Steel(e1, n1, h, e2, n2, h, q);
    }

    /** {north, east, down} microtesla at ground point (e, n), the sensor at waist height. */
    double[] at(double e, double n) {
        double[] b = new double[3];
        pole(b, e1, n1, h1, q, e, n);
        pole(b, e2, n2, h2, -q, e, n);
        return b;
    }

    private static void pole(double[] b, double pe, double pn, double ph, double q, double e, double n) {
        double rn = n - pn;
        double re = e - pe;
        double rd = ph - SENSOR_HEIGHT_M; // down is positive: a pole above the sensor is at negative down
        double r2 = Math.max(0.09, rn * rn + re * re + rd * rd); // not closer than 0.3 m: the walker is beside it
        double k = 0.1 * q / (r2 * Math.sqrt(r2));
        b[0] += k * rn;
        b[1] += k * re;
        b[2] += k * rd;
    }

    /** The sum of several members' fields. */
    static double[] sum(List<Steel> steel, double e, double n) {
        double[] b = new double[3];
        for (Steel s : steel) {
            double[] f = s.at(e, n);
            b[0] += f[0];
            b[1] += f[1];
            b[2] += f[2];
        }
        return b;
    }
}
