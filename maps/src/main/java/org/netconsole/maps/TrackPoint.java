package org.netconsole.maps;

/**
 * One reconstructed position: time since the session start (s), local metres east/north of the
 * deployment origin, and whether the step was inferred by gap compensation rather than received.
 */
public record TrackPoint(double timeS, double east, double north, boolean interpolated) {

    public TrackPoint {
        if (!Double.isFinite(timeS) || !Double.isFinite(east) || !Double.isFinite(north)) {
            throw new IllegalArgumentException("track point must be finite, got t=" + timeS
                    + " e=" + east + " n=" + north);
        }
    }

    public LocalPoint position() {
        return new LocalPoint(east, north);
    }
}
