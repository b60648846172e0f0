package org.netconsole.sim.site;

/**
 * A magnetised steel object near the walk (a column, a radiator, an elevator's cabin and rails, a
 * cabinet) as a point dipole: B = mu0/(4 pi) (3 (m.r) r / |r|^5 - m / |r|^3). Steel is magnetised by
 * the Earth's field (induced, mostly along it) and by its history (remanent, any direction); at the
 * distances a walker passes, a metre or two, the dipole term dominates. Its field is curl- and
 * divergence-free, so magnitude, dip and direction change together over a few metres, as they do
 * indoors (real walks: 16-85 uT where the Earth's field is 49 uT).
 *
 * @param position where it stands, metres east/north of the deployment origin
 * @param heightM  its height above the floor (the sensor is at {@link #SENSOR_HEIGHT_M})
 * @param northAm2 magnetic moment, north component, A m^2
 * @param eastAm2  east component
 * @param downAm2  down component
 */
public record MagneticDipole(Vec2 position, double heightM, double northAm2, double eastAm2, double downAm2)
        implements LocalField {
    /** A NavMote on the waist: about a metre above the floor. */
    public static final double SENSOR_HEIGHT_M = 1.0;
    /** mu0 / 4 pi in uT m / (A m^2) per m^-3: 1e-7 T m/A. */
    static final double MU0_4PI_UT = 0.1;
    /** Nearer than this the object is not a point (and the walker does not walk through steel). */
    static final double MIN_DISTANCE_M = 0.3;

    @Override
    public double[] at(Vec2 p) {
        // from the dipole to the sensor, NED
        double rn = p.north() - position.north();
        double re = p.east() - position.east();
        double rd = heightM - SENSOR_HEIGHT_M;
        double d = StrictMath.sqrt(rn * rn + re * re + rd * rd);
        double r = Math.max(MIN_DISTANCE_M, d);
        if (d < r) { // inside the object: the field at its surface, same direction
            double k = d > 0 ? r / d : 0;
            rn *= k;
            re *= k;
            rd = d > 0 ? rd * k : r;
        }
        double r3 = r * r * r;
        double mr = (northAm2 * rn + eastAm2 * re + downAm2 * rd) / (r * r);
        return new double[] {
            MU0_4PI_UT * (3 * mr * rn - northAm2) / r3,
            MU0_4PI_UT * (3 * mr * re - eastAm2) / r3,
            MU0_4PI_UT * (3 * mr * rd - downAm2) / r3
        };
    }
}
