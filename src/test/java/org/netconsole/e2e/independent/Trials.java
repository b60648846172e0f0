package org.netconsole.e2e.independent;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.TreeSet;
import java.util.function.DoubleUnaryOperator;

/** The field-test scenarios: what was walked, what the motes did, and the files an operator gets. */
final class Trials {
    static final int NAVMOTE = 0x8005;
    static final double START_E = 120.0;
    static final double START_N = 45.0;
    static final double TRACK_AXIS_DEG = 28.0;
    static final double K_WALK_DIRECTION_DEG = 72.0;
    static final double DECLINATION_DEG = -6.0;
    /** Radius of the sensitivity runs' calibration circle when only a radius is given, m. */
    static final double CIRCLE_R = 2.0;

    private Trials() {}

    /**
     * The calibration circle as the subject walks it: radius (m), speed (m/s), turns. Told to "walk a small
     * circle", people pick 1-3 m and walk it at 0.8-1.4 m/s (the centripetal acceleration v^2/r is then
     * 0.2-2 m/s^2); a circle shorter than 10 m is walked twice so that it has some 40 extremum lines.
     */
    record Circle(double radiusM, double speedMs, int turns, boolean bothWays) {
        Circle(double radiusM, double speedMs, int turns) {
            this(radiusM, speedMs, turns, false);
        }

        /** The same circle walked its turns one way, then as many the other way (a figure of eight). */
        Circle bothWaysRound() {
            return new Circle(radiusM, speedMs, turns, true);
        }

        /** Its path from the start: clockwise (the walks' own turn sign), then back anticlockwise if both ways. */
        Path2D path(double headingDeg) {
            Path2D p = new Path2D(START_E, START_N, headingDeg).arc(radiusM, 360 * turns);
            return bothWays ? p.arc(radiusM, -360 * turns) : p;
        }

        /** The circle a seed's subject walks: radius 1.0..3.0 m, speed 0.8..1.4 m/s (no faster than the walk). */
        static Circle drawn(Subject u, long seed) {
            java.util.Random r = new java.util.Random(seed * 7919 + 13);
            double radius = 1.0 + 2.0 * r.nextDouble();
            double v = 0.8 + Math.max(0, Math.min(1.4, walkSpeed(u)) - 0.8) * r.nextDouble();
            return of(radius, v);
        }

        static Circle of(double radiusM, double speedMs) {
            return new Circle(radiusM, speedMs, 2 * Math.PI * radiusM < 10 ? 2 : 1);
        }

        /** Radius r at the pace the earlier runs walked it (0.8 of normal), one turn. */
        static Circle legacy(Subject u, double radiusM) {
            return new Circle(radiusM, 0.8 * walkSpeed(u), 1);
        }

        double length() {
            return 2 * Math.PI * radiusM * turns * (bothWays ? 2 : 1);
        }

        /** The pace (1 = normal) that walks at this speed: speed goes as pace^0.55 * pace^0.45. */
        double pace(Subject u) {
            return speedMs / walkSpeed(u);
        }
    }

    /** The subject's normal walking speed, m/s. */
    static double walkSpeed(Subject u) {
        return u.stepLength() * u.cadence();
    }

    /** The calibration circle at the start of a walk: stand, 'E' 1, the circle (clockwise), 'E' 2, stand. */
    static FieldWalk.Plan circleStart(FieldWalk.Plan plan, Subject u, Circle c) {
        return plan.stand(5).event(1).walk(c.length(), c.pace(u)).event(2).stand(3);
    }

    /** One session with its walk and its lines. */
    record Session(int navmote, int session, FieldWalk walk, List<byte[]> lines) {
        /** Index of the first line recorded after time t (what the NavMote holds at t). */
        int linesUpTo(double t) {
            int tick = (int) Math.floor(t * FieldWalk.FS);
            int n = 0;
            for (byte[] l : lines) {
                int lt = (l[1] & 0xFF) | (l[2] & 0xFF) << 8 | (l[3] & 0xFF) << 16;
                if (lt > tick && l[0] != 'H') {
                    break;
                }
                n++;
            }
            return n;
        }
    }

