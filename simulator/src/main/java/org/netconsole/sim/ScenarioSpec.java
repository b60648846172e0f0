package org.netconsole.sim;

import java.util.List;
import org.netconsole.sim.sensor.BodyIron;
import org.netconsole.sim.sensor.EarthField;
import org.netconsole.sim.sensor.Mounting;
import org.netconsole.sim.site.Vec2;
import org.netconsole.sim.walker.Placement;
import org.netconsole.sim.walker.Subject;
import org.netconsole.sim.walker.WalkPlan;

/**
 * What to simulate: the scenario and everything about the subject, the NavMote and the magnetic
 * environment. Build one with a factory ({@link #straight}, {@link #track}, {@link #building},
 * {@link #lowerBack}, {@link #polyline}) and adjust it with the {@code with...} methods.
 *
 * @param scenario        which walk
 * @param lengthM         straight and lower-back walks: the length of a leg
 * @param laps            track: number of 400 m laps
 * @param points          polyline: the waypoints (metres east/north in the test area)
 * @param subject         the walker (K, cadence, step length, placement)
 * @param pace            speed factor of the whole walk (1 normal; paper Table III: slow, normal, fast)
 * @param paceChanges     pace changes at distances from the start of the scenario path (after the
 *                        calibration walk)
 * @param surfaceGain     vertical acceleration amplitude factor of the surface (paper: an artificial
 *                        track gives ~5 % more than asphalt; 1.0 = the surface K was calibrated on)
 * @param calibrationWalk walk a small circle at the start, bracketed by 'E' lines
 * @param rawMode         the NavMote records every sample ('R' lines) instead of extrema
 * @param navmote         NavMote address (bit 15 set)
 * @param session         session number
 * @param field           Earth field (declination, inclination, intensity)
 * @param iron            body hard/soft iron, or null for a typical one drawn from the seed
 * @param mounting        mounting offsets, or null for typical ones for the placement, drawn from the seed
 * @param initialStandS   standing still before walking
 * @param finalStandS     standing still at the end (the NavMote keeps recording)
 * @param radiusM         circle walk: the circle's radius
 * @param circle          the calibration circle's radius and speed ({@link Circle#DRAWN}: drawn per seed)
 */
