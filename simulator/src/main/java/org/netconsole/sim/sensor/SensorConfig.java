package org.netconsole.sim.sensor;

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
 */
public record SensorConfig(double sampleRateHz, EarthField field, BodyIron iron, Mounting mounting,
                           double accelNoiseMg, double magNoiseUt, double accelRangeMg, double magRangeUt) {
    public static final double G = 9.80665;

    public static SensorConfig of(EarthField field, BodyIron iron, Mounting mounting) {
        return new SensorConfig(30.0, field, iron, mounting, 2.0, 0.05, 2000, 100);
    }
}
