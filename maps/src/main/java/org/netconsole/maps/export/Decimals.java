package org.netconsole.maps.export;

import org.netconsole.core.text.AsciiBytes;

/**
 * Fixed-point text of a number, without String.format's or BigDecimal's cost: the trajectory files of a
 * 24-hour session hold 350,000 positions, and the general formatters cost more than the reconstruction.
 */
final class Decimals {
    private static final long[] SCALE = {1, 10, 100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000, 100_000_000};

    private Decimals() {}

    /** {@code v} rounded half-up to {@code decimals} (0..8) places, all of them written ("1.500"). */
    static AsciiBytes fixed(AsciiBytes sb, double v, int decimals) {
        long scale = SCALE[decimals];
        long r = Math.round(Math.abs(v) * scale);
        if (v < 0 && r != 0) {
            sb.append('-');
        }
        sb.append(r / scale);
        if (decimals == 0) {
            return sb;
        }
        sb.append('.');
        long frac = r % scale;
        for (long p = scale / 10; p > 1 && frac < p; p /= 10) {
            sb.append('0');
        }
        return sb.append(frac);
    }
}
