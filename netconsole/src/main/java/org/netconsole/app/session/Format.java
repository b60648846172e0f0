package org.netconsole.app.session;

import java.time.Instant;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;

/** Numbers with their units, the same way in every view. */
public final class Format {
    private static final DateTimeFormatter CLOCK =
            DateTimeFormatter.ofPattern("HH:mm:ss.SSS").withZone(ZoneId.systemDefault());

    private Format() {}

    public static String bytes(long b) {
        if (b < 1000) {
            return b + " B";
        } else if (b < 1_000_000) {
            return String.format("%.1f kB", b / 1e3);
        }
        return String.format("%.2f MB", b / 1e6);
    }

    public static String clock(long timeMicros) {
        return CLOCK.format(Instant.ofEpochMilli(timeMicros / 1000));
    }

    /** A duration in seconds as "1 h 02 min", "3 min 04 s", "12.3 s". */
    public static String duration(double seconds) {
        if (seconds < 0) {
            return "--";
        } else if (seconds < 60) {
            return String.format("%.1f s", seconds);
        } else if (seconds < 3600) {
            return String.format("%d min %02d s", (long) seconds / 60, (long) seconds % 60);
        }
        return String.format("%d h %02d min", (long) seconds / 3600, (long) seconds % 3600 / 60);
    }

    /** A duration as a clock reads it: "4:05", "1:02:09" (the replay position). */
    public static String clockDuration(double seconds) {
        if (!(seconds >= 0)) {
            return "--:--";
        }
        long s = (long) seconds;
        return s >= 3600
                ? String.format("%d:%02d:%02d", s / 3600, s % 3600 / 60, s % 60)
                : String.format("%d:%02d", s / 60, s % 60);
    }

    /** "12 s ago" relative to the model clock. */
    public static String ago(long thenMicros, long nowMicros) {
        if (thenMicros < 0) {
            return "never";
        }
        return duration(Math.max(0, nowMicros - thenMicros) / 1e6) + " ago";
    }

    public static String percent(double share) {
        return String.format("%.1f %%", 100 * share);
    }

    /** "0x8001 session 3". */
    public static String session(org.netconsole.core.reassembly.SessionKey k) {
        return org.netconsole.link.dump.PacketSummaries.id(k.navmote()) + " session " + k.session();
    }

    public static String metres(double m) {
        return Math.abs(m) >= 1000 ? String.format("%.2f km", m / 1000) : String.format("%.1f m", m);
    }
}
