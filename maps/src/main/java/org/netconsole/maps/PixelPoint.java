package org.netconsole.maps;

/** A position in an image: x to the right, y down, in pixels (pixel centres at .5). */
public record PixelPoint(double x, double y) {

    public PixelPoint {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            throw new IllegalArgumentException("pixel must be finite, got (" + x + ", " + y + ")");
        }
    }
}
