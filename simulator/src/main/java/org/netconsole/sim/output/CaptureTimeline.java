package org.netconsole.sim.output;

import java.util.Arrays;

/**
 * When the bytes of a simulated capture came off the UART: frame {@code i} (with any noise
 * before it) starts at byte {@code offsets[i]} and was sent at session time {@code timesS[i]}
 * (seconds, may be negative: telemetry runs before the session starts). A capture file has no
 * timestamps; this lets a demo replay it at the pace of the field test.
 */
public record CaptureTimeline(double[] timesS, int[] offsets, int totalBytes) {
    public CaptureTimeline {
        if (timesS.length != offsets.length) {
            throw new IllegalArgumentException("times and offsets differ in length");
        }
        timesS = timesS.clone();
        offsets = offsets.clone();
    }

    @Override
    public double[] timesS() {
        return timesS.clone();
    }

    @Override
    public int[] offsets() {
        return offsets.clone();
    }

    /** How many bytes of the capture had been sent by session time t. */
    public int bytesBy(double t) {
        int i = Arrays.binarySearch(timesS, t);
        if (i < 0) {
            i = -i - 2;
        } else {
            while (i + 1 < timesS.length && timesS[i + 1] == t) {
                i++;
            }
        }
        if (i < 0) {
            return offsets.length == 0 ? 0 : offsets[0];
        }
        return i + 1 < offsets.length ? offsets[i + 1] : totalBytes;
    }
}
