package org.netconsole.sim.site;

/** A point or offset on the ground, metres east and north of the deployment origin. */
public record Vec2(double east, double north) {
    public Vec2 plus(Vec2 o) {
        return new Vec2(east + o.east, north + o.north);
    }

    public Vec2 minus(Vec2 o) {
        return new Vec2(east - o.east, north - o.north);
    }

    public Vec2 times(double k) {
        return new Vec2(east * k, north * k);
    }

    public double distance(Vec2 o) {
        return StrictMath.hypot(east - o.east, north - o.north);
    }

    /** Unit vector along a heading (degrees clockwise from true north): east = sin h, north = cos h. */
    public static Vec2 ofHeading(double headingDeg) {
        double h = Math.toRadians(headingDeg);
        return new Vec2(StrictMath.sin(h), StrictMath.cos(h));
    }

    /** Heading of this offset in degrees clockwise from north, in [0, 360). */
    public double headingDeg() {
        double h = Math.toDegrees(StrictMath.atan2(east, north));
        return h < 0 ? h + 360 : h;
    }
}
