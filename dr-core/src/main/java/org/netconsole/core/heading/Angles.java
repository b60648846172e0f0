package org.netconsole.core.heading;

/** Angle helpers; radians inside, degrees at the interfaces. */
public final class Angles {
    private Angles() {}

    /** The signed difference b - a along the shorter arc, in (-pi, pi]. */
    public static double shortestArc(double a, double b) {
        // strictly within half a turn the difference itself; the rest apart and no local, so that C1 inlines this
        // (called per extremum; C1 refuses an inlinee larger than 35 bytes, or one with more than a few stack slots)
        return Math.abs(b - a) < Math.PI ? b - a : wrapped(b - a);
    }

    private static double wrapped(double d) {
        // within half a turn the remainder is d itself (the nearest multiple of 2 pi is 0; at pi exactly the tie
        // goes to the even 0): IEEEremainder is a native call where process's JIT (C1) has no intrinsic
        if (!(Math.abs(d) <= Math.PI)) {
            d = Math.IEEEremainder(d, 2 * Math.PI);
        }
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

    private static final double TAN_PI_8 = Math.sqrt(2) - 1;

    /**
     * atan2 to within 1e-8 rad, several times faster than {@link Math#atan2} (the re-run of a
     * 25,000-step session calls it per step on every knob move). Range reduction to |t| <= tan(pi/8),
     * then the odd Taylor series to t^17, whose remainder is below 3e-9 there.
     */
    public static double fastAtan2(double y, double x) {
        double ax = Math.abs(x);
        double ay = Math.abs(y);
        if (ax == 0 && ay == 0) {
            return 0;
        }
        boolean swap = ay > ax;
        double z = swap ? ax / ay : ay / ax; // [0, 1]
        double base = 0;
        if (z > TAN_PI_8) {
            z = (z - 1) / (z + 1);
            base = Math.PI / 4;
        }
        double z2 = z * z;
        double p = z
                * (1
                        + z2
                                * (-1.0 / 3
                                        + z2
                                                * (1.0 / 5
                                                        + z2
                                                                * (-1.0 / 7
                                                                        + z2
                                                                                * (1.0 / 9
                                                                                        + z2
                                                                                                * (-1.0 / 11
                                                                                                        + z2
                                                                                                                * (1.0
                                                                                                                                / 13
                                                                                                                        + z2
                                                                                                                                * (-1.0
                                                                                                                                                / 15
                                                                                                                                        + z2
                                                                                                                                                * (1.0
                                                                                                                                                        / 17)))))))));
        double a = base + p;
        if (swap) {
            a = Math.PI / 2 - a;
        }
        if (x < 0) {
            a = Math.PI - a;
        }
        return y < 0 ? -a : a;
    }
}
