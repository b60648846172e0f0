package org.netconsole.core.step;

import java.util.List;

/**
 * The turn bridge's heading cue: the magnetic heading change across a pause between two bouts, from stride means
 * (gravity from the mean acceleration, the field projected on the plane normal to it).
 */
final class StrideHeading {
    private StrideHeading() {}

    /** A 3-vector (acceleration m/s^2 or field uT, body axes). */
    record Vec3(double x, double y, double z) {
        static final Vec3 ZERO = new Vec3(0, 0, 0);

        Vec3 plus(double dx, double dy, double dz) {
            return new Vec3(x + dx, y + dy, z + dz);
        }

        double dot(Vec3 o) {
            return x * o.x + y * o.y + z * o.z;
        }

        double norm() {
            return Math.sqrt(x * x + y * y + z * z);
        }

        Vec3 over(double d) {
            return new Vec3(x / d, y / d, z / d);
        }

        /** This vector less its component along the unit vector {@code u}. */
        Vec3 normalTo(Vec3 u) {
            double d = dot(u);
            return new Vec3(x - d * u.x, y - d * u.y, z - d * u.z);
        }
    }

    /**
     * Magnetic heading change, deg, between the last stride (up to two steps) before the gap after step k and
     * the first stride after it, step kb on: the mean field of each stride projected on the plane normal to the
     * mean acceleration of both (gravity; a stride's walking accelerations cancel in its mean). Uncalibrated, so hard
     * iron shrinks a turn rather than inventing one.
     */
    static double turnDeg(List<Extremum> c, List<StepPair> steps, int k, int kb) {
        Vec3 g = Vec3.ZERO;
        Vec3 ma = Vec3.ZERO;
        Vec3 mb = Vec3.ZERO;
        for (int j = Math.max(0, k - 1); j <= k; j++) {
            for (int e : extrema(steps.get(j))) {
                Extremum x = c.get(e);
                g = g.plus(x.ax(), x.ay(), x.az());
                ma = ma.plus(x.mx(), x.my(), x.mz());
            }
        }
        for (int j = kb; j <= Math.min(steps.size() - 1, kb + 1); j++) {
            for (int e : extrema(steps.get(j))) {
                Extremum x = c.get(e);
                g = g.plus(x.ax(), x.ay(), x.az());
                mb = mb.plus(x.mx(), x.my(), x.mz());
            }
        }
        double gn = g.norm();
        if (!(gn > 0)) {
            return 0;
        }
        Vec3 down = g.over(gn);
        Vec3 ha = ma.normalTo(down);
        Vec3 hb = mb.normalTo(down);
        double na = ha.norm();
        double nb = hb.norm();
        if (!(na > 0) || !(nb > 0)) {
            return 0;
        }
        double cos = ha.dot(hb) / (na * nb);
        return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos))));
    }

    private static int[] extrema(StepPair p) {
        return new int[] {p.max(), p.min()};
    }
}
