package org.netconsole.link.source;

import java.time.Duration;

/**
 * How long a source waits between attempts to get its link back: {@code first}, doubling up to
 * {@code max}. The default (250 ms to 2 s) retries often enough to catch a USB adapter that
 * re-enumerates in about a second, without spinning on a port that stays away.
 */
public record ReconnectPolicy(Duration first, Duration max) {
    public static final ReconnectPolicy DEFAULT = new ReconnectPolicy(Duration.ofMillis(250), Duration.ofSeconds(2));

    public ReconnectPolicy {
        if (first.isNegative() || first.isZero() || max.compareTo(first) < 0) {
            throw new IllegalArgumentException("reconnect delays must be positive with max >= first");
        }
    }

    /** The delay before attempt {@code n} (0-based) of one outage. */
    public Duration delay(int attempt) {
        Duration d = first;
        for (int i = 0; i < attempt && d.compareTo(max) < 0; i++) {
            d = d.multipliedBy(2);
        }
        return d.compareTo(max) > 0 ? max : d;
    }
}
