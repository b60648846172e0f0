package org.netconsole.core.msg;

/**
 * What the NavMote's sensor, the Leica DMC-SX, can report (paper section III-A: "3-D-accelerometer
 * range of 2 g"), and what follows for a line that reports more.
 * The one place for both: step detection ({@code ExtremumExtractor}, {@code SessionLines.implausibleAsLost()},
 * via {@link Line.Sample#readable()}) and the tilt compensation (via {@code Extremum.accelerationPlausible()})
 * use it.
 *
 * <p>The sensor clips each raw sample to its range and an 'M'/'m' line is the mean of eight such samples,
 * so no channel of a real line lies outside it. One that does was corrupted after the NavMote wrote it (a
 * byte flipped in a NetMote's EEPROM and re-framed with a good CRC: ax = -32473 mg, a maximum of -24 g).
 * A byte belongs to one channel, so the channel beyond the range is the bad one:
 * <ul>
 *   <li>az: what step detection takes from the line (rule (a), the Weinberg length). There is no reading
 *   of its own to put in its place, so the line is a lost line for step detection and gap compensation,
 *   exactly as if the radio had lost it.</li>
 *   <li>ax or ay: they enter the step only through gravity, a stride mean over five extrema; the tilt
 *   compensation puts the same-phase neighbours' accelerations in their place and the line keeps its step
 *   (measured: taking it as lost instead loses its step and tilts the stride means of its neighbours
 *   across the hole, 4-6 deg of heading on three steps, docs/DEAD_RECKONING.md section 1b). A raw 'R'
 *   sample is different: the PC averages it itself, so any axis beyond the range makes it a lost sample
 *   ({@link #rawReading}).</li>
 * </ul>
 * The magnetometer's +-100 uT would allow the same test on the field; it is not applied (measured and
 * left to decide, docs/DEAD_RECKONING.md section 1b). A flip that stays inside the range cannot be told
 * from data here.
 */
public final class SensorRange {
    /** Accelerometer full scale per axis, milli-g (2 g). */
    public static final int ACC_RANGE_MG = 2000;
    /**
     * Slack for a value the PC computed in floating point (raw-mode means, unit conversions): half a line
     * unit, so that exactly the integer values within the range pass.
     */
    private static final double ROUNDING = 0.5;

    private SensorRange() {}

    /** Whether an acceleration along one body axis, milli-g, is a value the sensor can report. */
    public static boolean accelerationInRange(double mg) {
        return Math.abs(mg) <= ACC_RANGE_MG + ROUNDING;
    }

    /** Whether a sample is a reading step detection can use: its az (milli-g) within the range. Else it is taken as lost. */
    public static boolean stepReading(double azMg) {
        return accelerationInRange(azMg);
    }

    /**
     * Whether a raw 'R' sample is a reading: every accelerometer axis within the range. A raw sample enters the
     * PC's own 8-sample mean, where a corrupted ax or ay would stand at an eighth, inside the range, and tilt the
     * gravity of the extrema around it; so the whole sample is taken as lost (the mean restarts).
     */
    public static boolean rawReading(double axMg, double ayMg, double azMg) {
        return accelerationInRange(axMg) && accelerationInRange(ayMg) && accelerationInRange(azMg);
    }
}
