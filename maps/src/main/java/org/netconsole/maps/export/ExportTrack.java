package org.netconsole.maps.export;

import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.TrackPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * What an export writes: a named walk, the wall-clock instant of its t = 0 (GPX and KML need
 * absolute UTC times; use the session's start, or the capture file's time when unknown), and the
 * geodetic anchor of the local frame (null when the map has none: then only local-metre GeoJSON
 * and CSV can be written).
 *
 * <p>Its positions are numbered as the trajectory files document them (docs/MAPS.md, "Trajectory files"):
 * point 0 is the start (t = 0, where the subject stood until the first step), point i is where step i ended.
 * The walk stays dr-core's arrays: a 24-hour session has 350,000 steps, not worth an object each.
 */
public record ExportTrack(String name, Instant start, Trajectory walk, LocalTangentPlane anchor) {

    public ExportTrack {
        name = name == null || name.isBlank() ? "NetConsole trajectory" : name;
        if (start == null) {
            throw new IllegalArgumentException("export needs the start instant of the trajectory");
        }
        int n = walk.count();
        for (int i = 1; i < n; i += CHUNK) {
            int bad = outOfOrder(walk.timeS(), i, Math.min(n, i + CHUNK));
            if (bad >= 0) {
                throw new IllegalArgumentException("track points must be in time order (point " + (bad + 1) + ")");
            }
        }
    }

    /** The first of steps from..to-1 earlier than the step before it; -1 if none. */
    private static int outOfOrder(double[] timeS, int from, int to) {
        for (int i = from; i < to; i++) {
            if (timeS[i] < timeS[i - 1]) {
                return i;
            }
        }
        return -1;
    }

    /**
     * A track of given positions (a GPS log, the simulator's truth): the first is the start, each next one
     * a step whose heading and length are those of the segment that reaches it.
     */
    public ExportTrack(String name, Instant start, List<TrackPoint> points, LocalTangentPlane anchor) {
        this(name, start, walkOf(points), anchor);
    }

    /** A dr-core trajectory: its start point first (at t = 0), then every step. */
    public static ExportTrack of(String name, Instant start, Trajectory t, LocalTangentPlane anchor) {
        return new ExportTrack(name, start, t, anchor);
    }

    /** The same track on its own copy of the walk's arrays: the caller's buffer may be reused while it is written. */
    public ExportTrack detached() {
        Trajectory w = walk;
        int n = w.count();
        return new ExportTrack(
                name,
                start,
                new Trajectory(
                        n,
                        Arrays.copyOf(w.timeS(), n),
                        Arrays.copyOf(w.east(), n),
                        Arrays.copyOf(w.north(), n),
                        Arrays.copyOf(w.headingDeg(), n),
                        Arrays.copyOf(w.lengthM(), n),
                        Arrays.copyOf(w.interpolated(), n),
                        w.startEast(),
                        w.startNorth(),
                        w.distanceM(),
                        Arrays.copyOf(w.disturbed(), n),
                        Arrays.copyOf(w.bridged(), n)),
                anchor);
    }

    public boolean geodetic() {
        return anchor != null;
    }

    /** Points: the start and one per step. */
    public int size() {
        return walk.count() + 1;
    }

    /** Seconds since t = 0; a step timed before the session started (a clock edge) is written at 0. */
    public double timeS(int point) {
        return point == 0 ? 0 : Math.max(0, walk.timeS()[point - 1]);
    }

    public double east(int point) {
        return point == 0 ? walk.startEast() : walk.east()[point - 1];
    }

    public double north(int point) {
        return point == 0 ? walk.startNorth() : walk.north()[point - 1];
    }

    /** The step's direction, degrees clockwise from true north; NaN for the start (no step). */
    public double headingDeg(int point) {
        return point == 0 ? Double.NaN : walk.headingDeg()[point - 1];
    }

    /** The step's length, metres; 0 for the start. */
    public double lengthM(int point) {
        return point == 0 ? 0 : walk.lengthM()[point - 1];
    }

    public boolean interpolated(int point) {
        return point > 0 && walk.interpolated()[point - 1];
    }

    public boolean disturbed(int point) {
        return point > 0 && walk.disturbed()[point - 1];
    }

    public boolean bridged(int point) {
        return point > 0 && walk.bridged()[point - 1];
    }

    /** Whether any step's magnetic field was disturbed. */
    public boolean anyDisturbed() {
        return walk.disturbedCount() > 0;
    }

    /** The points as objects, for the small formats (GPX, KML) and tests. */
    public List<TrackPoint> points() {
        List<TrackPoint> out = new ArrayList<>(size());
        for (int i = 0; i < size(); i++) {
            out.add(new TrackPoint(timeS(i), east(i), north(i), interpolated(i), disturbed(i), bridged(i)));
        }
        return out;
    }

    public Instant timeOf(TrackPoint p) {
        return timeAt(p.timeS());
    }

    /** The wall-clock instant {@code timeS} seconds after t = 0. */
    public Instant timeAt(double timeS) {
        return start.plusNanos(Math.round(timeS * 1e9));
    }

    /** Path length in metres along the points. */
    public double distanceM() {
        double d = 0;
        int n = size();
        for (int from = 1; from < n; from += CHUNK) {
            d = distanceM(d, from, Math.min(n, from + CHUNK));
        }
        return d;
    }

    /**
     * {@code d} plus the lengths of the legs ending at points {@code from} to {@code to} (exclusive), in order. A
     * method over {@value #CHUNK} legs a call: compiled by invocation after a hundred calls, where the one loop over a
     * day's 135,000 legs ran interpreted until its OSR compile at the end of {@code process}.
     */
    private double distanceM(double d, int from, int to) {
        for (int i = from; i < to; i++) {
            d += Math.hypot(east(i) - east(i - 1), north(i) - north(i - 1));
        }
        return d;
    }

    private static final int CHUNK = 64;

    LocalTangentPlane requireAnchor(String format) {
        if (anchor == null) {
            throw new IllegalStateException(format + " needs latitude/longitude but the map has no geodetic anchor:"
                    + " set the anchor (lat/lon of the local origin) or export GeoJSON in local metres or CSV");
        }
        return anchor;
    }

    private static Trajectory walkOf(List<TrackPoint> points) {
        if (points.isEmpty()) {
            throw new IllegalArgumentException("a track needs at least its start point");
        }
        int n = points.size() - 1;
        double[] t = new double[n], e = new double[n], no = new double[n], h = new double[n], len = new double[n];
        boolean[] in = new boolean[n], dist = new boolean[n], br = new boolean[n];
        double total = 0;
        for (int i = 0; i < n; i++) {
            TrackPoint prev = points.get(i), p = points.get(i + 1);
            if (p.timeS() < prev.timeS()) {
                throw new IllegalArgumentException("track points must be in time order (point " + (i + 1) + ")");
            }
            t[i] = p.timeS();
            e[i] = p.east();
            no[i] = p.north();
            double de = p.east() - prev.east(), dn = p.north() - prev.north();
            h[i] = (Math.toDegrees(Math.atan2(de, dn)) + 360) % 360;
            len[i] = Math.hypot(de, dn);
            total += len[i];
            in[i] = p.interpolated();
            dist[i] = p.disturbed();
            br[i] = p.bridged();
        }
        TrackPoint s = points.get(0);
        return new Trajectory(n, t, e, no, h, len, in, s.east(), s.north(), total, dist, br);
    }
}
