package org.netconsole.maps;

import org.netconsole.maps.geo.GeodeticPoint;

/**
 * A georeferencing control point: the operator clicked {@code pixel} and stated where that is on the
 * ground, either in local metres or in WGS-84 latitude/longitude (exactly one of the two).
 */
public record PixelControlPoint(String label, PixelPoint pixel, LocalPoint local, GeodeticPoint geodetic) {

    public PixelControlPoint {
        if (pixel == null) {
            throw new IllegalArgumentException("control point needs a pixel");
        }
        if ((local == null) == (geodetic == null)) {
            throw new IllegalArgumentException("control point needs exactly one of local metres or lat/lon");
        }
        label = label == null ? "" : label;
    }

    public static PixelControlPoint metres(String label, double x, double y, double east, double north) {
        return new PixelControlPoint(label, new PixelPoint(x, y), new LocalPoint(east, north), null);
    }

    public static PixelControlPoint latLon(String label, double x, double y, double latDeg, double lonDeg) {
        return new PixelControlPoint(label, new PixelPoint(x, y), null, new GeodeticPoint(latDeg, lonDeg));
    }
}
