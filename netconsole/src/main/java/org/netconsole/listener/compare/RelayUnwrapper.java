package org.netconsole.listener.compare;

import java.util.List;
import java.util.Map;
import org.netconsole.core.msg.Message;
import org.netconsole.core.reassembly.SessionKey;

/**
 * Groups what reached the RelayMote by (navmote, session) and unwraps every copy's 16-bit lineSeq,
 * counting identical copies as they arrive (memory in proportion to the distinct lines, not the
 * copies). Implemented over dr-core's reassembly, so the compare and `process` agree on which line
 * is which. Fed on one thread.
 */
public interface RelayUnwrapper {

    /** One EXFIL as it arrived, with the offset of its frame. */
    void add(Message.Exfil exfil, long offset);

    /** EXFIL copies added so far. */
    long copies();

    /** Per session, the distinct copies with their unwrapped lineSeq, in order of first arrival. */
    Map<SessionKey, List<RelayCopy>> finish();
}
