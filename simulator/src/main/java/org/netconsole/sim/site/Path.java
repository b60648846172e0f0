package org.netconsole.sim.site;

import java.util.ArrayList;
import java.util.List;

/**
 * A walking path on the ground: straight lines and circular arcs joined with continuous heading,
 * parametrised by arc length s (metres). Headings are degrees clockwise from true north.
 */
public final class Path {

    /** One piece of a path; {@code turnDeg} &gt; 0 turns right (clockwise), 0 is a straight line. */
    public record Segment(Vec2 start, double headingDeg, double length, double radius, double turnDeg) {
        public boolean isArc() {
            return turnDeg != 0;
        }

        public double endHeadingDeg() {
            return headingDeg + turnDeg;
        }

        /** Signed curvature in 1/m, positive when turning right. */
        public double curvature() {
            return isArc() ? Math.signum(turnDeg) / radius : 0;
        }

        Vec2 pointAt(double u) {
            if (!isArc()) {
                return start.plus(Vec2.ofHeading(headingDeg).times(u));
            }
            double sigma = Math.signum(turnDeg);
            Vec2 centre = start.plus(right(headingDeg).times(sigma * radius));
            double h = headingDeg + sigma * Math.toDegrees(u / radius);
            return centre.minus(right(h).times(sigma * radius));
        }

        double headingAt(double u) {
            return isArc() ? headingDeg + Math.signum(turnDeg) * Math.toDegrees(u / radius) : headingDeg;
        }

        private static Vec2 right(double headingDeg) {
            double h = Math.toRadians(headingDeg);
            return new Vec2(StrictMath.cos(h), -StrictMath.sin(h));
        }
    }

    private final List<Segment> segments;
    private final double[] startS;
    private final double length;

    private Path(List<Segment> segments) {
        if (segments.isEmpty()) {
            throw new IllegalArgumentException("a path needs at least one segment");
        }
        this.segments = List.copyOf(segments);
        startS = new double[segments.size()];
        double s = 0;
        for (int i = 0; i < segments.size(); i++) {
            startS[i] = s;
            s += segments.get(i).length();
        }
        length = s;
    }

    public List<Segment> segments() {
        return segments;
    }

    public double length() {
        return length;
    }

    public Vec2 start() {
        return segments.get(0).start();
    }

    public Vec2 end() {
        return pointAt(length);
    }

    public double startHeadingDeg() {
        return segments.get(0).headingDeg();
    }

    public double endHeadingDeg() {
        return headingAt(length);
    }

    private int index(double s) {
        int lo = 0;
        int hi = startS.length - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (startS[mid] <= s) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return lo;
    }

    /** The point at arc length s (clamped to the path). */
    public Vec2 pointAt(double s) {
        double c = Math.max(0, Math.min(length, s));
        int i = index(c);
        return segments.get(i).pointAt(c - startS[i]);
    }

    /** Direction of travel at s, degrees clockwise from north (not wrapped, continuous along the path). */
    public double headingAt(double s) {
        double c = Math.max(0, Math.min(length, s));
        int i = index(c);
        return segments.get(i).headingAt(c - startS[i]);
    }

    /** Signed curvature at s (1/m, positive turning right). */
    public double curvatureAt(double s) {
        double c = Math.max(0, Math.min(length, s));
        return segments.get(index(c)).curvature();
    }

    /** This path followed by {@code next}, which must start where this one ends (within 1 cm). */
    public Path then(Path next) {
        if (end().distance(next.start()) > 0.01) {
            throw new IllegalArgumentException("paths do not join: " + end() + " vs " + next.start());
        }
        List<Segment> all = new ArrayList<>(segments);
        all.addAll(next.segments);
        return new Path(all);
    }

    public static Builder from(Vec2 start, double headingDeg) {
        return new Builder(start, headingDeg);
    }

    /**
     * A polyline through {@code points} with every corner rounded by an arc of {@code filletRadius}
     * (reduced where the legs are short), because walkers turn along a curve, not on a point.
     */
    public static Path polyline(List<Vec2> points, double filletRadius) {
        if (points.size() < 2) {
            throw new IllegalArgumentException("a polyline needs at least two points");
        }
        int n = points.size();
        double[] legHeading = new double[n - 1];
        double[] legLength = new double[n - 1];
        for (int i = 0; i < n - 1; i++) {
            Vec2 d = points.get(i + 1).minus(points.get(i));
            legLength[i] = StrictMath.hypot(d.east(), d.north());
            if (legLength[i] < 1e-6) {
                throw new IllegalArgumentException("polyline has two equal consecutive points " + points.get(i));
            }
            legHeading[i] = d.headingDeg();
        }
        double[] turn = new double[n];
        double[] cut = new double[n];
        double[] radius = new double[n];
        for (int i = 1; i < n - 1; i++) {
            double t = legHeading[i] - legHeading[i - 1];
            t = ((t + 540) % 360) - 180;
            if (Math.abs(Math.abs(t) - 180) < 1e-9) {
                throw new IllegalArgumentException("polyline reverses at " + points.get(i) + "; use an explicit turn");
            }
            turn[i] = t;
            double tan = StrictMath.tan(Math.toRadians(Math.abs(t) / 2));
            double r = filletRadius;
            double maxCut = Math.min(legLength[i - 1], legLength[i]) / 2;
            if (r * tan > maxCut) {
                r = maxCut / tan;
            }
            radius[i] = r;
            cut[i] = r * tan;
        }
        Builder b = new Builder(points.get(0), legHeading[0]);
        for (int i = 0; i < n - 1; i++) {
            double straight = legLength[i] - cut[i] - cut[i + 1];
            b.straight(straight);
            if (i + 1 < n - 1 && turn[i + 1] != 0) {
                b.arc(radius[i + 1], turn[i + 1]);
            }
        }
        return b.build();
    }

    /** Builds a path piece by piece from a start point and heading. */
    public static final class Builder {
        private final List<Segment> segments = new ArrayList<>();
        private Vec2 at;
        private double heading;

        private Builder(Vec2 start, double headingDeg) {
            at = start;
            heading = headingDeg;
        }

        public Builder straight(double metres) {
            if (metres < 0) {
                throw new IllegalArgumentException("negative straight " + metres);
            }
            if (metres > 0) {
                add(new Segment(at, heading, metres, 0, 0));
            }
            return this;
        }

        /** An arc of {@code radius} turning {@code turnDeg} (positive = right, clockwise). */
        public Builder arc(double radius, double turnDeg) {
            if (radius <= 0) {
                throw new IllegalArgumentException("arc radius must be positive");
            }
            if (turnDeg != 0) {
                add(new Segment(at, heading, radius * Math.toRadians(Math.abs(turnDeg)), radius, turnDeg));
            }
            return this;
        }

        private void add(Segment s) {
            segments.add(s);
            at = s.pointAt(s.length());
            heading = s.endHeadingDeg();
        }

        public Path build() {
            return new Path(segments);
        }
    }
}
