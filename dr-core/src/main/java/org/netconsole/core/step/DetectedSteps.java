package org.netconsole.core.step;

import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * Result of step detection: steps in time order, each a maximum and the minimum that follows it.
 *
 * @param maxima     the step's maximum, one per step
 * @param minima     the step's minimum, one per step
 * @param candidates candidate extrema examined
 * @param rejected   candidates that did not become part of a step, by reason
 * @param orphans    walking extrema that are not half of a step, in time order: left
 *                   {@link RejectReason#UNPAIRED}, or dropped by rule (b)/(c) while reaching half the
 *                   bout's typical excursion. Mostly extrema whose partner line was lost, so gap
 *                   compensation can see that the subject walked there
 */
public record DetectedSteps(
        List<Extremum> maxima,
        List<Extremum> minima,
        long candidates,
        Map<RejectReason, Long> rejected,
        List<Extremum> orphans) {
    public DetectedSteps(
            List<Extremum> maxima, List<Extremum> minima, long candidates, Map<RejectReason, Long> rejected) {
        this(maxima, minima, candidates, rejected, List.of());
    }

    public DetectedSteps {
        maxima = ExtremumColumns.copyOf(maxima); // immutable, and compact: a day's walk has 350,000 steps
        minima = ExtremumColumns.copyOf(minima);
        orphans = ExtremumColumns.copyOf(orphans);
        EnumMap<RejectReason, Long> r = new EnumMap<>(RejectReason.class);
        for (RejectReason why : RejectReason.values()) {
            r.put(why, rejected.getOrDefault(why, 0L));
        }
        rejected = java.util.Collections.unmodifiableMap(r);
        if (maxima.size() != minima.size()) {
            throw new IllegalArgumentException("maxima and minima differ in count");
        }
    }

    public int count() {
        return maxima.size();
    }

    public long rejectedTotal() {
        return rejected.values().stream().mapToLong(Long::longValue).sum();
    }
}