    /** A capture set: sessions, the network outcome and the generator's truth. */
    record Trial(String name, List<Session> sessions, Network.Result net) {
        Path write(Path dir) throws IOException {
            Files.createDirectories(dir);
            Files.write(dir.resolve("relay.uart"), net.relay);
            Files.write(dir.resolve("listener.uart"), net.listener);
            net.writeRelayJsonl(dir.resolve("relay.jsonl"));
            return dir;
        }

        /** Truth sets of session i (unwrapped lineSeq). */
        Sets sets(int i) {
            Network.LineTruth[] t = net.truth.get(i);
            Sets s = new Sets();
            int lastHeard = -1;
            for (int q = 0; q < t.length; q++) {
                if (t[q].dumpHeard || t[q].ackHeard) {
                    lastHeard = q;
                }
            }
            byte[][] orig = sessions.get(i).lines().toArray(new byte[0][]);
            for (int i2 = 0; i2 < t.length; i2++) {
                final int q = i2;
                boolean stored = !t[q].storedBy.isEmpty();
                int copies = t[q].relayCopies.size();
                if (stored && copies == 0) {
                    s.missing.add((long) q);
                    if (!t[q].ackHeard && q >= lastHeard) {
                        s.undecidableMissing.add((long) q);
                    }
                }
                if (copies >= 2) {
                    s.duplicates.add((long) q);
                }
                boolean differs = t[q].relayCopies.stream().anyMatch(c -> !Arrays.equals(c, orig[q]));
                if (differs) {
                    s.mismatched.add((long) q);
                    if (!t[q].dumpHeard) {
                        s.unverifiableMismatched.add((long) q);
                    }
                }
                if (copies > 0) {
                    s.received++;
                }
            }
            return s;
        }
    }

    /** The generator's truth for compare. */
    static final class Sets {
        final TreeSet<Long> missing = new TreeSet<>();
        final TreeSet<Long> undecidableMissing = new TreeSet<>();
        final TreeSet<Long> duplicates = new TreeSet<>();
        final TreeSet<Long> mismatched = new TreeSet<>();
        final TreeSet<Long> unverifiableMismatched = new TreeSet<>();
        long received;
    }

    /** 3 (or n) laps of lane 1 after a calibration circle at the start line. */
    static FieldWalk trackWalk(Subject u, int laps, long seed) {
        return trackWalk(u, laps, seed, FieldWalk.Environment.field(DECLINATION_DEG));
    }

    static FieldWalk trackWalk(Subject u, int laps, long seed, FieldWalk.Environment env) {
        return trackWalk(u, laps, seed, env, Circle.drawn(u, seed));
    }

    static FieldWalk trackWalk(Subject u, int laps, long seed, FieldWalk.Environment env, Circle c) {
        Path2D p = new Path2D(START_E, START_N, TRACK_AXIS_DEG).arc(c.radiusM(), 360 * c.turns());
        double circle = p.length();
        for (int i = 0; i < laps; i++) {
            p.straight(84.39).arc(36.8, -180).straight(84.39).arc(36.8, -180);
        }
        double lap = 2 * 84.39 + 2 * Math.PI * 36.8;
        FieldWalk.Plan plan = circleStart(new FieldWalk.Plan(u, p, seed), u, c);
        // pace changes: lap 1 normal, lap 2 brisk, lap 3 slow, then normal again, 20 m transitions
        double[] paces = {1.0, 1.15, 0.85, 1.0, 1.1};
        plan.walk(p.length(), s -> {
            double x = (s - circle) / lap;
            int i = (int) Math.floor(Math.max(0, x));
            double f = x - i;
            double a = paces[i % paces.length];
            double b = paces[(i + 1) % paces.length];
            double w = Math.max(0, (f * lap - (lap - 20)) / 20);
            return a + (b - a) * w;
        });
        plan.stand(4);
        return new FieldWalk(plan, env, seed);
    }

    /** The 75 m straight walk for K, after the calibration circle. */
    static FieldWalk kWalk(Subject u, long seed, FieldWalk.Environment env, Circle c) {
        Path2D p = new Path2D(START_E, START_N, K_WALK_DIRECTION_DEG).arc(c.radiusM(), 360 * c.turns());
        double circle = p.length();
        p.straight(75.0);
        FieldWalk.Plan plan = circleStart(new FieldWalk.Plan(u, p, seed), u, c)
                .walk(p.length(), s -> 1.0 + 0.05 * Math.sin((s - circle) / 12))
                .stand(4);
        return new FieldWalk(plan, env, seed);
    }

