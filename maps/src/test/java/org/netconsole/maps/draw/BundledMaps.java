package org.netconsole.maps.draw;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.maps.Landmark;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.MapDefinition;
import org.netconsole.sim.site.Building;
import org.netconsole.sim.site.Rect;
import org.netconsole.sim.site.Site;
import org.netconsole.sim.site.Sites;
import org.netconsole.sim.site.StadiumTrack;
import org.netconsole.sim.site.Vec2;

/**
 * The generator of the bundled maps: draws each of the simulator's sites ({@link Sites}) from its
 * own geometry records, so a map and the simulated data line up by construction. Map ids are the
 * site names. Run through {@code BundledMapsTest} (see docs/MAPS.md).
 */
final class BundledMaps {

    /** A generated map: its sidecar content and its image. */
    record Generated(MapDefinition definition, BufferedImage image) {}

    static final double TRACK_MPP = 0.1;
    static final double BUILDING_MPP = 0.05;
    static final double AREA_MPP = 0.1;
    /** Wall thicknesses of the drawn building: partitions and the exterior wall. */
    static final double PARTITION_M = 0.15;

    static final double EXTERIOR_M = 0.30;

    private BundledMaps() {}

    static List<Generated> all() {
        return List.of(stadium(), building(), testArea());
    }

    static LocalPoint p(Vec2 v) {
        return new LocalPoint(v.east(), v.north());
    }

    static Generated stadium() {
        Site site = Sites.stadium();
        StadiumTrack track = site.track().orElseThrow();
        Vec2 west = track.westBendCentre(), east = track.eastBendCentre();
        LocalPoint centre = new LocalPoint((west.east() + east.east()) / 2, (west.north() + east.north()) / 2);
        double axis = east.minus(west).headingDeg();
        // the simulator's laps start at the start of the home straight: marks count from there
        TrackLayout t = new TrackLayout(
                centre,
                axis,
                track.straightM(),
                track.radiusM(),
                TrackLayout.LANES,
                TrackLayout.LANE_WIDTH_M,
                TrackLayout.KERB_TO_MEASURING_LINE_M,
                track.straightM());
        LocalPoint[] ext = TrackRenderer.extent(t, 6, TRACK_MPP);
        LocalPoint min = new LocalPoint(
                Math.min(ext[0].east(), site.bounds().minEast()),
                Math.min(ext[0].north(), site.bounds().minNorth()));
        LocalPoint max = new LocalPoint(
                Math.max(ext[1].east(), site.bounds().maxEast()),
                Math.max(ext[1].north(), site.bounds().maxNorth()));
        String title = "Stadium: 400 m standard track";
        try (PlanCanvas c = TrackRenderer.render(t, TRACK_MPP, min, max)) {
            List<Landmark> lm = new ArrayList<>();
            lm.add(new Landmark("start (lane 1)", t.lane1Point(0)));
            for (int d = 50; d < t.lane1LengthM() - 1; d += 50) {
                lm.add(new Landmark("lane 1, " + d + " m", t.lane1Point(d)));
            }
            lm.add(new Landmark("finish line (lane 1)", t.lane1Point(t.straightM())));
            return generated(
                    site.name(),
                    title,
                    String.format(
                            Locale.ROOT,
                            "Lane 1 measuring line %.2f m straights, %.2f m radius (lap %.2f m); from the simulator's site '%s'",
                            t.straightM(),
                            t.lane1RadiusM(),
                            t.lane1LengthM(),
                            site.name()),
                    c,
                    lm);
        }
    }

    static Generated building() {
        Site site = Sites.building();
        Building b = site.building().orElseThrow();
        List<FloorPlan.Space> spaces = new ArrayList<>();
        List<FloorPlan.Wall> walls = new ArrayList<>();
        for (int i = 0; i < b.corridors().size(); i++) {
            Rect r = b.corridors().get(i);
            spaces.add(new FloorPlan.Space(i == 0 ? "Main corridor" : "Corridor", true, corners(r)));
            edges(r, PARTITION_M, walls);
        }
        for (Building.Room room : b.rooms()) {
            spaces.add(new FloorPlan.Space(room.name(), false, corners(room.area())));
            edges(room.area(), PARTITION_M, walls);
        }
        edges(b.outline(), EXTERIOR_M, walls);
        List<FloorPlan.Door> doors = new ArrayList<>();
        List<Landmark> lm = new ArrayList<>();
        for (Building.Door d : b.doors()) {
            double wallBearing = d.throughHeadingDeg() + 90;
            if (!onAnEdge(d.centre(), b)) {
                // a door standing across a corridor (a fire door): its wall spans the corridor
                Rect r = b.corridors().stream()
                        .filter(x -> x.contains(d.centre()))
                        .findFirst()
                        .orElseThrow(() ->
                                new IllegalStateException("door " + d.name() + " is on no wall and in no corridor"));
                Vec2 u = Vec2.ofHeading(wallBearing);
                double reach = Math.hypot(r.maxEast() - r.minEast(), r.maxNorth() - r.minNorth());
                walls.add(new FloorPlan.Wall(
                        clip(p(d.centre().plus(u.times(-reach))), r),
                        clip(p(d.centre().plus(u.times(reach))), r),
                        PARTITION_M));
            }
            doors.add(new FloorPlan.Door(d.name(), p(d.centre()), d.widthM(), wallBearing, true));
            lm.add(new Landmark("door " + d.name(), p(d.centre())));
        }
        FloorPlan plan =
                new FloorPlan("Building: " + b.name() + ", ground floor", corners(b.outline()), spaces, walls, doors);
        String[] notes = {
            "Walls near-black (walkable mask: darker than 35 % is wall); doors drawn open with their swing",
            String.format(
                    Locale.ROOT,
                    "Partitions %.2f m, exterior %.2f m; grey = not surveyed; %.2f m per pixel",
                    PARTITION_M,
                    EXTERIOR_M,
                    BUILDING_MPP)
        };
        try (PlanCanvas c = FloorPlanRenderer.render(plan, BUILDING_MPP, 3, notes)) {
            return generated(
                    site.name(),
                    plan.title(),
                    "Corridors, room and doors of the simulator's site '" + site.name() + "'",
                    c,
                    lm);
        }
    }

