package org.netconsole.sim.site;

import java.util.List;

/**
 * A building floor as the walker and the maps module see it: corridors and rooms as rectangles,
 * doors as points on a wall with a width. All in metres east/north of the deployment origin.
 */
public record Building(String name, Rect outline, List<Rect> corridors, List<Room> rooms, List<Door> doors) {
    public Building {
        corridors = List.copyOf(corridors);
        rooms = List.copyOf(rooms);
        doors = List.copyOf(doors);
    }

    /** A named room. */
    public record Room(String name, Rect area) {}

    /**
     * A door: its centre on the wall, its width, and the heading (degrees) a walker faces when
     * passing through it in the direction the scenario uses.
     */
    public record Door(String name, Vec2 centre, double widthM, double throughHeadingDeg) {}

    public Door door(String name) {
        return doors.stream()
                .filter(d -> d.name().equals(name))
                .findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no door " + name));
    }
}