public record ScenarioSpec(Scenario scenario, double lengthM, int laps, List<Vec2> points, Subject subject, double pace,
                           List<WalkPlan.PaceChange> paceChanges, double surfaceGain, boolean calibrationWalk,
                           boolean rawMode, int navmote, int session, EarthField field, BodyIron iron,
                           Mounting mounting, double initialStandS, double finalStandS, double radiusM,
                           Circle circle) {

    /** The scenario kinds. */
    public enum Scenario {
        /** A straight walk of known length in the outdoor test area (75 m: paper Table III; 100 m: Table IV). */
        STRAIGHT("straight"),
        /** Laps of the 400 m stadium track (paper Fig. 17: three laps, 14 minutes). */
        TRACK("track"),
        /** A building walk: corridor, into a room and out (Fig. 15), through doors with stops (Fig. 16). */
        BUILDING("building"),
        /** Lower-back sensor: 10 m, U-turn, 10 m back. */
        LOWER_BACK("lowerback"),
        /** A free polyline in the test area. */
        POLYLINE("polyline"),
        /** The letter N in the test area: north, back south-east, north again (two directions). */
        LETTER_N("letter-n"),
        /** The letter D in the test area: north up the stem, the bowl clockwise back to the start. */
        LETTER_D("letter-d"),
        /** Laps of a small circle (anticlockwise) in the test area. */
        CIRCLE("circle");

        private final String id;

        Scenario(String id) {
            this.id = id;
        }

        public String id() {
            return id;
        }

        public static Scenario fromId(String id) {
            for (Scenario s : values()) {
                if (s.id.equalsIgnoreCase(id)) {
                    return s;
                }
            }
            throw new IllegalArgumentException("unknown scenario '" + id
                    + "' (expected straight, track, building, lowerback, polyline, letter-n, letter-d or circle)");
        }
    }

    /**
     * The calibration circle as walked: its radius (m) and speed (m/s); NaN for either means drawn per
     * seed ({@link FieldTest}: radius 1.0..3.0 m, speed 0.8..1.4 m/s, no faster than the subject's walk).
     */
    public record Circle(double radiusM, double speedMs) {
        public static final Circle DRAWN = new Circle(Double.NaN, Double.NaN);

        public Circle {
            if (!Double.isNaN(radiusM) && !(radiusM >= 0.5 && radiusM <= 20)) {
                throw new IllegalArgumentException("calibration circle radius " + radiusM + " m outside 0.5..20");
            }
            if (!Double.isNaN(speedMs) && !(speedMs >= 0.4 && speedMs <= 2.0)) {
                throw new IllegalArgumentException("calibration circle speed " + speedMs + " m/s outside 0.4..2.0");
            }
        }

        public boolean drawn() {
            return Double.isNaN(radiusM) || Double.isNaN(speedMs);
        }
    }

    public static final int DEFAULT_NAVMOTE = 0x8001;

    public ScenarioSpec {
        points = List.copyOf(points);
        paceChanges = List.copyOf(paceChanges);
        if (!(lengthM > 0 && lengthM <= 5000)) {
            throw new IllegalArgumentException("length " + lengthM + " m outside 0..5000");
        }
        if (laps < 1 || laps > 300) { // 300 laps: a 24-hour walk
            throw new IllegalArgumentException("laps " + laps + " outside 1..300");
        }
        if (!(pace >= 0.4 && pace <= 2.0)) {
            throw new IllegalArgumentException("pace " + pace + " outside 0.4..2.0");
        }
        if (!(surfaceGain > 0.5 && surfaceGain < 2)) {
            throw new IllegalArgumentException("surface gain " + surfaceGain + " outside 0.5..2");
        }
        if (navmote < 0x8000 || navmote > 0x80FF) {
            throw new IllegalArgumentException("NavMote address must be 0x8000..0x80FF");
        }
        if (session < 0 || session > 255) {
            throw new IllegalArgumentException("session must be 0..255");
        }
        if (initialStandS < 0.5 || finalStandS < 0.5) {
            throw new IllegalArgumentException("stand times must be at least 0.5 s");
        }
        if (!(radiusM >= 0.5 && radiusM <= 100)) {
            throw new IllegalArgumentException("circle radius " + radiusM + " m outside 0.5..100");
        }
        circle = circle == null ? Circle.DRAWN : circle;
        if (scenario == Scenario.POLYLINE && points.size() < 2) {
            throw new IllegalArgumentException("a polyline scenario needs at least two points");
        }
    }

    private static ScenarioSpec base(Scenario s, double length, int laps, List<Vec2> points, boolean calibration,
                                     Subject subject) {
        return new ScenarioSpec(s, length, laps, points, subject, 1.0, List.of(), 1.0, calibration, false,
                DEFAULT_NAVMOTE, 1, EarthField.midLatitude(), null, null, 5.0, 15.0, 4.0, Circle.DRAWN);
    }

    public static ScenarioSpec straight(double lengthM) {
        return base(Scenario.STRAIGHT, lengthM, 1, List.of(), true, Subject.tableII("B"));
    }

    public static ScenarioSpec track(int laps) {
        return base(Scenario.TRACK, 75, laps, List.of(), true, Subject.tableII("B"));
    }

    public static ScenarioSpec building() {
        return base(Scenario.BUILDING, 75, 1, List.of(), true, Subject.tableII("B"));
    }

    /** 10 m, U-turn, 10 m back with the sensor on the lower back, no calibration walk. */
    public static ScenarioSpec lowerBack() {
        return base(Scenario.LOWER_BACK, 10, 1, List.of(), false,
                Subject.tableII("B").withPlacement(Placement.LOWER_BACK));
    }

    public static ScenarioSpec polyline(List<Vec2> points) {
        return base(Scenario.POLYLINE, 75, 1, points, true, Subject.tableII("B"));
    }

    /** The letter N, {@code heightM} tall (its width three quarters of that). */
    public static ScenarioSpec letterN(double heightM) {
        return base(Scenario.LETTER_N, heightM, 1, List.of(), true, Subject.tableII("B"));
    }

    /** The letter D, {@code heightM} tall (the bowl's radius half of that). */
    public static ScenarioSpec letterD(double heightM) {
        return base(Scenario.LETTER_D, heightM, 1, List.of(), true, Subject.tableII("B"));
    }

    /** {@code laps} laps of a circle of radius {@code radiusM}. */
    public static ScenarioSpec circle(double radiusM, int laps) {
        return base(Scenario.CIRCLE, 75, laps, List.of(), true, Subject.tableII("B")).withRadius(radiusM);
    }

    public ScenarioSpec withRadius(double m) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, m, circle);
    }

    /** The calibration circle's radius and speed ({@link Circle#DRAWN}: drawn per seed). */
    public ScenarioSpec withCircle(Circle c) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, c);
    }


    public ScenarioSpec withSubject(Subject s) {
        return new ScenarioSpec(scenario, lengthM, laps, points, s, pace, paceChanges, surfaceGain, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withK(double k) {
        return withSubject(subject.withK(k));
    }

    public ScenarioSpec withLength(double m) {
        return new ScenarioSpec(scenario, m, laps, points, subject, pace, paceChanges, surfaceGain, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withLaps(int n) {
        return new ScenarioSpec(scenario, lengthM, n, points, subject, pace, paceChanges, surfaceGain, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withPace(double p) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, p, paceChanges, surfaceGain, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withPaceChanges(List<WalkPlan.PaceChange> changes) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, changes, surfaceGain, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withSurfaceGain(double g) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, g, calibrationWalk,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withCalibrationWalk(boolean c) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain, c,
                rawMode, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withRawMode(boolean raw) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain,
                calibrationWalk, raw, navmote, session, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withNavMote(int id, int sessionNo) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain,
                calibrationWalk, rawMode, id, sessionNo, field, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withField(EarthField f) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain,
                calibrationWalk, rawMode, navmote, session, f, iron, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withIron(BodyIron i) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain,
                calibrationWalk, rawMode, navmote, session, field, i, mounting, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withMounting(Mounting m) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain,
                calibrationWalk, rawMode, navmote, session, field, iron, m, initialStandS, finalStandS, radiusM, circle);
    }

    public ScenarioSpec withStands(double initialS, double finalS) {
        return new ScenarioSpec(scenario, lengthM, laps, points, subject, pace, paceChanges, surfaceGain,
                calibrationWalk, rawMode, navmote, session, field, iron, mounting, initialS, finalS, radiusM, circle);
    }
}
