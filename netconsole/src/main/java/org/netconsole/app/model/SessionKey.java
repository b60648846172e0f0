package org.netconsole.app.model;

/** A NavMote tracking session: the NavMote's address and its session number. */
public record SessionKey(int navmote, int session) implements Comparable<SessionKey> {
    @Override
    public int compareTo(SessionKey o) {
        return navmote != o.navmote ? Integer.compare(navmote, o.navmote) : Integer.compare(session, o.session);
    }

    @Override
    public String toString() {
        return PacketSummaries.id(navmote) + " session " + session;
    }
}
