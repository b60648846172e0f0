package org.netconsole.maps.draw;

import java.awt.Color;

/**
 * Colours of the bundled plans: muted surveyed-plan tones, so trajectories drawn over them in
 * saturated colours stay readable, and walls near-black so {@code WalkableMask} classes them.
 */
public final class Palette {
    public static final Color PAPER = new Color(0xF4F1EA);
    public static final Color PAVING = new Color(0xDCD8CF);
    public static final Color PAVING_EDGE = new Color(0xB9B4A9);
    public static final Color GRASS = new Color(0x8DB87A);
    public static final Color GRASS_STRIPE = new Color(0x83AF71);
    public static final Color TRACK = new Color(0xC0614A);
    public static final Color TRACK_LINE = new Color(0xFAF7F2);
    public static final Color KERB = new Color(0xE6E6E6);
    public static final Color MEASURING_LINE = new Color(0x1F3A93);
    public static final Color INK = new Color(0x2B2B2B);
    public static final Color INK_SOFT = new Color(0x6B6B6B);
    public static final Color GRID = new Color(0x9A968C);
    public static final Color WALL = new Color(0x262626);
    public static final Color FLOOR_ROOM = new Color(0xFBFAF6);
    public static final Color FLOOR_CORRIDOR = new Color(0xECE7DA);
    public static final Color DOOR = new Color(0x8A6D3B);
    public static final Color WATER = new Color(0xA9C8DD);
    public static final Color BUILDING = new Color(0xC9C3B6);
    public static final Color PATH = new Color(0xE8DFC9);
    public static final Color PATH_EDGE = new Color(0xB8A98A);
    public static final Color TREE = new Color(0x5E8C4E);
    public static final Color TITLE_FILL = new Color(0xFFFFFF);

    private Palette() {}
}
