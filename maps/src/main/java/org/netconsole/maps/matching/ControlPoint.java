package org.netconsole.maps.matching;

import org.netconsole.maps.LocalPoint;

/**
 * The operator's statement "the subject certainly was at {@code position} at {@code timeS}" (a door,
 * a corner, the start): time in seconds on the trajectory's clock, position in local metres.
 */
public record ControlPoint(String label, double timeS, LocalPoint position) {

    public ControlPoint {
        if (!Double.isFinite(timeS)) {
            throw new IllegalArgumentException("control point time must be finite");
        }
        if (position == null) {
            throw new IllegalArgumentException("control point needs a position");
        }
        label = label == null ? "" : label;
    }

    public static ControlPoint at(double timeS, double east, double north) {
        return new ControlPoint("", timeS, new LocalPoint(east, north));
    }
}
