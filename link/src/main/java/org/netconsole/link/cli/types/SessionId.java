package org.netconsole.link.cli.types;

import java.util.Locale;
import org.netconsole.core.reassembly.SessionKey;

/**
 * "NAVMOTE-SESSION" (--session): one session of one NavMote as process names its files, "8001-1"
 * (NavMote in hexadecimal, with or without 0x; session 0..255 in decimal).
 */
public record SessionId(int navmote, int session) {
    public SessionId {
        new SessionKey(navmote, session); // same ranges
    }

    public boolean matches(SessionKey key) {
        return key.navmote() == navmote && key.session() == session;
    }

    public static SessionId parse(String text) {
        String t = text.strip();
        int dash = t.lastIndexOf('-');
        if (dash > 0) {
            String n = t.substring(0, dash).strip();
            if (n.regionMatches(true, 0, "0x", 0, 2)) {
                n = n.substring(2);
            }
            try {
                int navmote = Integer.parseInt(n, 16);
                int session = Integer.parseInt(t.substring(dash + 1).strip());
                if (navmote >= 0 && navmote <= 0xFFFF && session >= 0 && session <= 0xFF) {
                    return new SessionId(navmote, session);
                }
            } catch (NumberFormatException e) {
                // the message below says what is expected
            }
        }
        throw new IllegalArgumentException("expected NAVMOTE-SESSION as in process's file names (NavMote in hex,"
                + " session 0..255), e.g. 8001-1, not '" + t + "'");
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%04x-%d", navmote, session);
    }

    public static final class Converter extends ParsingConverter<SessionId> {
        @Override
        protected SessionId parse(String text) {
            return SessionId.parse(text);
        }
    }
}
