package org.netconsole.listener.control;

import java.util.List;
import org.netconsole.core.msg.Message;

/**
 * How one CONTROL ended; immutable.
 *
 * @param request   what was sent
 * @param seq       the CONTROL seq
 * @param linkAcked the base station acknowledged the packet-with-ack frame
 * @param attempts  frames written (packet-with-ack retries included, across CONTROL resends)
 * @param acks      CONTROL_ACKs received for this seq, in arrival order
 * @param error     why it failed, or null
 */
public record ControlOutcome(
        ControlRequest request, int seq, boolean linkAcked, int attempts, List<Message.ControlAck> acks, String error) {
    public ControlOutcome {
        acks = List.copyOf(acks);
    }

    /** A unicast is done when its target answered ok; a broadcast when anyone answered and no one refused. */
    public boolean ok() {
        if (acks.isEmpty()) {
            return false;
        }
        if (acks.stream().anyMatch(a -> a.status() != Message.ControlAck.OK)) {
            return false;
        }
        return request.isBroadcast() || acks.stream().anyMatch(a -> a.node() == request.target());
    }

    public static String status(int status) {
        return switch (status) {
            case Message.ControlAck.OK -> "ok";
            case Message.ControlAck.UNKNOWN_COMMAND -> "unknown command";
            case Message.ControlAck.BAD_ARGUMENT -> "bad argument";
            default -> "status " + status;
        };
    }
}
