package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;
import java.util.Locale;
import java.util.Optional;

/** The export formats, their file extensions and whether they need a geodetic anchor. */
public enum ExportFormat {
    GPX("gpx", true),
    KML("kml", true),
    GEOJSON("geojson", false),
    CSV("csv", false);

    private final String extension;
    private final boolean needsAnchor;

    ExportFormat(String extension, boolean needsAnchor) {
        this.extension = extension;
        this.needsAnchor = needsAnchor;
    }

    public String extension() {
        return extension;
    }

    public boolean needsAnchor() {
        return needsAnchor;
    }

    /** The format a file name implies ({@code .json} counts as GeoJSON). */
    public static Optional<ExportFormat> fromFileName(String fileName) {
        String f = fileName.toLowerCase(Locale.ROOT);
        for (ExportFormat x : values()) {
            if (f.endsWith("." + x.extension)) {
                return Optional.of(x);
            }
        }
        return f.endsWith(".json") ? Optional.of(GEOJSON) : Optional.empty();
    }

    /**
     * Writes the track; the stream is flushed, not closed.
     *
     * @throws IllegalStateException for GPX/KML without an anchor (message meant for the operator)
     */
    public void write(ExportTrack track, OutputStream out) throws IOException {
        switch (this) {
            case GPX -> GpxWriter.write(track, out);
            case KML -> KmlWriter.write(track, out);
            case GEOJSON -> GeoJsonWriter.write(track, out);
            case CSV -> CsvWriter.write(track, out);
            default -> throw new AssertionError(this);
        }
    }
}