    /** 10 m, U-turn, 10 m back (no calibration circle), as the lower-back trials were walked. */
    static FieldWalk lowerBackWalk(Subject u, double pace, long seed) {
        return lowerBackWalk(u, pace, 0.5, seed);
    }

    /** {@code turnPace}: pace in the U-turn relative to the walk's. */
    static FieldWalk lowerBackWalk(Subject u, double pace, double turnPace, long seed) {
        double turnR = 0.35;
        Path2D p =
                new Path2D(START_E, START_N, 200.0).straight(10).arc(turnR, 180).straight(10);
        double turn = Math.PI * turnR;
        FieldWalk.Plan plan = new FieldWalk.Plan(u, p, seed)
                .stand(4)
                .walk(10, s -> s < 1.2 ? pace * (0.75 + 0.25 * s / 1.2) : s > 8.8 ? pace * 0.8 : pace)
                .walk(10 + turn, turnPace * pace)
                .walk(p.length(), s -> s < 10 + turn + 1.2 ? pace * 0.8 : pace)
                .stand(4);
        return new FieldWalk(plan, FieldWalk.Environment.field(DECLINATION_DEG), seed);
    }

    /** An L-shaped walk with three stops (fidgeting while standing). */
    static FieldWalk stopsWalk(Subject u, long seed) {
        return stopsWalk(u, seed, FieldWalk.BOUT_ENDS);
    }

    /** {@link #stopsWalk(Subject, long)} with real bout ends or without ({@link FieldWalk#BOUT_ENDS}). */
    static FieldWalk stopsWalk(Subject u, long seed, boolean boutEnds) {
        Circle circle = Circle.drawn(u, seed);
        Path2D p = new Path2D(START_E, START_N, 140.0).arc(circle.radiusM(), 360 * circle.turns());
        double c = p.length();
        p.straight(30).arc(1.0, 90).straight(30);
        double turn = Math.PI / 2;
        FieldWalk.Plan plan = circleStart(new FieldWalk.Plan(u, p, seed, boutEnds), u, circle)
                .walk(c + 12, 1.0)
                .stand(8)
                .walk(c + 30 + turn + 1.5, 0.95)
                .stand(6)
                .walk(c + 50, 1.05)
                .stand(10)
                .walk(p.length(), 1.0)
                .stand(4);
        return new FieldWalk(plan, FieldWalk.Environment.field(DECLINATION_DEG), seed);
    }

    /** Corner radius of the letters and corridors: a sharp turn, walked at {@link #CORNER_PACE}. */
    static final double CORNER_R = 0.7;
    /** People slow down into a sharp corner, from a metre before it to a metre after. */
    static final double CORNER_PACE = 0.75;

    /** The walks of issue 12 that do not go round the compass, each after its calibration circle. */
    enum Walk {
        LETTER_N,
        LETTER_D,
        CIRCLE,
        CORRIDORS
    }

    /**
     * A walk that does not go round the compass, after the seed's calibration circle (field losses, dumped once
     * at the end): the letters N (20 m up, back down the diagonal, 20 m up again: two directions) and D (20 m
     * up, the bowl of 10 m radius clockwise back to the start), one lap of a 4 m circle (anticlockwise), or
     * corridors with stops and a room (east, north, round a room, west).
     */
    static Trial walk(Walk kind, Subject u, Network.Config cfg, long seed) {
        return walk(kind, u, cfg, seed, false);
    }

    /** {@link #walk(Walk, Subject, Network.Config, long)} with the circle walked once each way if {@code bothWays}. */
    static Trial walk(Walk kind, Subject u, Network.Config cfg, long seed, boolean bothWays) {
        return walk(kind, u, cfg, seed, bothWays, FieldWalk.Environment.field(DECLINATION_DEG));
    }

