package org.netconsole.maps.geo;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.netconsole.maps.LocalPoint;

class LocalTangentPlaneTest {

    /** Vincenty (1975) inverse on WGS-84: an independent reference for distance and azimuth. */
    static double[] vincentyInverse(double lat1d, double lon1d, double lat2d, double lon2d) {
        double a = LocalTangentPlane.A, f = LocalTangentPlane.F, b = a * (1 - f);
        double l = Math.toRadians(lon2d - lon1d);
        double u1 = Math.atan((1 - f) * Math.tan(Math.toRadians(lat1d)));
        double u2 = Math.atan((1 - f) * Math.tan(Math.toRadians(lat2d)));
        double su1 = Math.sin(u1), cu1 = Math.cos(u1), su2 = Math.sin(u2), cu2 = Math.cos(u2);
        double lambda = l, sinS = 0, cosS = 0, sigma = 0, cos2a = 0, cos2sm = 0;
        for (int i = 0; i < 200; i++) {
            double sl = Math.sin(lambda), cl = Math.cos(lambda);
            sinS = Math.hypot(cu2 * sl, cu1 * su2 - su1 * cu2 * cl);
            cosS = su1 * su2 + cu1 * cu2 * cl;
            sigma = Math.atan2(sinS, cosS);
            double sinA = cu1 * cu2 * sl / sinS;
            cos2a = 1 - sinA * sinA;
            cos2sm = cos2a == 0 ? 0 : cosS - 2 * su1 * su2 / cos2a;
            double c = f / 16 * cos2a * (4 + f * (4 - 3 * cos2a));
            double next =
                    l + (1 - c) * f * sinA * (sigma + c * sinS * (cos2sm + c * cosS * (-1 + 2 * cos2sm * cos2sm)));
            if (Math.abs(next - lambda) < 1e-13) {
                lambda = next;
                break;
            }
            lambda = next;
        }
        double uSq = cos2a * (a * a - b * b) / (b * b);
        double bigA = 1 + uSq / 16384 * (4096 + uSq * (-768 + uSq * (320 - 175 * uSq)));
        double bigB = uSq / 1024 * (256 + uSq * (-128 + uSq * (74 - 47 * uSq)));
        double ds = bigB
                * sinS
                * (cos2sm
                        + bigB
                                / 4
                                * (cosS * (-1 + 2 * cos2sm * cos2sm)
                                        - bigB / 6 * cos2sm * (-3 + 4 * sinS * sinS) * (-3 + 4 * cos2sm * cos2sm)));
        double s = b * bigA * (sigma - ds);
        double az = Math.toDegrees(Math.atan2(cu2 * Math.sin(lambda), cu1 * su2 - su1 * cu2 * Math.cos(lambda)));
        return new double[] {s, (az + 360) % 360};
    }

    @Test
    void anchorMapsToOrigin() {
        LocalTangentPlane p = LocalTangentPlane.at(48.1372, 11.5756);
        GeodeticPoint g = p.toGeodetic(0, 0);
        assertThat(g.latDeg()).isCloseTo(48.1372, within(1e-12));
        assertThat(g.lonDeg()).isCloseTo(11.5756, within(1e-12));
        assertThat(g.heightM()).isCloseTo(0, within(1e-6));
    }

    @Test
    void ecefMatchesClosedFormOnTheEquatorAndPole() {
        double[] eq = LocalTangentPlane.geodeticToEcef(0, 90, 0);
        assertThat(eq[0]).isCloseTo(0, within(1e-6));
        assertThat(eq[1]).isCloseTo(LocalTangentPlane.A, within(1e-6));
        double[] pole = LocalTangentPlane.geodeticToEcef(90, 0, 0);
        assertThat(pole[2]).isCloseTo(LocalTangentPlane.A * (1 - LocalTangentPlane.F), within(1e-6));
    }

    @Test
    void distanceAndAzimuthAgreeWithVincentyWithinTheDocumentedBound() {
        double rMin = 6_335_439.0; // WGS-84 meridian radius at the equator, the smallest curvature radius
        double[] distances = {10, 100, 1000, 5000};
        double[] worst = new double[distances.length];
        for (double lat : new double[] {-33.9, 0.5, 40.0, 65.0}) {
            LocalTangentPlane p = LocalTangentPlane.at(lat, 151.2);
            for (int k = 0; k < distances.length; k++) {
                double d = distances[k];
                for (double bearing = 0; bearing < 360; bearing += 45) {
                    double e = d * Math.sin(Math.toRadians(bearing)), n = d * Math.cos(Math.toRadians(bearing));
                    GeodeticPoint g = p.toGeodetic(e, n);
                    double[] ref = vincentyInverse(lat, 151.2, g.latDeg(), g.lonDeg());
                    double bound = d * d * d / (3 * rMin * rMin);
                    assertThat(d - ref[0])
                            .as("shortening at %s m, bearing %s, lat %s", d, bearing, lat)
                            .isBetween(-1e-6, bound * 1.05 + 1e-6);
                    worst[k] = Math.max(worst[k], d - ref[0]);
                    double dAz = ((ref[1] - bearing + 540) % 360) - 180;
                    assertThat(dAz).isCloseTo(0, within(1e-4));
                }
            }
        }
        // the measured shortening against the figures docs/MAPS.md quotes: 8 um at 1 km, 1 mm at 5 km
        assertThat(worst[2]).as("worst shortening at 1 km").isBetween(7e-6, 8.5e-6);
        assertThat(worst[3]).as("worst shortening at 5 km").isBetween(0.9e-3, 1.05e-3);
    }

    @Test
    void toLocalInvertsToGeodetic() {
        LocalTangentPlane p = LocalTangentPlane.at(-12.05, -77.04);
        for (double e = -3000; e <= 3000; e += 750) {
            for (double n = -3000; n <= 3000; n += 750) {
                LocalPoint back = p.toLocal(p.toGeodetic(e, n));
                assertThat(back.east()).isCloseTo(e, within(1e-6));
                assertThat(back.north()).isCloseTo(n, within(1e-6));
            }
        }
    }

    @Test
    void oneMetreNorthIsOneMetreAlongTheMeridian() {
        // meridian radius of curvature M = a(1-e2)/(1-e2 sin^2)^1.5 gives dlat = 1 m / M
        double lat = 52.0;
        double s = Math.sin(Math.toRadians(lat));
        double m = LocalTangentPlane.A * (1 - LocalTangentPlane.E2) / Math.pow(1 - LocalTangentPlane.E2 * s * s, 1.5);
        GeodeticPoint g = LocalTangentPlane.at(lat, 4.0).toGeodetic(0, 1);
        assertThat(Math.toRadians(g.latDeg() - lat) * m).isCloseTo(1.0, within(1e-6));
    }
}
