package org.netconsole.maps;

/**
 * One reconstructed position: time since the session start (s), local metres east/north of the
 * deployment origin, whether the step was inferred by gap compensation rather than received, whether
 * its magnetic field was disturbed (its compass heading not to be trusted) and whether that heading was
 * bridged from the undisturbed steps around it (dr-core's {@code DisturbanceCheck}).
 */
public record TrackPoint(
        double timeS, double east, double north, boolean interpolated, boolean disturbed, boolean bridged) {

    public TrackPoint {
        if (!Double.isFinite(timeS) || !Double.isFinite(east) || !Double.isFinite(north)) {
            throw new IllegalArgumentException(
                    "track point must be finite, got t=" + timeS + " e=" + east + " n=" + north);
        }
    }

    /** A position with an undisturbed field (a GPS log, the simulator's truth, an old export). */
    public TrackPoint(double timeS, double east, double north, boolean interpolated) {
        this(timeS, east, north, interpolated, false, false);
    }

    public LocalPoint position() {
        return new LocalPoint(east, north);
    }
}
