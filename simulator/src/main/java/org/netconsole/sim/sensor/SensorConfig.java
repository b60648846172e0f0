package org.netconsole.sim.sensor;

import java.util.List;
import org.netconsole.sim.site.LocalField;
import org.netconsole.sim.site.Vec2;

/**
 * The NavMote's sensor (Leica DMC-SX) and its environment.
 *
 * @param sampleRateHz  30 Hz, the NavMote's rate (paper section III-B.1)
 * @param accelNoiseMg  white accelerometer noise, mg RMS per axis (MEMS accelerometers of the DMC-SX
 *                      class: ~1..3 mg RMS in a 15 Hz bandwidth)
 * @param magNoiseUt    white magnetometer noise, uT RMS per axis (DMC-SX: 0.5 deg azimuth 2-sigma,
 *                      i.e. ~0.25 deg of a ~21 uT horizontal field = 0.09 uT for everything; we give
 *                      the sensor noise 0.05 uT)
 * @param accelRangeMg  accelerometer full scale (DMC-SX: 2 g)
 * @param magRangeUt    magnetometer full scale (DMC-SX: 100 uT)
 * @param anomalies     local disturbances of the field (steel indoors: the site's and the scenario's)
 */
public record SensorConfig(
        double sampleRateHz,
        EarthField field,
        BodyIron iron,
        Mounting mounting,
        double accelNoiseMg,
        double magNoiseUt,
        double accelRangeMg,
        double magRangeUt,
        List<LocalField> anomalies) {
    public static final double G = 9.80665;

    public SensorConfig {
        anomalies = List.copyOf(anomalies);
    }

    public static SensorConfig of(EarthField field, BodyIron iron, Mounting mounting, List<LocalField> anomalies) {
        return new SensorConfig(30.0, field, iron, mounting, 2.0, 0.05, 2000, 100, List.copyOf(anomalies));
    }

    /** The Earth field plus the local anomalies at ground position p, NED uT. */
    public Vec3 fieldAt(Vec2 p) {
        Vec3 b = field.ned();
        for (LocalField a : anomalies) {
            double[] d = a.at(p);
            b = b.plus(new Vec3(d[0], d[1], d[2]));
        }
        return b;
    }
}