    /** {@link #walk(Walk, Subject, Network.Config, long, boolean)} in {@code env} (its iron, noise and biases). */
    static Trial walk(
            Walk kind, Subject u, Network.Config cfg, long seed, boolean bothWays, FieldWalk.Environment env) {
        Circle c = bothWays ? Circle.drawn(u, seed).bothWaysRound() : Circle.drawn(u, seed);
        double heading = switch (kind) {
            case LETTER_N, LETTER_D -> 0;
            case CIRCLE -> 60;
            case CORRIDORS -> 110;
        };
        Path2D p = c.path(heading);
        double circle = p.length();
        List<double[]> stops = new ArrayList<>(); // {distance along the walk proper, seconds}
        List<double[]> corners = new ArrayList<>(); // {from, to} along the walk proper
        switch (kind) {
            case LETTER_N -> {
                double turn = 180 - Math.toDegrees(Math.atan2(15, 20)); // up, then down the diagonal 15 m across
                corner(p.straight(20 - CORNER_R), corners, circle).arc(CORNER_R, turn);
                corners.get(corners.size() - 1)[1] = p.length() - circle;
                corner(p.straight(25 - 2 * CORNER_R), corners, circle).arc(CORNER_R, -turn);
                corners.get(corners.size() - 1)[1] = p.length() - circle;
                p.straight(20 - CORNER_R);
            }
            case LETTER_D -> {
                corner(p.straight(20 - CORNER_R), corners, circle).arc(CORNER_R, 90);
                corners.get(corners.size() - 1)[1] = p.length() - circle;
                p.straight(4).arc(10 - CORNER_R / 2, 180).straight(4 + CORNER_R);
            }
            case CIRCLE -> p.arc(4, -360);
            case CORRIDORS -> {
                // a corridor with a door halfway, a left turn, a room walked round, out, and west
                double[][] legs = {{26, -90}, {14, 90}, {4, 90}, {5, 90}, {4, 90}, {8, -90}, {30, 0}};
                for (int i = 0; i < legs.length; i++) {
                    if (i == 0 || i == legs.length - 1) {
                        stops.add(new double[] {p.length() - circle + legs[i][0] / 2, 3});
                    }
                    if (legs[i][1] == 0) {
                        p.straight(legs[i][0]);
                    } else {
                        corner(p.straight(legs[i][0] - 2 * CORNER_R), corners, circle)
                                .arc(CORNER_R, legs[i][1]);
                        corners.get(corners.size() - 1)[1] = p.length() - circle;
                    }
                }
                stops.add(new double[] {circle + 26 + 14 + 2 - circle, 2}); // the room's door
            }
            default -> throw new IllegalStateException();
        }
        stops.sort((x, y) -> Double.compare(x[0], y[0]));
        DoubleUnaryOperator pace = s -> {
            for (double[] cr : corners) {
                if (s - circle > cr[0] - 1 && s - circle < cr[1] + 1) {
                    return CORNER_PACE;
                }
            }
            return 1.0;
        };
        FieldWalk.Plan plan = circleStart(new FieldWalk.Plan(u, p, seed), u, c);
        for (double[] st : stops) {
            plan.walk(circle + st[0], pace).stand(st[1]);
        }
        plan.walk(p.length(), pace).stand(4);
        Session s = session(NAVMOTE, 20 + kind.ordinal(), new FieldWalk(plan, env, seed), false);
        return network(
                kind.name().toLowerCase(java.util.Locale.ROOT),
                List.of(s),
                List.<double[]>of(new double[] {0, Double.POSITIVE_INFINITY}),
                List.of(List.of(101, 102)),
                cfg,
                seed * 13 + kind.ordinal());
    }

    /** Marks a corner starting where the path now ends (its end is set once the arc is added). */
    private static Path2D corner(Path2D p, List<double[]> corners, double circle) {
        corners.add(new double[] {p.length() - circle, p.length() - circle});
        return p;
    }

    /** The jog's sideways legs, m: it steps 2.5 m aside round an obstacle. */
    static final double JOG_SIDE_M = 0.5;
    /** Where the building loop's door is, metres along the path after the calibration circle (6 m into the last corridor). */
    static final double BUILDING_DOOR_S = 12 + 2 * Math.PI + 2 * JOG_SIDE_M + 2 + 14 + 3 * Math.PI / 2 + 12 + 32 + 6;

