package org.netconsole.app;

import java.io.IOException;
import java.io.InputStream;
import java.util.Properties;

/** The software's own version (the Maven project version, filtered into a resource at build time). */
public final class Version {
    private Version() {}

    /** For example "0.1.0-SNAPSHOT"; "unknown" when the classes were not built by Maven. */
    public static String number() {
        try (InputStream in = Version.class.getResourceAsStream("version.properties")) {
            if (in == null) {
                return "unknown";
            }
            Properties p = new Properties();
            p.load(in);
            String v = p.getProperty("version", "unknown");
            return v.startsWith("${") ? "unknown" : v;
        } catch (IOException e) {
            return "unknown";
        }
    }

    /** "NetConsole 0.1.0-SNAPSHOT (Java 17.0.15)". */
    public static String describe() {
        return "NetConsole " + number() + " (Java " + System.getProperty("java.version") + ")";
    }
}
