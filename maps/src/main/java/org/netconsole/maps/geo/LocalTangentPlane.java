package org.netconsole.maps.geo;

import org.netconsole.maps.LocalPoint;

/**
 * East-north-up (ENU) local tangent plane around a geodetic anchor on the WGS-84 ellipsoid: the
 * conversion between the deployment's local metres (east/north of the origin) and latitude/longitude.
 *
 * <p>The conversion is exact for the plane: a local point (e, n, u=0) is taken to ECEF through the
 * anchor's rotation and then to geodetic coordinates with Bowring's iteration (converged to below
 * 1e-12 rad). The only approximation is the model itself: dead reckoning measures distances along the
 * ground, the plane is tangent at the anchor. A plane distance d lies about d^3 / (3 R^2) further
 * than the ground distance it is taken for: 8 um at 1 km, 1 mm at 5 km (R = 6371 km); the plane also rises
 * d^2 / (2R) above the ellipsoid (8 cm at 1 km), which the export drops by reporting the geodetic
 * point's horizontal position only. See docs/MAPS.md.
 */
public record LocalTangentPlane(GeodeticPoint anchor) {

    /** WGS-84 semi-major axis (m). */
    public static final double A = 6_378_137.0;
    /** WGS-84 flattening. */
    public static final double F = 1.0 / 298.257223563;
    /** First eccentricity squared. */
    public static final double E2 = F * (2 - F);

    private static final double B = A * (1 - F);
    private static final double EP2 = E2 / (1 - E2);

    public LocalTangentPlane {
        if (anchor == null) {
            throw new IllegalArgumentException("anchor must not be null");
        }
        if (Math.abs(anchor.latDeg()) > 89.9) {
            throw new IllegalArgumentException(
                    "a local tangent plane at the pole is not supported (lat " + anchor.latDeg() + ")");
        }
    }

    public static LocalTangentPlane at(double latDeg, double lonDeg) {
        return new LocalTangentPlane(new GeodeticPoint(latDeg, lonDeg));
    }

    /** Local metres (on the plane, up = 0) to WGS-84; the returned height is the plane's height. */
    public GeodeticPoint toGeodetic(double east, double north) {
        double[] ecef = enuToEcef(east, north, 0.0);
        return ecefToGeodetic(ecef[0], ecef[1], ecef[2]);
    }

    public GeodeticPoint toGeodetic(LocalPoint p) {
        return toGeodetic(p.east(), p.north());
    }

    /** WGS-84 to local metres: the point's ENU east/north components relative to the anchor. */
    public LocalPoint toLocal(GeodeticPoint p) {
        double[] x = geodeticToEcef(p.latDeg(), p.lonDeg(), p.heightM());
        double[] o = geodeticToEcef(anchor.latDeg(), anchor.lonDeg(), anchor.heightM());
        double dx = x[0] - o[0], dy = x[1] - o[1], dz = x[2] - o[2];
        double lat = Math.toRadians(anchor.latDeg()), lon = Math.toRadians(anchor.lonDeg());
        double sl = Math.sin(lat), cl = Math.cos(lat), so = Math.sin(lon), co = Math.cos(lon);
        double e = -so * dx + co * dy;
        double n = -sl * co * dx - sl * so * dy + cl * dz;
        return new LocalPoint(e, n);
    }

    double[] enuToEcef(double e, double n, double u) {
        double lat = Math.toRadians(anchor.latDeg()), lon = Math.toRadians(anchor.lonDeg());
        double sl = Math.sin(lat), cl = Math.cos(lat), so = Math.sin(lon), co = Math.cos(lon);
        double[] o = geodeticToEcef(anchor.latDeg(), anchor.lonDeg(), anchor.heightM());
        return new double[] {
            o[0] - so * e - sl * co * n + cl * co * u, o[1] + co * e - sl * so * n + cl * so * u, o[2] + cl * n + sl * u
        };
    }

    /** Geodetic (degrees, metres) to Earth-centred Earth-fixed (metres). */
    public static double[] geodeticToEcef(double latDeg, double lonDeg, double h) {
        double lat = Math.toRadians(latDeg), lon = Math.toRadians(lonDeg);
        double sl = Math.sin(lat), cl = Math.cos(lat);
        double nRadius = A / Math.sqrt(1 - E2 * sl * sl);
        return new double[] {
            (nRadius + h) * cl * Math.cos(lon), (nRadius + h) * cl * Math.sin(lon), (nRadius * (1 - E2) + h) * sl
        };
    }

    /** ECEF to geodetic: Bowring's parametric-latitude iteration, exact to machine precision here. */
    public static GeodeticPoint ecefToGeodetic(double x, double y, double z) {
        double p = Math.hypot(x, y);
        double lon = Math.atan2(y, x);
        double beta = Math.atan2(z, (1 - F) * p);
        double lat = 0;
        for (int i = 0; i < 10; i++) {
            double sb = Math.sin(beta), cb = Math.cos(beta);
            double next = Math.atan2(z + EP2 * B * sb * sb * sb, p - E2 * A * cb * cb * cb);
            double converged = Math.abs(next - lat);
            lat = next;
            beta = Math.atan2((1 - F) * Math.sin(lat), Math.cos(lat));
            if (converged < 1e-14) {
                break;
            }
        }
        double sl = Math.sin(lat);
        double nRadius = A / Math.sqrt(1 - E2 * sl * sl);
        double h = p * Math.cos(lat) + (z + E2 * nRadius * sl) * sl - nRadius;
        double lonDeg = Math.toDegrees(lon);
        // GPX and most readers want longitude in [-180, 180)
        return new GeodeticPoint(Math.toDegrees(lat), lonDeg >= 180 ? lonDeg - 360 : lonDeg, h);
    }
}
