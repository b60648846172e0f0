package org.netconsole.maps;

import java.util.List;
import org.netconsole.maps.geo.LocalTangentPlane;

/**
 * Everything a sidecar says about a map image: its name, the image file (relative to the sidecar),
 * the image size the transform was made for, the pixel/metre transform, the optional geodetic anchor
 * (lat/lon of the local origin, needed for GPX/KML and lat/lon GeoJSON), the control points the
 * transform was fitted from (kept so the fit can be reviewed and redone) and named landmarks.
 */
public record MapDefinition(
        String id,
        String name,
        String description,
        String imageFile,
        int imageWidth,
        int imageHeight,
        PixelTransform transform,
        LocalTangentPlane anchor,
        List<PixelControlPoint> controlPoints,
        List<Landmark> landmarks) {

    public MapDefinition {
        if (id == null || !id.matches("[A-Za-z0-9][A-Za-z0-9._-]*")) {
            throw new IllegalArgumentException("map id must be letters, digits, '.', '_' or '-', got '" + id + "'");
        }
        if (imageFile == null || imageFile.isBlank()) {
            throw new IllegalArgumentException("map " + id + " has no image file");
        }
        if (imageWidth <= 0 || imageHeight <= 0) {
            throw new IllegalArgumentException("map " + id + " has no valid image size");
        }
        if (transform == null) {
            throw new IllegalArgumentException("map " + id + " has no pixel transform");
        }
        name = name == null || name.isBlank() ? id : name;
        description = description == null ? "" : description;
        controlPoints = controlPoints == null ? List.of() : List.copyOf(controlPoints);
        landmarks = landmarks == null ? List.of() : List.copyOf(landmarks);
    }

    public boolean hasAnchor() {
        return anchor != null;
    }

    /** Local-metre corners of the image: the extent the GUI needs to place it. */
    public LocalPoint[] corners() {
        return new LocalPoint[] {
            transform.toLocal(0, 0), transform.toLocal(imageWidth, 0),
            transform.toLocal(imageWidth, imageHeight), transform.toLocal(0, imageHeight)
        };
    }

    public MapDefinition withTransform(PixelTransform t, List<PixelControlPoint> points) {
        return new MapDefinition(
                id, name, description, imageFile, imageWidth, imageHeight, t, anchor, points, landmarks);
    }

    public MapDefinition withAnchor(LocalTangentPlane a) {
        return new MapDefinition(
                id, name, description, imageFile, imageWidth, imageHeight, transform, a, controlPoints, landmarks);
    }
}
