package org.netconsole.maps;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import javax.imageio.ImageIO;

/**
 * The maps the operator can choose from: the bundled ones (classpath resources listed in
 * {@code org/netconsole/maps/bundled/index.txt}) and the user's imported ones (a directory, by
 * default {@code ~/.netconsole/maps}, holding image + {@code .map.json} pairs). Not thread-safe for
 * concurrent writes; reads are independent. Do not call on the EDT for large images (decoding).
 */
public final class MapLibrary {

    static final String BUNDLED_DIR = "/org/netconsole/maps/bundled/";

    /** A map the library knows about, before its image is decoded. */
    public record Entry(String id, String name, boolean bundled, boolean geodetic) {}

    private final Path userDir;

    /** @param userDir directory of user maps; created on first import; may be null for bundled only */
    public MapLibrary(Path userDir) {
        this.userDir = userDir;
    }

    public static Path defaultUserDir() {
        return Path.of(System.getProperty("user.home"), ".netconsole", "maps");
    }

    public Optional<Path> userDir() {
        return Optional.ofNullable(userDir);
    }

    /** Ids of the bundled maps, in index order. */
    public static List<String> bundledIds() throws MapException {
        try (InputStream in = MapLibrary.class.getResourceAsStream(BUNDLED_DIR + "index.txt")) {
            if (in == null) {
                throw new MapException("bundled map index is missing from the classpath");
            }
            List<String> ids = new ArrayList<>();
            for (String line : new String(in.readAllBytes(), StandardCharsets.UTF_8).split("\n")) {
                String s = line.strip();
                if (!s.isEmpty() && !s.startsWith("#")) {
                    ids.add(s);
                }
            }
            return ids;
        } catch (MapException e) {
            throw e;
        } catch (IOException e) {
            throw new MapException("cannot read the bundled map index: " + e.getMessage(), e);
        }
    }

    /**
     * Every bundled map, then every readable user map. A corrupt user sidecar is skipped here (and
     * reported by {@link #problems()}) so one bad file does not hide the others.
     */
    public List<Entry> list() throws MapException {
        List<Entry> out = new ArrayList<>();
        for (String id : bundledIds()) {
            MapDefinition d = bundledDefinition(id);
            out.add(new Entry(d.id(), d.name(), true, d.hasAnchor()));
        }
        for (Path p : userSidecars()) {
            try {
                MapDefinition d = readSidecar(p);
                out.add(new Entry(d.id(), d.name(), false, d.hasAnchor()));
            } catch (MapException e) {
                // listed by problems()
            }
        }
        return out;
    }

    /** One line per unreadable user sidecar. */
    public List<String> problems() {
        List<String> out = new ArrayList<>();
        for (Path p : userSidecars()) {
            try {
                readSidecar(p);
            } catch (MapException e) {
                out.add(e.getMessage());
            }
        }
        return out;
    }

    /** Loads a map by id: user maps shadow bundled ones of the same id. */
    public GeoMap load(String id) throws MapException {
        if (userDir != null) {
            Path sidecar = userDir.resolve(id + MapSidecar.SUFFIX);
            if (Files.exists(sidecar)) {
                return loadFile(sidecar);
            }
        }
        if (!bundledIds().contains(id)) {
            throw new MapException("no map with id '" + id + "' (bundled: " + String.join(", ", bundledIds())
                    + (userDir == null ? "" : "; user maps in " + userDir) + ")");
        }
        MapDefinition d = bundledDefinition(id);
        byte[] bytes = resource(BUNDLED_DIR + d.imageFile(), "image of bundled map " + id);
        return new GeoMap(d, decode(new ByteArrayInputStream(bytes), d, "bundled " + d.imageFile()), true);
    }

    /** Loads a map from a sidecar file anywhere on disk; the image is resolved next to it. */
    public static GeoMap loadFile(Path sidecar) throws MapException {
        MapDefinition d = readSidecar(sidecar);
        Path image = sidecar.toAbsolutePath().getParent().resolve(d.imageFile());
        if (!Files.isRegularFile(image)) {
            throw new MapException("image " + image + " named by map sidecar " + sidecar + " does not exist");
        }
        try (InputStream in = Files.newInputStream(image)) {
            return new GeoMap(d, decode(in, d, image.toString()), false);
        } catch (IOException e) {
            if (e instanceof MapException m) {
                throw m;
            }
            throw new MapException("cannot read map image " + image + ": " + e.getMessage(), e);
        }
    }