    static Generated testArea() {
        Site site = Sites.testArea();
        Rect bounds = site.bounds();
        List<AreaPlan.Walkway> walkways = new ArrayList<>();
        for (Rect r : site.openAreas()) {
            boolean eastWest = r.maxEast() - r.minEast() >= r.maxNorth() - r.minNorth();
            Vec2 c = r.centre();
            walkways.add(
                    eastWest
                            ? new AreaPlan.Walkway(
                                    "walkway",
                                    List.of(
                                            new LocalPoint(r.minEast(), c.north()),
                                            new LocalPoint(r.maxEast(), c.north())),
                                    r.maxNorth() - r.minNorth())
                            : new AreaPlan.Walkway(
                                    "walkway",
                                    List.of(
                                            new LocalPoint(c.east(), r.minNorth()),
                                            new LocalPoint(c.east(), r.maxNorth())),
                                    r.maxEast() - r.minEast()));
        }
        // the measured course: from the walks' start east along the first walkway, in whole 10 m
        Rect w = site.openAreas().get(0);
        LocalPoint start = p(Sites.TEST_AREA_START);
        double courseM = Math.floor((w.maxEast() - start.east()) / 10) * 10;
        AreaPlan.Course course = new AreaPlan.Course(
                "measured course", start, new LocalPoint(start.east() + courseM, start.north()), 10);
        AreaPlan plan = new AreaPlan(
                "Outdoor test area: walkway and measured course",
                new LocalPoint(bounds.minEast(), bounds.minNorth()),
                new LocalPoint(bounds.maxEast(), bounds.maxNorth()),
                List.of(new AreaPlan.Polygon("lawn", corners(bounds))),
                List.of(),
                List.of(),
                walkways,
                List.of(course),
                List.of(),
                List.of(new AreaPlan.Marker("start", start)));
        String[] notes = {
            String.format(
                    Locale.ROOT,
                    "Course: %.0f m east from the start, marked every 10 m; walkway %.0f m wide",
                    courseM,
                    w.maxNorth() - w.minNorth()),
            String.format(
                    Locale.ROOT, "Local frame: metres east/north of the deployment origin; %.2f m per pixel", AREA_MPP)
        };
        List<Landmark> lm = new ArrayList<>();
        for (double d = 0; d <= courseM + 1e-9; d += 10) {
            lm.add(new Landmark(
                    String.format(Locale.ROOT, "course %.0f m", d), new LocalPoint(start.east() + d, start.north())));
        }
        try (PlanCanvas c = AreaRenderer.render(plan, AREA_MPP, notes)) {
            return generated(
                    site.name(),
                    plan.title(),
                    "Walkway and measured course of the simulator's site '" + site.name() + "'",
                    c,
                    lm);
        }
    }

    private static Generated generated(String id, String name, String description, PlanCanvas c, List<Landmark> lm) {
        BufferedImage img = c.image();
        MapDefinition d = new MapDefinition(
                id,
                name,
                description,
                id + ".png",
                img.getWidth(),
                img.getHeight(),
                c.transform(),
                null,
                List.of(),
                lm);
        return new Generated(d, img);
    }

    static List<LocalPoint> corners(Rect r) {
        return List.of(
                new LocalPoint(r.minEast(), r.minNorth()),
                new LocalPoint(r.maxEast(), r.minNorth()),
                new LocalPoint(r.maxEast(), r.maxNorth()),
                new LocalPoint(r.minEast(), r.maxNorth()));
    }

    static void edges(Rect r, double thickness, List<FloorPlan.Wall> out) {
        List<LocalPoint> c = corners(r);
        for (int i = 0; i < 4; i++) {
            out.add(new FloorPlan.Wall(c.get(i), c.get((i + 1) % 4), thickness));
        }
    }

    static boolean onAnEdge(Vec2 p, Building b) {
        List<Rect> all = new ArrayList<>(b.corridors());
        b.rooms().forEach(r -> all.add(r.area()));
        all.add(b.outline());
        for (Rect r : all) {
            boolean onV = (Math.abs(p.east() - r.minEast()) < 1e-6 || Math.abs(p.east() - r.maxEast()) < 1e-6)
                    && p.north() >= r.minNorth()
                    && p.north() <= r.maxNorth();
            boolean onH = (Math.abs(p.north() - r.minNorth()) < 1e-6 || Math.abs(p.north() - r.maxNorth()) < 1e-6)
                    && p.east() >= r.minEast()
                    && p.east() <= r.maxEast();
            if (onV || onH) {
                return true;
            }
        }
        return false;
    }

    static LocalPoint clip(LocalPoint p, Rect r) {
        return new LocalPoint(
                Math.max(r.minEast(), Math.min(r.maxEast(), p.east())),
                Math.max(r.minNorth(), Math.min(r.maxNorth(), p.north())));
    }
}
