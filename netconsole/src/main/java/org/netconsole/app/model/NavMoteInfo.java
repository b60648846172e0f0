package org.netconsole.app.model;

import java.util.List;

/**
 * A NavMote and the NetMotes that heard it in their latest telemetry; immutable.
 *
 * @param id              its address (bit 15 set)
 * @param heardBy         the NetMotes whose latest TELEMETRY lists it, with the link quality; when stale,
 *                        the NetMotes that heard it last (where it was last seen)
 * @param lastHeardMicros data time it was last reported or sent anything that reached the PC
 * @param stale           no backbone node currently reports hearing it
 */
public record NavMoteInfo(int id, List<Sighting> heardBy, long lastHeardMicros, boolean stale) {

    public NavMoteInfo {
        heardBy = List.copyOf(heardBy);
    }

    /** NetMote {@code netmote} heard this NavMote with {@code quality} (0..255) at {@code timeMicros}. */
    public record Sighting(int netmote, int quality, long timeMicros) {}
}
