package org.netconsole.core.msg;

/**
 * What the NavMote's sensor, the Leica DMC-SX, can report (paper section III-A: "3-D-accelerometer
 * range of 2 g; 3-D-magnetometer range +-100 uT"). The one place that says whether a sample line's
 * values are physically possible; used by step detection ({@code ExtremumExtractor}, via
 * {@link Line.Sample#plausible()}) and by the tilt compensation ({@code Extremum.plausible()}).
 *
 * <p>A raw sample is clipped to the range by the sensor, and an 'M'/'m' line is the mean of eight
 * such samples, so no channel of a real line can lie outside it. A line that does was corrupted
 * after the NavMote wrote it (a byte flipped in a NetMote's EEPROM and re-framed with a good CRC:
 * ax = -32473 mg, a maximum of -24 g): it is no reading, and since any of its bytes may be the bad
 * one, none of its channels can be trusted. A flip that stays inside the range cannot be told from
 * data here.
 */
public final class SensorRange {
    /** Accelerometer full scale per axis, milli-g (2 g). */
    public static final int ACC_RANGE_MG = 2000;
    /** Magnetometer full scale per axis, line units of 10 nT (100 uT). */
    public static final int FIELD_RANGE_UNITS = 10_000;
    /**
     * Slack for a mean computed by the PC in floating point (raw mode, unit conversions): half a
     * line unit, so that exactly the integer values within the range pass.
     */
    private static final double ROUNDING = 0.5;

    private SensorRange() {
    }

    /**
     * Whether accelerations (milli-g) and field (10 nT units), each per body axis, are values the
     * sensor can report: every axis within its full scale.
     */
    public static boolean plausible(double axMg, double ayMg, double azMg, double mx, double my, double mz) {
        double a = ACC_RANGE_MG + ROUNDING;
        double m = FIELD_RANGE_UNITS + ROUNDING;
        return Math.abs(axMg) <= a && Math.abs(ayMg) <= a && Math.abs(azMg) <= a
                && Math.abs(mx) <= m && Math.abs(my) <= m && Math.abs(mz) <= m;
    }
}
