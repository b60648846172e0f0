package org.netconsole.maps.draw;

import java.util.List;
import org.netconsole.maps.LocalPoint;

/**
 * An outdoor test area for drawing: lawns, buildings and water as polygons, walkways as polylines
 * with a width, a measured course (a straight of known length with distance marks), trees and
 * labelled points. All positions in local metres.
 */
public record AreaPlan(
        String title,
        LocalPoint min,
        LocalPoint max,
        List<Polygon> lawns,
        List<Polygon> buildings,
        List<Polygon> water,
        List<Walkway> walkways,
        List<Course> courses,
        List<LocalPoint> trees,
        List<Marker> markers) {

    public AreaPlan {
        lawns = List.copyOf(lawns);
        buildings = List.copyOf(buildings);
        water = List.copyOf(water);
        walkways = List.copyOf(walkways);
        courses = List.copyOf(courses);
        trees = List.copyOf(trees);
        markers = List.copyOf(markers);
    }

    public record Polygon(String label, List<LocalPoint> outline) {
        public Polygon {
            outline = List.copyOf(outline);
        }
    }

    public record Walkway(String label, List<LocalPoint> line, double widthM) {
        public Walkway {
            line = List.copyOf(line);
        }
    }

    /** A measured straight from {@code from} to {@code to}, marked every {@code markEveryM}. */
    public record Course(String label, LocalPoint from, LocalPoint to, double markEveryM) {
        public double lengthM() {
            return from.distanceTo(to);
        }
    }

    public record Marker(String label, LocalPoint at) {}
}