    /**
     * A building floor walked round once, back to the start: the calibration circle, then a corridor east
     * (28 m and a jog round an obstacle after 12 m: right, 0.5 m, left, 2 m, left, 0.5 m, right), north 12 m,
     * west 32 m, south 12 m through a door (standing 3 s in it) and back east to the start; 1 m corners.
     */
    static Path2D buildingPath() {
        Path2D p = new Path2D(START_E, START_N, 90).arc(CIRCLE_R, 360);
        p.straight(12)
                .arc(1, 90)
                .straight(JOG_SIDE_M)
                .arc(1, -90)
                .straight(2)
                .arc(1, -90)
                .straight(JOG_SIDE_M)
                .arc(1, 90)
                .straight(14)
                .arc(1, -90)
                .straight(12)
                .arc(1, -90)
                .straight(32)
                .arc(1, -90)
                .straight(12)
                .arc(1, -90);
        return p;
    }

    /**
     * Steel along {@link #buildingPath} (for the path from START): a column beside the first corridor, the steel
     * cabinet the jog steps round, an elevator's rails past the first corner, a radiator in the north corridor,
     * a column and a steel-framed wall in the west one, the door's steel frame. Where the walk passes, up to
     * 36 uT of local field: 14-64 uT in all (real buildings: 16-85).
     */
    static List<Steel> buildingSteel() {
        double e = START_E;
        double n = START_N;
        List<Steel> steel = new ArrayList<>(List.of(
                Steel.column(e + 6, n - 1.2, 3, 800),
                Steel.column(e + 15, n - 0.7, 1.8, 1400),
                Steel.column(e + 35.5, n + 1.5, 3, 1600),
                Steel.column(e + 35.5, n - 1.0, 3, 1600),
                Steel.along(e + 31.8, n + 6, e + 31.8, n + 7.5, 0.5, 500),
                Steel.column(e + 27, n + 15.2, 3, 750),
                Steel.along(e - 1.8, n + 7, e - 0.2, n + 7, 2.1, 350),
                Steel.column(e - 1.8, n + 7, 2.1, 350),
                Steel.column(e - 0.2, n + 7, 2.1, -350)));
        // a steel-framed wall along 14 m of the west corridor's south side (reinforcement, a row of cabinets):
        // members across it, all magnetised alike, so the compass is turned the same way all along
        for (double x = e + 8; x <= e + 22; x += 1) {
            steel.add(new Steel(x, n + 12.8, 0.4, x, n + 12.4, 1.6, 300));
        }
        return List.copyOf(steel);
    }

    /** The building loop, with its steel or (clean) without. */
    static FieldWalk buildingWalk(Subject u, long seed, boolean steel) {
        Path2D p = buildingPath();
        double circle = 2 * Math.PI * CIRCLE_R;
        FieldWalk.Plan plan = new FieldWalk.Plan(u, p, seed)
                .stand(5)
                .event(1)
                .walk(circle, 0.8)
                .event(2)
                .stand(3)
                .walk(circle + BUILDING_DOOR_S, 1.0)
                .stand(3)
                .walk(p.length(), 1.0)
                .stand(4);
        return new FieldWalk(
                plan, FieldWalk.Environment.field(DECLINATION_DEG), steel ? buildingSteel() : List.of(), seed);
    }

    static Trial buildingTrial(Subject u, Network.Config cfg, long seed, boolean steel) {
        Session s = session(NAVMOTE, 9, buildingWalk(u, seed, steel), false);
        return network(
                steel ? "building-steel" : "building",
                List.of(s),
                List.<double[]>of(new double[] {0, Double.POSITIVE_INFINITY}),
                List.of(List.of(101, 102)),
                cfg,
                seed * 13 + 5);
    }

    /** Standing still for a minute: noise only. */
    static FieldWalk standing(Subject u, long seed) {
        Path2D p = new Path2D(START_E, START_N, 0).straight(1);
        FieldWalk.Plan plan = new FieldWalk.Plan(u, p, seed).stand(60);
        return new FieldWalk(plan, FieldWalk.Environment.field(DECLINATION_DEG), seed);
    }

