package org.netconsole.sim;

import java.util.ArrayList;
import java.util.List;
import org.netconsole.sim.site.Path;
import org.netconsole.sim.site.Site;
import org.netconsole.sim.site.Sites;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.WalkPlan;

/** Turns a {@link ScenarioSpec} into a site and a walk plan. */
public final class Scenarios {
    /** Calibration circle: "the subject walks a small circle" (paper section III-B.3). */
    public static final double CALIBRATION_RADIUS_M = 2.0;
    /**
     * Turns of the calibration circle: one turn of a small circle is only ~18 steps (~36 extremum
     * lines, some 20 deg apart); two turns give every heading several samples.
     */
    public static final int CALIBRATION_TURNS = 2;
    /**
     * People walk a tight circle slower than they walk straight: ~0.95 m/s, i.e. ~0.45 m/s^2 of
     * centripetal acceleration on a 2 m radius.
     */
    public static final double CALIBRATION_PACE = 0.7;
    /** Standing after the calibration circle before setting off. */
    public static final double CALIBRATION_PAUSE_S = 3.0;
    /** U-turn radius of the lower-back walk: turning on the spot, the trunk follows a tight curve. */
    public static final double U_TURN_RADIUS_M = 0.5;
    /** Walkers slow down through a U-turn (shorter, slower steps): about 60 % of their speed. */
    public static final double U_TURN_PACE = 0.6;
    /** Corner radius of indoor walks. */
    public static final double INDOOR_CORNER_M = 0.6;

    /** The site, the plan, and where the walk starts. */
    public record Layout(Site site, WalkPlan plan, Vec2 start, double startHeadingDeg, double calibrationLengthM) {
    }

    private Scenarios() {
    }

    public static Layout layout(ScenarioSpec spec) {
        Site site;
        Path main;
        List<WalkPlan.Stop> stops = new ArrayList<>();
        List<WalkPlan.PaceChange> paces = new ArrayList<>();
        switch (spec.scenario()) {
            case STRAIGHT -> {
                site = Sites.testArea(Sites.TEST_AREA_START.east() + spec.lengthM() + 10);
                main = Path.from(Sites.TEST_AREA_START, 90).straight(spec.lengthM()).build();
            }
            case TRACK -> {
                site = Sites.stadium();
                main = site.track().orElseThrow().laps(spec.laps());
            }
            case LOWER_BACK -> {
                site = Sites.testArea(Sites.TEST_AREA_START.east() + spec.lengthM() + 10);
                double l = spec.lengthM();
                main = Path.from(Sites.TEST_AREA_START, 90).straight(l).arc(U_TURN_RADIUS_M, -180).straight(l)
                        .build();
                double turnLen = Math.PI * U_TURN_RADIUS_M;
                paces.add(new WalkPlan.PaceChange(l - 1.0, U_TURN_PACE));
                paces.add(new WalkPlan.PaceChange(l + turnLen + 0.5, 1.0));
            }
            case POLYLINE -> {
                site = Sites.testArea(spec.points().stream().mapToDouble(Vec2::east).max().orElse(0) + 10);
                main = Path.polyline(spec.points(), 1.0);
            }
            case BUILDING -> {
                site = Sites.building();
                List<Vec2> pts = List.of(new Vec2(3, 19.5), new Vec2(24, 19.5), new Vec2(24, 21), new Vec2(24, 26),
                        new Vec2(21.5, 26), new Vec2(21.5, 23.5), new Vec2(24, 23.5), new Vec2(24, 21),
                        new Vec2(24, 19.5), new Vec2(30, 19.5), new Vec2(45, 19.5), new Vec2(60, 19.5),
                        new Vec2(60, 18), new Vec2(60, 4));
                main = Path.polyline(pts, INDOOR_CORNER_M);
                var b = site.building().orElseThrow();
                double sRoomIn = nearestS(main, b.door("room-120").centre(), 0);
                stops.add(new WalkPlan.Stop(sRoomIn, 2.0, "door room-120 (in)"));
                double sRoomOut = nearestS(main, b.door("room-120").centre(), sRoomIn + 3);
                stops.add(new WalkPlan.Stop(sRoomOut, 1.5, "door room-120 (out)"));
                double s1 = nearestS(main, b.door("fire-door-1").centre(), sRoomOut + 1);
                stops.add(new WalkPlan.Stop(s1, 3.0, "fire-door-1"));
                double s2 = nearestS(main, b.door("fire-door-2").centre(), s1 + 1);
                stops.add(new WalkPlan.Stop(s2, 3.0, "fire-door-2"));
                double s3 = nearestS(main, b.door("side-corridor").centre(), s2 + 1);
                stops.add(new WalkPlan.Stop(s3, 3.0, "side-corridor"));
            }
            default -> throw new IllegalStateException();
        }
        for (WalkPlan.PaceChange c : spec.paceChanges()) {
            paces.add(c);
        }
        Vec2 start = main.start();
        double heading = main.startHeadingDeg();
        double calLen = 0;
        Path path = main;
        if (spec.calibrationWalk()) {
            Path circle = Path.from(start, heading).arc(CALIBRATION_RADIUS_M, 360.0 * CALIBRATION_TURNS).build();
            calLen = circle.length();
            path = circle.then(main);
        }
        double offset = calLen;
        List<WalkPlan.Stop> shifted = new ArrayList<>();
        if (spec.calibrationWalk()) {
            shifted.add(new WalkPlan.Stop(calLen, CALIBRATION_PAUSE_S, "calibration walk done"));
        }
        for (WalkPlan.Stop s : stops) {
            shifted.add(new WalkPlan.Stop(s.atS() + offset, s.durationS(), s.reason()));
        }
        List<WalkPlan.PaceChange> allPaces = new ArrayList<>();
        allPaces.add(new WalkPlan.PaceChange(0, spec.calibrationWalk()
                ? Math.max(0.4, CALIBRATION_PACE * spec.pace()) : spec.pace()));
        if (spec.calibrationWalk()) {
            allPaces.add(new WalkPlan.PaceChange(calLen, spec.pace()));
        }
        for (WalkPlan.PaceChange c : paces) {
            double p = Math.max(0.4, Math.min(2.0, c.pace() * spec.pace()));
            allPaces.add(new WalkPlan.PaceChange(c.fromS() + offset, p));
        }
        WalkPlan plan = new WalkPlan(path, shifted, allPaces, spec.initialStandS(), spec.finalStandS(), calLen);
        return new Layout(site, plan, start, heading, calLen);
    }

    /** Arc length of the path point nearest to p at or after fromS (5 cm resolution). */
    static double nearestS(Path path, Vec2 p, double fromS) {
        double best = fromS;
        double bestD = Double.MAX_VALUE;
        for (double s = fromS; s <= path.length(); s += 0.05) {
            double d = path.pointAt(s).distance(p);
            if (d < bestD - 1e-9) {
                bestD = d;
                best = s;
            } else if (bestD < 0.3 && d > bestD + 1) {
                break; // passed the nearest point
            }
        }
        return best;
    }
}
