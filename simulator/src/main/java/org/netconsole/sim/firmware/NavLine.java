package org.netconsole.sim.firmware;

import org.netconsole.core.msg.Line;

/**
 * A line as the NavMote recorded it.
 *
 * @param index    position in the session (0 = header), not wrapped
 * @param createdS session time the line was written to flash (the extremum is known one sample late)
 */
public record NavLine(int index, Line line, double createdS) {
    /** lineSeq as sent on the air: the index modulo 65536 (PROTOCOL.md section 5). */
    public int lineSeq() {
        return index & 0xFFFF;
    }
}
