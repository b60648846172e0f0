package org.netconsole.sim.sensor;

/**
 * The local geomagnetic field. Declination is east positive (a field pointing 3.5 deg west of true
 * north has declination -3.5); inclination is the dip below the horizontal (positive down, northern
 * hemisphere). Typical mid-latitude values (e.g. northern Indiana, where the paper's tests were
 * run): about 50..55 uT total, inclination about 65..70 deg, declination a few degrees west.
 */
public record EarthField(double declinationDeg, double inclinationDeg, double totalUt) {
    public EarthField {
        if (Math.abs(declinationDeg) > 180 || Math.abs(inclinationDeg) > 90 || !(totalUt > 0 && totalUt < 100)) {
            throw new IllegalArgumentException("implausible Earth field");
        }
    }

    public static EarthField midLatitude() {
        return new EarthField(-3.5, 65.0, 50.0);
    }

    /** Field in NED (north, east, down), uT. */
    public Vec3 ned() {
        double i = Math.toRadians(inclinationDeg);
        double d = Math.toRadians(declinationDeg);
        double h = totalUt * StrictMath.cos(i);
        return new Vec3(h * StrictMath.cos(d), h * StrictMath.sin(d), totalUt * StrictMath.sin(i));
    }

    public double horizontalUt() {
        return totalUt * StrictMath.cos(Math.toRadians(inclinationDeg));
    }
}
