package org.netconsole.link.heard;

/**
 * What the listener last heard a NetMote doing; immutable.
 *
 * @param id             SerialID (id = 100*col + row)
 * @param lastActivity   a short phrase, e.g. "stored line 412 of 0x8001/2"
 * @param lastHeardMicros data time of that packet (0 when the input carries no time)
 * @param lastOffset     stream offset of that packet
 * @param rfPower        last known CC1000 PA_POW value (TELEMETRY or an acknowledged SET_RF_POWER), or -1
 * @param packets        packets heard that speak for this NetMote
 * @param linesStored    distinct NavMote lines it was heard acknowledging (all sessions)
 * @param xDm            position from its last TELEMETRY (decimetres east), or Integer.MIN_VALUE
 * @param yDm            position from its last TELEMETRY (decimetres north), or Integer.MIN_VALUE
 */
public record NetMoteActivity(
        int id,
        String lastActivity,
        long lastHeardMicros,
        long lastOffset,
        int rfPower,
        long packets,
        long linesStored,
        int xDm,
        int yDm) {
    public static final int NO_POSITION = Integer.MIN_VALUE;

    public int col() {
        return id / 100;
    }

    public int row() {
        return id % 100;
    }

    public boolean hasTelemetryPosition() {
        return xDm != NO_POSITION;
    }
}
