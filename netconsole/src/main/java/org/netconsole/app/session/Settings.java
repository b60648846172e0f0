package org.netconsole.app.session;

import java.nio.file.Path;
import java.util.prefs.BackingStoreException;
import java.util.prefs.Preferences;

/**
 * Settings that persist between runs (java.util.prefs): last source, baud, map, theme, window
 * layout, export folder, the knobs the operator set per capture. Tests pass their own preferences node. No Swing;
 * any one thread at a time (the EDT in the GUI).
 */
public final class Settings {
    public static final int DEFAULT_BAUD = 57600;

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

    /** Window bounds and divider positions as "x,y,w,h,left,right", or "" when never saved. */
    public String layout() {
        return prefs.get("layout", "");
    }

    public void setLayout(String l) {
        prefs.put("layout", l);
    }

    /**
     * The knobs the operator set for the capture {@code id}, or null. Entries are keyed by the capture's
     * identity, so another capture of the same NavMote session number never inherits them.
     */
    public SessionIdentity.Saved savedKnobs(SessionIdentity id) {
        String v = prefs.node("savedKnobs").get(id.storageKey(), null);
        if (v == null) {
            return null;
        }
        java.util.EnumMap<Knobs.Knob, Double> values = new java.util.EnumMap<>(Knobs.Knob.class);
        java.time.Instant at = null;
        boolean closed = false;
        try {
            for (String field : v.split(";")) {
                int eq = field.indexOf('=');
                String name = field.substring(0, eq);
                String value = field.substring(eq + 1);
                switch (name) {
                    case "saved" -> at = java.time.Instant.parse(value);
                    case "loop" -> closed = value.equals("closed");
                    default -> values.put(Knobs.Knob.valueOf(name), Double.parseDouble(value));
                }
            }
        } catch (RuntimeException e) {
            return null; // a hand-edited value: the computed values are used
        }
        return at == null ? null : new SessionIdentity.Saved(values, closed, at);
    }

    /** Remembers the operator's knobs for {@code id}; null forgets them (nothing differs from the computed values). */
    public void saveKnobs(SessionIdentity id, SessionIdentity.Saved s) {
        java.util.prefs.Preferences node = prefs.node("savedKnobs");
        if (s == null) {
            node.remove(id.storageKey());
            return;
        }
        StringBuilder b = new StringBuilder("saved=").append(s.savedAt());
        for (var e : s.values().entrySet()) {
            b.append(';').append(e.getKey().name()).append('=').append(e.getValue());
        }
        node.put(id.storageKey(), b.append(";loop=").append(s.loopClosed() ? "closed" : "open").toString());
    }

    public void flush() {
        try {
            prefs.flush();
        } catch (BackingStoreException e) {
            // settings are a convenience; a read-only home must not stop the console
        }
    }
}
