package org.netconsole.link.cli.types;

import java.util.Locale;

/** The trajectory files process writes (--format csv,geojson); the id is the option value and the extension. */
public enum TrajectoryFormat {
    CSV,
    GEOJSON;

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static TrajectoryFormat fromId(String text) {
        for (TrajectoryFormat f : values()) {
            if (f.id().equalsIgnoreCase(text.strip())) {
                return f;
            }
        }
        throw new IllegalArgumentException("unknown format '" + text.strip() + "' (expected csv or geojson)");
    }

    public static final class Converter extends ParsingConverter<TrajectoryFormat> {
        @Override
        protected TrajectoryFormat parse(String text) {
            return fromId(text);
        }
    }
}
