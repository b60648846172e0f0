package org.netconsole.core.reassembly;

/** One tracking session of one NavMote: the unit lines are reassembled into. */
public record SessionKey(int navmote, int session) implements Comparable<SessionKey> {
    public SessionKey {
        if (navmote < 0 || navmote > 0xFFFF || session < 0 || session > 0xFF) {
            throw new IllegalArgumentException("bad session key " + navmote + "/" + session);
        }
    }

    /** File-name friendly form, e.g. {@code 8001-3} (navmote in hex as in PROTOCOL.md addresses). */
    public String label() {
        return String.format("%04x-%d", navmote, session);
    }

    // written out, as the record's own would compute them: its generated ones link an ObjectMethods call site on
    // first use, milliseconds at the start of every reading (the reassembler's map of sessions)
    @Override
    public boolean equals(Object o) {
        return o instanceof SessionKey k && k.navmote == navmote && k.session == session;
    }

    @Override
    public int hashCode() {
        return 31 * navmote + session;
    }

    @Override
    public int compareTo(SessionKey o) {
        return navmote != o.navmote ? Integer.compare(navmote, o.navmote) : Integer.compare(session, o.session);
    }
}
