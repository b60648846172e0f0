package org.netconsole.core.step;

import org.netconsole.core.msg.SensorRange;

/**
 * A candidate extremum of the 8-sample moving average of az, with the six channels averaged
 * over the same 8 samples. Accelerations in m/s^2 (gravity-positive, body axes X forward,
 * Y right, Z down), magnetic field in microtesla.
 *
 * @param max  true for a maximum ('M'), false for a minimum ('m')
 * @param tick sample index of the extremum
 * @param seq  unwrapped lineSeq of the line it came from (of the raw line at {@code tick} in raw mode)
 */
public record Extremum(
        boolean max, int tick, long seq, double ax, double ay, double az, double mx, double my, double mz) {
    /** 1 g, m/s^2. */
    public static final double G = 9.80665;
    /** m/s^2 per milli-g. */
    public static final double MS2_PER_MG = G / 1000.0;
    /** microtesla per line unit (10 nT). */
    public static final double UT_PER_UNIT = 0.01;

    /** Whether all three accelerations are values the sensor can report ({@link SensorRange}, the rule for lines). */
    public boolean accelerationPlausible() {
        return accelerationPlausible(ax, ay, az);
    }

    static boolean accelerationPlausible(double ax, double ay, double az) {
        return SensorRange.accelerationInRange(ax / MS2_PER_MG)
                && SensorRange.accelerationInRange(ay / MS2_PER_MG)
                && SensorRange.accelerationInRange(az / MS2_PER_MG);
    }
}
