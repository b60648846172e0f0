package org.netconsole.maps;

/**
 * A named place on a map whose local position is known (a door, a corner, a 50 m mark): what the
 * GUI's control-point tool can snap to, so the operator states "the subject was at door B at t".
 */
public record Landmark(String label, LocalPoint position) {

    public Landmark {
        if (label == null || label.isBlank() || position == null) {
            throw new IllegalArgumentException("a landmark needs a label and a position");
        }
    }
}
