package org.netconsole.maps;

/** A position in the deployment's local frame: metres east and north of the deployment origin. */
public record LocalPoint(double east, double north) {

    public LocalPoint {
        if (!Double.isFinite(east) || !Double.isFinite(north)) {
            throw new IllegalArgumentException("local point must be finite, got (" + east + ", " + north + ")");
        }
    }

    public double distanceTo(LocalPoint o) {
        return Math.hypot(east - o.east, north - o.north);
    }
}
