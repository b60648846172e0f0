package org.netconsole.maps.draw;

import java.util.List;
import org.netconsole.maps.LocalPoint;

/**
 * A building floor for drawing: spaces (rooms and corridors, polygons in local metres, with a label),
 * walls (centre-line segments with a thickness) and doors (openings in a wall, drawn with the
 * architectural swing symbol). Walls are drawn near-black and doors as gaps, so the rendered plan
 * doubles as the walkable mask for the wall particle filter.
 */
public record FloorPlan(
        String title, List<LocalPoint> outline, List<Space> spaces, List<Wall> walls, List<Door> doors) {

    /** {@code outline}: the building's footprint; what no space covers is drawn as not surveyed. */
    public FloorPlan {
        outline = List.copyOf(outline);
        spaces = List.copyOf(spaces);
        walls = List.copyOf(walls);
        doors = List.copyOf(doors);
    }

    /** A room or corridor. */
    public record Space(String label, boolean corridor, List<LocalPoint> outline) {
        public Space {
            outline = List.copyOf(outline);
        }
    }

    /** A wall's centre line from a to b. */
    public record Wall(LocalPoint a, LocalPoint b, double thicknessM) {}

    /**
     * An opening of {@code widthM} centred at {@code centre} in a wall running along
     * {@code wallBearingDeg}; the leaf swings to the side {@code swingLeft} of that bearing.
     */
    public record Door(String label, LocalPoint centre, double widthM, double wallBearingDeg, boolean swingLeft) {}
}
