package org.netconsole.toolkit;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Stroke;

/**
 * One hue per meaning, used by every view and plot: received data solid, interpolated the same
 * hue lighter and dashed, rejected extrema grey crosses, stale nodes grey. The dark variants keep
 * the hues and lift their lightness, so meanings survive a theme switch.
 */
public record Palette(
        boolean dark,
        Color background,
        Color grid,
        Color text,
        Color textDim,
        Color received,
        Color interpolated,
        Color maxima,
        Color minima,
        Color rejected,
        Color stale,
        Color healthy,
        Color relay,
        Color navMote,
        Color neighbour,
        Color parentLink,
        Color start,
        Color end,
        Color stop,
        Color selection,
        Color cursor,
        float mapDim) {

    public static final Palette LIGHT = new Palette(
            false,
            new Color(0xFAFAF8),
            new Color(0xE3E3DF),
            new Color(0x202124),
            new Color(0x6B6E73),
            new Color(0x1F5FAD),
            new Color(0x7FA7D9),
            new Color(0xC2410C),
            new Color(0x0F766E),
            new Color(0x9AA0A6),
            new Color(0xA8ABB0),
            new Color(0x2E7D32),
            new Color(0x37474F),
            new Color(0x8E24AA),
            new Color(0xD4A017),
            new Color(0x455A64),
            new Color(0x2E7D32),
            new Color(0xC62828),
            new Color(0xEF6C00),
            new Color(0xF9A825),
            new Color(0x6A1B9A),
            0f);

    /** Dark: the map image is dimmed to 55 % (not inverted) so its own colours stay readable. */
    public static final Palette DARK = new Palette(
            true,
            new Color(0x1E1F22),
            new Color(0x34363A),
            new Color(0xE8EAED),
            new Color(0x9AA0A6),
            new Color(0x6AA9F4),
            new Color(0x3F6A9E),
            new Color(0xFB923C),
            new Color(0x2DD4BF),
            new Color(0x7D8289),
            new Color(0x6B6F75),
            new Color(0x66BB6A),
            new Color(0xB0BEC5),
            new Color(0xCE93D8),
            new Color(0xE6B422),
            new Color(0xB0BEC5),
            new Color(0x66BB6A),
            new Color(0xEF5350),
            new Color(0xFFA726),
            new Color(0xFDD835),
            new Color(0xCE93D8),
            0.45f);

    /**
     * Magnetic disturbances (steps whose field is not the Earth's): one hue, a raspberry that no other meaning
     * uses, shaded under the walk and the heading plot; bridged steps are drawn in it.
     */
    public Color disturbed() {
        return dark ? new Color(0xF06292) : new Color(0xC2185B);
    }

    public static Stroke solid(float width) {
        return new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND);
    }

    public static Stroke dashed(float width) {
        return new BasicStroke(
                width, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND, 10f, new float[] {4 * width, 3 * width}, 0f);
    }

    public static Color alpha(Color c, double a) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), (int) Math.round(255 * Math.max(0, Math.min(1, a))));
    }
}
