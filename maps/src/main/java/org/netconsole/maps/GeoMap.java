package org.netconsole.maps;

import java.awt.image.BufferedImage;

/**
 * A loaded map: its definition and the decoded image. {@code bundled} maps come with NetConsole and
 * are read-only; user maps live in the user map directory.
 */
public record GeoMap(MapDefinition definition, BufferedImage image, boolean bundled) {

    public GeoMap {
        if (definition == null || image == null) {
            throw new IllegalArgumentException("a map needs a definition and an image");
        }
    }

    public PixelTransform transform() {
        return definition.transform();
    }
}