    /**
     * Copies a user's image into the user directory and writes its sidecar. The image keeps its
     * format (PNG or JPEG); its size is read from the file.
     *
     * @param transform from {@link Georeferencer#fit} or {@link PixelTransform#similarity}
     */
    public GeoMap importImage(
            Path image,
            String id,
            String name,
            PixelTransform transform,
            org.netconsole.maps.geo.LocalTangentPlane anchor,
            List<PixelControlPoint> controlPoints)
            throws MapException {
        if (userDir == null) {
            throw new MapException("no user map directory configured");
        }
        String lower = image.getFileName().toString().toLowerCase(Locale.ROOT);
        String ext =
                lower.endsWith(".png") ? ".png" : lower.endsWith(".jpg") || lower.endsWith(".jpeg") ? ".jpg" : null;
        if (ext == null) {
            throw new MapException("map image " + image + " must be PNG or JPEG");
        }
        BufferedImage img;
        try (InputStream in = Files.newInputStream(image)) {
            img = ImageIO.read(in);
        } catch (IOException e) {
            throw new MapException("cannot read map image " + image + ": " + e.getMessage(), e);
        }
        if (img == null) {
            throw new MapException("map image " + image + " is not a readable PNG or JPEG");
        }
        MapDefinition d;
        try {
            d = new MapDefinition(
                    id,
                    name,
                    "imported from " + image.getFileName(),
                    id + ext,
                    img.getWidth(),
                    img.getHeight(),
                    transform,
                    anchor,
                    controlPoints,
                    List.of());
        } catch (IllegalArgumentException e) {
            throw new MapException(e.getMessage(), e);
        }
        try {
            Files.createDirectories(userDir);
            Files.copy(image, userDir.resolve(d.imageFile()), StandardCopyOption.REPLACE_EXISTING);
        } catch (IOException e) {
            throw new MapException("cannot copy map image into " + userDir + ": " + e.getMessage(), e);
        }
        save(d);
        return new GeoMap(d, img, false);
    }

    /** Writes (or rewrites) a user map's sidecar, e.g. after re-fitting its control points. */
    public void save(MapDefinition d) throws MapException {
        if (userDir == null) {
            throw new MapException("no user map directory configured");
        }
        Path target = userDir.resolve(d.id() + MapSidecar.SUFFIX);
        Path tmp = userDir.resolve(d.id() + MapSidecar.SUFFIX + ".tmp");
        try {
            Files.createDirectories(userDir);
            try (OutputStream out = Files.newOutputStream(tmp)) {
                MapSidecar.write(d, out);
            }
            // atomic so a crash never leaves a half-written sidecar
            Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
        } catch (IOException e) {
            throw new MapException("cannot write map sidecar " + target + ": " + e.getMessage(), e);
        }
    }

    private List<Path> userSidecars() {
        List<Path> out = new ArrayList<>();
        if (userDir == null || !Files.isDirectory(userDir)) {
            return out;
        }
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(userDir, "*" + MapSidecar.SUFFIX)) {
            ds.forEach(out::add);
        } catch (IOException e) {
            return out;
        }
        out.sort(null);
        return out;
    }

    static MapDefinition readSidecar(Path p) throws MapException {
        if (!Files.isRegularFile(p)) {
            throw new MapException("map sidecar " + p + " does not exist");
        }
        try (InputStream in = Files.newInputStream(p)) {
            return MapSidecar.read(in, p.toString());
        } catch (IOException e) {
            if (e instanceof MapException m) {
                throw m;
            }
            throw new MapException("cannot read map sidecar " + p + ": " + e.getMessage(), e);
        }
    }

    private static MapDefinition bundledDefinition(String id) throws MapException {
        String name = BUNDLED_DIR + id + MapSidecar.SUFFIX;
        return MapSidecar.read(new ByteArrayInputStream(resource(name, "sidecar of bundled map " + id)), name);
    }

    private static byte[] resource(String name, String what) throws MapException {
        try (InputStream in = MapLibrary.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new MapException(what + " (" + name + ") is missing from the classpath");
            }
            return in.readAllBytes();
        } catch (MapException e) {
            throw e;
        } catch (IOException e) {
            throw new MapException("cannot read " + what + ": " + e.getMessage(), e);
        }
    }

    private static BufferedImage decode(InputStream in, MapDefinition d, String where) throws MapException {
        BufferedImage img;
        try {
            img = ImageIO.read(in);
        } catch (IOException e) {
            throw new MapException("map image " + where + " is corrupt: " + e.getMessage(), e);
        }
        if (img == null) {
            throw new MapException("map image " + where + " is not a readable PNG or JPEG");
        }
        if (img.getWidth() != d.imageWidth() || img.getHeight() != d.imageHeight()) {
            throw new MapException("map image " + where + " is " + img.getWidth() + "x" + img.getHeight()
                    + " px but its sidecar was made for " + d.imageWidth() + "x" + d.imageHeight() + " px");
        }
        return img;
    }
}
