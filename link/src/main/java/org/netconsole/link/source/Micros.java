package org.netconsole.link.source;

import java.time.Clock;
import java.time.Instant;

/** Wall-clock time in microseconds since the epoch, the unit ByteSink timestamps use. */
final class Micros {
    private Micros() {}

    static long now(Clock clock) {
        Instant t = clock.instant();
        return t.getEpochSecond() * 1_000_000L + t.getNano() / 1_000;
    }
}
