package org.netconsole.sim.site;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * The three deployments the scenarios use. Radio ranges: MICA2 motes at 433 MHz reach far in free
 * space (the paper quotes 1000 ft), but at the low RF power and ground level of a test deployment a
 * practical link is a few tens of metres; we use a backbone range that links grid neighbours
 * including diagonals (14.5 m for 10 m spacing, so routes are multi-hop as in the GUI sketch) and a
 * NavMote-to-NetMote range of 20 m (reception certain within 10 m, fading out to 20 m; the walker passes NetMotes 10 m away).
 */
public final class Sites {
    private Sites() {}

    public static final double BACKBONE_RANGE_M = 14.5;
    public static final double DUMP_RANGE_M = 20.0;

    /**
     * Olympic stadium: the track's home straight runs east along north = 20 m from east = 40 m
     * (track centre at (82.195, 56.80)); NetMotes 401..1201 stand 10 m south of lane 1 along the
     * home straight (grid row 1, cols 4..12); the RelayMote is at (30, 10) by the start.
     */
    public static Site stadium() {
        NetMoteGrid grid = NetMoteGrid.standard();
        StadiumTrack track = StadiumTrack.iaaf(new Vec2(40, 20));
        List<Integer> ids = new ArrayList<>();
        for (int col = 4; col <= 12; col++) {
            ids.add(NetMoteGrid.serialId(col, 1));
        }
        Deployment d = new Deployment(grid, ids, new Vec2(30, 10), BACKBONE_RANGE_M, DUMP_RANGE_M);
        Rect bounds = new Rect(0, 0, 180, 110);
        return new Site("stadium", bounds, d, Optional.of(track), Optional.empty(), List.of(), List.of());
    }

    /**
     * Outdoor test area (a sidewalk): walks run east along north = 20 m from east = 10 m; NetMotes
     * on grid rows 1 and 3 (10 m either side of the walk), cols 1..12; RelayMote at (0, 20).
     */
    public static Site testArea() {
        return testArea(120);
    }

    /**
     * The test area with NetMotes out to at least {@code eastM} (cols 1..ceil(eastM/10), at most 99,
     * at least 12), for longer walks.
     */
    public static Site testArea(double eastM) {
        NetMoteGrid grid = NetMoteGrid.standard();
        int lastCol = (int) Math.max(12, Math.min(99, Math.ceil(eastM / grid.spacingM())));
        List<Integer> ids = new ArrayList<>();
        for (int row : new int[] {1, 3}) {
            for (int col = 1; col <= lastCol; col++) {
                ids.add(NetMoteGrid.serialId(col, row));
            }
        }
        Deployment d = new Deployment(grid, ids, new Vec2(0, 20), BACKBONE_RANGE_M, DUMP_RANGE_M);
        double east = lastCol * grid.spacingM();
        Rect walkway = new Rect(5, 17, east + 5, 23);
        return new Site(
                "test-area",
                new Rect(0, 0, east + 10, 40),
                d,
                Optional.empty(),
                Optional.empty(),
                List.of(walkway),
                List.of());
    }

    /** Start of the walks in the test area. */
    public static final Vec2 TEST_AREA_START = new Vec2(10, 20);
    /** Start of the letter walks (the foot of the letter's stem): north 10..30 m, between the NetMote rows. */
    public static final Vec2 LETTER_START = new Vec2(10, 10);

    /**
     * One building floor: a 3 m main corridor along north = 18..21 m from east = -2 to 68 m, widening
     * into a lobby (-2..10 x 14..25, where the calibration circle is walked) at its west end, a room
     * ("Room 120", 20..28 x 21..29) with its door at (24, 21), fire doors across the corridor at
     * east = 30 and 45 m, and a side corridor going south at east = 58.5..61.5 m behind a door at
     * (60, 18). NetMotes along the corridor centre on grid row 2 (cols 1..6) and in the side
     * corridor at 601; the RelayMote is in the lobby at (0, 20). Steel fire doors and radiators
     * disturb the magnetic field locally.
     */
    public static Site building() {
        NetMoteGrid grid = NetMoteGrid.standard();
        List<Integer> ids = new ArrayList<>();
        for (int col = 1; col <= 6; col++) {
            ids.add(NetMoteGrid.serialId(col, 2));
        }
        ids.add(NetMoteGrid.serialId(6, 1));
        Deployment d = new Deployment(grid, ids, new Vec2(0, 20), BACKBONE_RANGE_M, DUMP_RANGE_M);
        Rect outline = new Rect(-2, 0, 70, 31);
        Building b = new Building(
                "Hall",
                outline,
                // main corridor first (maps label it), then the side corridor, then the lobby
                List.of(new Rect(-2, 18, 68, 21), new Rect(58.5, 2, 61.5, 18), new Rect(-2, 14, 10, 25)),
                List.of(new Building.Room("Room 120", new Rect(20, 21, 28, 29))),
                List.of(
                        new Building.Door("room-120", new Vec2(24, 21), 0.9, 0),
                        new Building.Door("fire-door-1", new Vec2(30, 19.5), 1.6, 90),
                        new Building.Door("fire-door-2", new Vec2(45, 19.5), 1.6, 90),
                        new Building.Door("side-corridor", new Vec2(60, 18), 1.2, 180)));
        // Steel fire doors and their frames, radiators under the room's window and at the corridor end:
        // a few uT within a metre or so (sigma), mostly in the vertical and along the steel.
        List<MagneticAnomaly> steel = List.of(
                new MagneticAnomaly(new Vec2(30, 19.5), 3.0, -2.0, 4.0, 1.0),
                new MagneticAnomaly(new Vec2(45, 19.5), -2.5, 2.0, 3.5, 1.0),
                new MagneticAnomaly(new Vec2(24, 28.5), 1.5, 1.5, -3.0, 1.2),
                new MagneticAnomaly(new Vec2(67, 19.5), -2.0, -1.5, 5.0, 1.5));
        return new Site("building", new Rect(-5, -2, 75, 33), d, Optional.empty(), Optional.of(b), List.of(), steel);
    }
}
