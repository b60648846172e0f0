package org.netconsole.app.report;

import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.HashMap;
import java.util.Map;
import java.util.Optional;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.reassembly.SessionKey;

/**
 * The wall-clock start of a session read from a recording, as the GUI's model finds it: the session
 * header's start on the network's global clock moved by that clock's offset from the PC's (the median
 * over the NetMotes of their latest TELEMETRY: arrival time minus {@code globalTimeMs}); without
 * either, the arrival of the session's first line. A raw capture carries no arrival times: then
 * neither is known. One thread at a time.
 */
public final class SessionClock {
    private final Map<Integer, Long> offsetByNode = new HashMap<>();
    private final Map<SessionKey, Long> firstArrival = new HashMap<>();

    /** A start and what it was read from, in words. */
    public record Start(Instant time, String basis) {}

    public void accept(ReceivedPacket p) {
        if (p.timeMicros() <= 0) {
            return;
        }
        if (p.message() instanceof Message.Telemetry t) {
            offsetByNode.put(t.node(), p.timeMicros() - t.globalTimeMs() * 1000);
        } else if (p.message() instanceof Message.Exfil e) {
            firstArrival.merge(new SessionKey(e.navmote(), e.session()), p.timeMicros(), Math::min);
        }
    }

    /** The start of {@code key}, or empty when the recording carries no arrival times. */
    public Optional<Start> start(SessionKey key, Optional<Line.Header> header) {
        long[] offsets = offsetByNode.values().stream()
                .mapToLong(Long::longValue)
                .sorted()
                .toArray();
        if (header.isPresent() && offsets.length > 0) {
            long micros = header.get().sessionStartGlobalMs() * 1000 + offsets[offsets.length / 2];
            return Optional.of(new Start(
                    Instant.EPOCH.plus(micros, ChronoUnit.MICROS),
                    "session header on the network clock, offset from telemetry"));
        }
        Long first = firstArrival.get(key);
        return first == null
                ? Optional.empty()
                : Optional.of(new Start(Instant.EPOCH.plus(first, ChronoUnit.MICROS), "arrival of its first line"));
    }
}
