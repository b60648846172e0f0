package org.netconsole.sim.walker;

/** The smooth curves a walk is made of: position within a step, envelopes and cross-fades. */
final class Curves {
    private Curves() {}

    /** Quintic Hermite with zero end accelerations, on u in [0, 1]. */
    static double quintic(double p0, double v0, double p1, double v1, double u) {
        double u2 = u * u;
        double u3 = u2 * u;
        double u4 = u3 * u;
        double u5 = u4 * u;
        double h0 = 1 - 10 * u3 + 15 * u4 - 6 * u5;
        double h1 = u - 6 * u3 + 8 * u4 - 3 * u5;
        double h4 = -4 * u3 + 7 * u4 - 3 * u5;
        double h5 = 10 * u3 - 15 * u4 + 6 * u5;
        return p0 * h0 + v0 * h1 + v1 * h4 + p1 * h5;
    }

    static double smoother(double x) {
        if (x <= 0) {
            return 0;
        }
        if (x >= 1) {
            return 1;
        }
        return x * x * x * (x * (6 * x - 15) + 10);
    }
}
