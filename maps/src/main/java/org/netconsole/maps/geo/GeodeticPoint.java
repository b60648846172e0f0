package org.netconsole.maps.geo;

/**
 * A WGS-84 position in decimal degrees (latitude positive north, longitude positive east) and
 * an ellipsoidal height in metres.
 */
public record GeodeticPoint(double latDeg, double lonDeg, double heightM) {

    public GeodeticPoint {
        if (!(latDeg >= -90 && latDeg <= 90)) {
            throw new IllegalArgumentException("latitude must be within -90..90 degrees, got " + latDeg);
        }
        if (!(lonDeg >= -180 && lonDeg <= 180)) {
            throw new IllegalArgumentException("longitude must be within -180..180 degrees, got " + lonDeg);
        }
        if (!Double.isFinite(heightM)) {
            throw new IllegalArgumentException("height must be finite, got " + heightM);
        }
    }

    public GeodeticPoint(double latDeg, double lonDeg) {
        this(latDeg, lonDeg, 0.0);
    }
}
