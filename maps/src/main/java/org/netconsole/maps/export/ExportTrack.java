package org.netconsole.maps.export;

import java.time.Instant;
import java.util.List;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.matching.Trajectories;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * What an export writes: a named trajectory, the wall-clock instant of its t = 0 (GPX and KML need
 * absolute UTC times; use the session's start, or the capture file's time when unknown), and the
 * geodetic anchor of the local frame (null when the map has none: then only local-metre GeoJSON
 * and CSV can be written).
 */
public record ExportTrack(String name, Instant start, List<TrackPoint> points, LocalTangentPlane anchor) {

    public ExportTrack {
        name = name == null || name.isBlank() ? "NetConsole trajectory" : name;
        if (start == null) {
            throw new IllegalArgumentException("export needs the start instant of the trajectory");
        }
        points = List.copyOf(points);
        for (int i = 1; i < points.size(); i++) {
            if (points.get(i).timeS() < points.get(i - 1).timeS()) {
                throw new IllegalArgumentException("track points must be in time order (point " + i + ")");
            }
        }
    }

    /** A dr-core trajectory, its start point first (at t = 0), then every step. */
    public static ExportTrack of(String name, Instant start, Trajectory t, LocalTangentPlane anchor) {
        return new ExportTrack(name, start, Trajectories.withStart(t), anchor);
    }

    public boolean geodetic() {
        return anchor != null;
    }

    public Instant timeOf(TrackPoint p) {
        return start.plusNanos(Math.round(p.timeS() * 1e9));
    }

    /** Path length in metres along the points. */
    public double distanceM() {
        double d = 0;
        for (int i = 1; i < points.size(); i++) {
            d += points.get(i).position().distanceTo(points.get(i - 1).position());
        }
        return d;
    }

    LocalTangentPlane requireAnchor(String format) {
        if (anchor == null) {
            throw new IllegalStateException(format + " needs latitude/longitude but the map has no geodetic anchor:"
                    + " set the anchor (lat/lon of the local origin) or export GeoJSON in local metres or CSV");
        }
        return anchor;
    }
}
