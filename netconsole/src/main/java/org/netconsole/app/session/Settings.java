package org.netconsole.app.session;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.PropertyNamingStrategies;
import com.fasterxml.jackson.databind.json.JsonMapper;
import java.nio.file.Path;
import java.time.Instant;
import java.util.EnumMap;
import java.util.Map;
import java.util.Optional;
import java.util.prefs.BackingStoreException;
import java.util.prefs.Preferences;

/**
 * Settings that persist between runs (java.util.prefs): last source, baud, map, theme, window
 * layout, export folder, the knobs the operator set per capture. Tests pass their own preferences node. No Swing;
 * any one thread at a time (the EDT in the GUI). Values with parts (the layout, the saved knobs) are JSON
 * objects with named fields (docs/GUI.md, "Settings"); the positional text of older versions is read once and
 * stored again as JSON.
 */
public final class Settings {
    public static final int DEFAULT_BAUD = 57600;
    private static final ObjectMapper JSON = JsonMapper.builder()
            .propertyNamingStrategy(PropertyNamingStrategies.SNAKE_CASE)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES) // a newer version's extra fields
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .build();

    private final Preferences prefs;

    public Settings(Preferences prefs) {
        this.prefs = prefs;
    }

    public static Settings user() {
        return new Settings(Preferences.userRoot().node("org/netconsole/gui"));
    }

    public String lastSource() {
        return prefs.get("source", "");
    }

    public void setLastSource(String s) {
        prefs.put("source", s);
    }

    public int baud() {
        return prefs.getInt("baud", DEFAULT_BAUD);
    }

    public void setBaud(int b) {
        prefs.putInt("baud", b);
    }

    public String map() {
        return prefs.get("map", "");
    }

    public void setMap(String m) {
        prefs.put("map", m);
    }

    public boolean dark() {
        return prefs.getBoolean("dark", false);
    }

    public void setDark(boolean d) {
        prefs.putBoolean("dark", d);
    }

    public Path recordingBase() {
        String def = Path.of(System.getProperty("user.home"), "netconsole").toString();
        return Path.of(prefs.get("recordingBase", def));
    }

    public void setRecordingBase(Path p) {
        prefs.put("recordingBase", p.toString());
    }

    /** The folder exports were last written to, or null. */
    public Path exportFolder() {
        String v = prefs.get("exportFolder", "");
        return v.isEmpty() ? null : Path.of(v);
    }

    public void setExportFolder(Path p) {
        prefs.put("exportFolder", p == null ? "" : p.toString());
    }

    /** Where the window was and where its left divider sat. */
    public record Layout(int x, int y, int width, int height, int leftDivider) {}

    /** The saved window layout, or empty when never saved (or damaged). */
    public Optional<Layout> layout() {
        String v = prefs.get("layout", "");
        if (v.isEmpty()) {
            return Optional.empty();
        }
        if (!v.startsWith("{")) {
            return migrate(legacyLayout(v), this::setLayout);
        }
        return read(v, Layout.class);
    }

    public void setLayout(Layout l) {
        prefs.put("layout", write(l));
    }

    /** How a capture's saved knobs are stored: the knobs by name, the loop closure, when. */
    record StoredKnobs(String saved, Map<Knobs.Knob, Double> knobs, boolean loopClosed) {}

    /**
     * The knobs the operator set for the capture {@code id}, or null. Entries are keyed by the capture's
     * identity, so another capture of the same NavMote session number never inherits them.
     */
    public SessionIdentity.Saved savedKnobs(SessionIdentity id) {
        Preferences node = prefs.node("savedKnobs");
        String v = node.get(id.storageKey(), null);
        if (v == null) {
            return null;
        }
        Optional<StoredKnobs> k = v.startsWith("{")
                ? read(v, StoredKnobs.class)
                : migrate(legacyKnobs(v), s -> node.put(id.storageKey(), write(s)));
        try {
            return k.filter(s -> s.saved() != null
                            && s.knobs() != null
                            && !s.knobs().containsKey(null)
                            && !s.knobs().containsValue(null))
                    .map(s -> new SessionIdentity.Saved(s.knobs(), s.loopClosed(), Instant.parse(s.saved())))
                    .orElse(null);
        } catch (java.time.format.DateTimeParseException e) {
            return null; // a hand-edited time: the computed values are used
        }
    }

    /** Remembers the operator's knobs for {@code id}; null forgets them (nothing differs from the computed values). */
    public void saveKnobs(SessionIdentity id, SessionIdentity.Saved s) {
        Preferences node = prefs.node("savedKnobs");
        if (s == null) {
            node.remove(id.storageKey());
            return;
        }
        node.put(id.storageKey(), write(new StoredKnobs(s.savedAt().toString(), s.values(), s.loopClosed())));
    }

    /** A value written before settings were JSON, read once and stored again as JSON. */
    private static <T> Optional<T> migrate(Optional<T> legacy, java.util.function.Consumer<T> store) {
        legacy.ifPresent(store);
        return legacy;
    }

    /** The old positional layout "x,y,w,h,left". */
    private static Optional<Layout> legacyLayout(String v) {
        String[] p = v.split(",");
        try {
            return p.length != 5
                    ? Optional.empty()
                    : Optional.of(new Layout(
                            Integer.parseInt(p[0]),
                            Integer.parseInt(p[1]),
                            Integer.parseInt(p[2]),
                            Integer.parseInt(p[3]),
                            Integer.parseInt(p[4])));
        } catch (NumberFormatException e) {
            return Optional.empty();
        }
    }

    /** The old "saved=INSTANT;K=0.54;ROTATION=1.25;loop=closed". */
    private static Optional<StoredKnobs> legacyKnobs(String v) {
        Map<Knobs.Knob, Double> values = new EnumMap<>(Knobs.Knob.class);
        Instant at = null;
        boolean closed = false;
        try {
            for (String field : v.split(";")) {
                int eq = field.indexOf('=');
                String name = field.substring(0, eq);
                String value = field.substring(eq + 1);
                switch (name) {
                    case "saved" -> at = Instant.parse(value);
                    case "loop" -> closed = value.equals("closed");
                    default -> values.put(Knobs.Knob.valueOf(name), Double.parseDouble(value));
                }
            }
        } catch (RuntimeException e) {
            return Optional.empty(); // a hand-edited value: the computed values are used
        }
        return at == null ? Optional.empty() : Optional.of(new StoredKnobs(at.toString(), values, closed));
    }

    private static <T> Optional<T> read(String json, Class<T> type) {
        try {
            return Optional.ofNullable(JSON.readValue(json, type));
        } catch (JsonProcessingException e) {
            return Optional.empty(); // a hand-edited value: the defaults are used
        }
    }

    private static String write(Object value) {
        try {
            return JSON.writeValueAsString(value);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("settings records always serialise", e);
        }
    }

    public void flush() {
        try {
            prefs.flush();
        } catch (BackingStoreException e) {
            // settings are a convenience; a read-only home must not stop the console
        }
    }
}