    static Session session(int navmote, int session, FieldWalk w, boolean raw) {
        return new Session(
                navmote,
                session,
                w,
                w.lines(
                        navmote,
                        (int) Math.round(START_E * 10),
                        (int) Math.round(START_N * 10),
                        3_600_000L * session,
                        raw));
    }

    /** Dumps: contacts at the given times (the NavMote passes the NetMotes), NetMotes in range per contact. */
    static Trial network(
            String name,
            List<Session> sessions,
            List<double[]> contactTimes,
            List<List<Integer>> inRange,
            Network.Config cfg,
            long seed) {
        List<Network.SessionData> sd = new ArrayList<>();
        for (Session s : sessions) {
            sd.add(new Network.SessionData(s.navmote(), s.session(), s.lines()));
        }
        List<Network.Contact> contacts = new ArrayList<>();
        for (int i = 0; i < contactTimes.size(); i++) {
            int si = (int) contactTimes.get(i)[0];
            double t = contactTimes.get(i)[1];
            Session s = sessions.get(si);
            int upTo = Double.isInfinite(t) ? s.lines().size() : s.linesUpTo(t);
            contacts.add(new Network.Contact(si, upTo, inRange.get(i)));
        }
        return new Trial(name, sessions, new Network(cfg, seed).run(sd, contacts));
    }

    /** Time at which the walk reaches distance s. */
    static double timeAt(FieldWalk w, double s) {
        for (FieldWalk.Step st : w.steps) {
            if (st.sEnd() >= s) {
                return st.tEnd();
            }
        }
        return w.duration();
    }

    /** The track session dumped after each lap to the NetMotes near the start line. */
    static Trial track(Subject u, int laps, Network.Config cfg, long seed) {
        return track(u, laps, cfg, seed, FieldWalk.Environment.field(DECLINATION_DEG));
    }

    static Trial track(Subject u, int laps, Network.Config cfg, long seed, FieldWalk.Environment env) {
        return track(u, laps, cfg, seed, env, Circle.drawn(u, seed));
    }

    static Trial track(Subject u, int laps, Network.Config cfg, long seed, FieldWalk.Environment env, Circle c) {
        FieldWalk w = trackWalk(u, laps, seed, env, c);
        Session s = session(NAVMOTE, 7, w, false);
        double circle = c.length();
        double lap = 2 * 84.39 + 2 * Math.PI * 36.8;
        List<double[]> times = new ArrayList<>();
        List<List<Integer>> range = new ArrayList<>();
        List<List<Integer>> pattern = List.of(List.of(101, 102, 203), List.of(203, 410), List.of(410, 101, 102));
        for (int i = 1; i < laps; i++) {
            times.add(new double[] {0, timeAt(w, circle + i * lap)});
            range.add(pattern.get((i - 1) % pattern.size()));
        }
        times.add(new double[] {0, Double.POSITIVE_INFINITY});
        range.add(pattern.get((laps - 1) % pattern.size()));
        return network("track", List.of(s), times, range, cfg, seed * 31 + 7);
    }

    /** Sessions walked one after another, each dumped to NetMote 101 when it ends. */
    static Trial oneAfterAnother(String name, List<Session> sessions, Network.Config cfg, long seed) {
        List<double[]> times = new ArrayList<>();
        List<List<Integer>> range = new ArrayList<>();
        for (int i = 0; i < sessions.size(); i++) {
            times.add(new double[] {i, Double.POSITIVE_INFINITY});
            range.add(List.of(101));
        }
        return network(name, sessions, times, range, cfg, seed);
    }

    static Trial kTrial(Subject u, Network.Config cfg, long seed) {
        return kTrial(u, cfg, seed, FieldWalk.Environment.field(DECLINATION_DEG), Circle.drawn(u, seed));
    }

    static Trial kTrial(Subject u, Network.Config cfg, long seed, FieldWalk.Environment env, Circle c) {
        Session s = session(NAVMOTE, 3, kWalk(u, seed, env, c), false);
        return network(
                "k-walk",
                List.of(s),
                List.<double[]>of(new double[] {0, Double.POSITIVE_INFINITY}),
                List.of(List.of(101, 102)),
                cfg,
                seed * 17 + 3);
    }
}
