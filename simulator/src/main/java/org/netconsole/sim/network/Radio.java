package org.netconsole.sim.network;

/**
 * Packet reception versus distance: certain within half the range, falling linearly to nothing at
 * the range (a simple "grey zone" model of low-power 433 MHz links near the ground).
 */
public final class Radio {
    private Radio() {}

    /** Probability that a packet over {@code d} metres is received, for a link of {@code range}. */
    public static double quality(double d, double range) {
        if (d <= 0.5 * range) {
            return 1;
        }
        return Math.max(0, Math.min(1, (range - d) / (0.5 * range)));
    }

    /** The 0..255 link-quality byte (255 = every packet heard). */
    public static int qualityByte(double q) {
        return (int) Math.round(255 * Math.max(0, Math.min(1, q)));
    }
}
