package org.netconsole.sim.network;

/**
 * One line in a NetMote's EEPROM: which line (its index in the session), the 16 bytes as stored
 * (they differ from the NavMote's after EEPROM corruption) and when it was stored.
 */
public record StoredLine(int index, byte[] bytes, double storedT) {
    public StoredLine {
        bytes = bytes.clone();
    }

    @Override
    public byte[] bytes() {
        return bytes.clone();
    }
}
