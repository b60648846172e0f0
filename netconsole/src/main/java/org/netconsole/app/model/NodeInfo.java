package org.netconsole.app.model;

import java.util.List;
import org.netconsole.core.msg.Message;

/**
 * What the console knows about one backbone node (RelayMote or NetMote); immutable.
 *
 * @param id              SerialID (0 = RelayMote)
 * @param telemetry       the latest TELEMETRY from it, or null if it was only named by others
 * @param lastHeardMicros data time of its latest own packet, or -1 if never heard directly
 * @param telemetryCount  TELEMETRY packets from it
 * @param packetCount     packets that speak for it (telemetry, EXFIL it originated, acks)
 * @param intervalMicros  median gap between its telemetry packets, or -1 with fewer than two
 * @param stale           not heard for longer than {@link NetworkModel#STALE_INTERVALS} telemetry intervals
 */
public record NodeInfo(
        int id,
        Message.Telemetry telemetry,
        long lastHeardMicros,
        long telemetryCount,
        long packetCount,
        long intervalMicros,
        boolean stale) {

    /** Deployment grid cell from the SerialID (PROTOCOL.md section 3: id = 100*col + row). */
    public int gridCol() {
        return id / 100;
    }

    public int gridRow() {
        return id % 100;
    }

    public boolean isRelay() {
        return id == 0;
    }

    public boolean hasTelemetry() {
        return telemetry != null;
    }

    /** Parent SerialID, or -1 when unknown or none. */
    public int parent() {
        return telemetry != null && telemetry.hasParent() ? telemetry.parent() : -1;
    }

    public int hops() {
        return telemetry != null ? telemetry.hops() : isRelay() ? 0 : -1;
    }

    public List<Message.Neighbour> neighbours() {
        return telemetry != null ? telemetry.neighbours() : List.of();
    }
}
