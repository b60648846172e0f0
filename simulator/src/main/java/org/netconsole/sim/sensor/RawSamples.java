package org.netconsole.sim.sensor;

/**
 * The sensor's output, one row per 30 Hz tick: ax, ay, az in mg (gravity-positive), mx, my, mz in
 * units of 10 nT, already quantised, in the NavMote body frame (X forward, Y right, Z down).
 */
public final class RawSamples {
    private final int[][] channels;
    private final double rate;

    RawSamples(int[][] channels, double rate) {
        this.channels = channels;
        this.rate = rate;
    }

    /** Samples from six equally long channel arrays (copied), e.g. a recording or a test signal. */
    public static RawSamples of(int[][] channels, double rate) {
        if (channels.length != 6) {
            throw new IllegalArgumentException("six channels needed");
        }
        int[][] c = new int[6][];
        for (int i = 0; i < 6; i++) {
            if (channels[i].length != channels[0].length) {
                throw new IllegalArgumentException("channels differ in length");
            }
            c[i] = channels[i].clone();
        }
        return new RawSamples(c, rate);
    }

    public int size() {
        return channels[0].length;
    }

    public double sampleRateHz() {
        return rate;
    }

    /** Channel c (0..5: ax, ay, az, mx, my, mz) at tick. */
    public int get(int channel, int tick) {
        return channels[channel][tick];
    }

    public int[] row(int tick) {
        int[] r = new int[6];
        for (int c = 0; c < 6; c++) {
            r[c] = channels[c][tick];
        }
        return r;
    }
}
