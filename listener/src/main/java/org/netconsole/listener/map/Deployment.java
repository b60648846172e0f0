package org.netconsole.listener.map;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.netconsole.link.BadInputException;

/**
 * The deployment grid NetMotes stand on (PROTOCOL.md section 3): a NetMote's surveyed position is
 * {@code origin + (col * spacing, row * spacing)} metres east and north, with {@code id = 100*col + row}.
 * Read from a JSON deployment file (format in docs/LISTENER.md); the default is a 10 m grid at the origin.
 *
 * @param originEast  metres east of the deployment origin of grid cell (0, 0)
 * @param originNorth metres north
 * @param spacing     metres between grid lines
 * @param netmotes    SerialIDs deployed (drawn before they are heard); may be empty
 * @param map         a map sidecar (maps module) to draw under the grid, or null
 */
public record Deployment(double originEast, double originNorth, double spacing, List<Integer> netmotes, Path map) {
    public static final double DEFAULT_SPACING_M = 10.0;
    public static final Deployment DEFAULT = new Deployment(0, 0, DEFAULT_SPACING_M, List.of(), null);

    public Deployment {
        if (!(spacing > 0) || !Double.isFinite(spacing)) {
            throw new IllegalArgumentException("grid spacing must be a positive number of metres, not " + spacing);
        }
        netmotes = List.copyOf(netmotes);
        for (int id : netmotes) {
            if (id < 1 || id > 9999) {
                throw new IllegalArgumentException("NetMote SerialID " + id + " is outside 1..9999");
            }
        }
    }

    public double east(int id) {
        return originEast + (id / 100) * spacing;
    }

    public double north(int id) {
        return originNorth + (id % 100) * spacing;
    }

    /** Reads a deployment file; a bad file is a {@link BadInputException} with one line. */
    public static Deployment read(Path file) {
        JsonNode n;
        try {
            n = new ObjectMapper().readTree(Files.readString(file));
        } catch (NoSuchFileException e) {
            throw new BadInputException(file + ": no such file");
        } catch (IOException e) {
            throw new BadInputException(file + ": not a JSON deployment file (" + firstLine(e.getMessage()) + ")");
        }
        if (n == null || !n.isObject()) {
            throw new BadInputException(file + ": a deployment file is one JSON object");
        }
        try {
            JsonNode origin = n.path("origin");
            List<Integer> ids = new ArrayList<>();
            for (JsonNode id : n.path("netmotes")) {
                ids.add(id.asInt());
            }
            Path map = n.hasNonNull("map")
                    ? file.toAbsolutePath().getParent().resolve(n.get("map").asText())
                    : null;
            return new Deployment(
                    origin.path("east").asDouble(0),
                    origin.path("north").asDouble(0),
                    n.path("spacing").asDouble(DEFAULT_SPACING_M),
                    ids,
                    map);
        } catch (IllegalArgumentException e) {
            throw new BadInputException(file + ": " + e.getMessage());
        }
    }

    private static String firstLine(String s) {
        return s == null ? "" : s.lines().findFirst().orElse("");
    }
}
