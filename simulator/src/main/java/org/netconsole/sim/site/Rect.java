package org.netconsole.sim.site;

/** An axis-aligned rectangle on the ground (metres east/north of the deployment origin). */
public record Rect(double minEast, double minNorth, double maxEast, double maxNorth) {
    public Rect {
        if (maxEast <= minEast || maxNorth <= minNorth) {
            throw new IllegalArgumentException("empty rectangle");
        }
    }

    public boolean contains(Vec2 p) {
        return p.east() >= minEast && p.east() <= maxEast && p.north() >= minNorth && p.north() <= maxNorth;
    }

    public Vec2 centre() {
        return new Vec2((minEast + maxEast) / 2, (minNorth + maxNorth) / 2);
    }
}
