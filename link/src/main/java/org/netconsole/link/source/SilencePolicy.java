package org.netconsole.link.source;

import java.time.Duration;

/**
 * When a SerialForwarder upstream that sends nothing is taken for dead. TCP keepalive notices a
 * vanished host after hours; a RelayMote's telemetry comes every few seconds. So the source learns
 * the gaps between packets and calls the link silent after {@code factor} times the longest recent
 * gap, never sooner than {@code floor}; before it has learnt ({@code learnAfter} gaps) it waits
 * {@code unlearned}. A link that stays silent after a reconnect waits twice as long the next time,
 * up to {@code ceiling}, so a quiet network is not reconnected every minute.
 */
public record SilencePolicy(Duration floor, double factor, int learnAfter, Duration unlearned, Duration ceiling) {
    /** 30 s at least, 4 times the longest of the last gaps, 2 min until 8 gaps are known, at most 10 min. */
    public static final SilencePolicy DEFAULT =
            new SilencePolicy(Duration.ofSeconds(30), 4, 8, Duration.ofMinutes(2), Duration.ofMinutes(10));

    public SilencePolicy {
        if (floor.isNegative()
                || floor.isZero()
                || factor < 1
                || learnAfter < 1
                || unlearned.compareTo(floor) < 0
                || ceiling.compareTo(unlearned) < 0) {
            throw new IllegalArgumentException(
                    "silence limits must be positive, factor >= 1, floor <= unlearned <= ceiling");
        }
    }

    /**
     * How long a silence may last.
     *
     * @param longestGapNanos the longest of the recent gaps between packets
     * @param gaps            how many gaps have been seen
     * @param silentReconnects reconnects for silence since the last packet
     */
    long limitNanos(long longestGapNanos, int gaps, int silentReconnects) {
        long base =
                gaps < learnAfter ? unlearned.toNanos() : Math.max(floor.toNanos(), (long) (factor * longestGapNanos));
        long limit = base << Math.min(silentReconnects, 20);
        return Math.min(Math.max(base, limit), Math.max(base, ceiling.toNanos()));
    }
}
