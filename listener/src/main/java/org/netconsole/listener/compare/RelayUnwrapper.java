package org.netconsole.listener.compare;

import java.util.List;
import java.util.Map;
import org.netconsole.core.reassembly.SessionKey;
import org.netconsole.core.msg.Message;

/**
 * Groups what reached the RelayMote by (navmote, session) and unwraps every copy's 16-bit lineSeq.
 * Implemented over dr-core's reassembly, so the compare and `process` agree on which line is which.
 */
public interface RelayUnwrapper {

    /** One EXFIL as it arrived: the message and the offset of its frame. */
    record Arrival(Message.Exfil exfil, long offset) {
    }

    /** Every arrival, grouped by session, each copy with its unwrapped lineSeq; arrival order kept. */
    Map<SessionKey, List<RelayCopy>> unwrap(List<Arrival> arrivals);
}
