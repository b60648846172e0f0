package org.netconsole.core.step;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * Step detection (ALGORITHM.md section 2, paper eq. 7 and its three rules) over candidate
 * extrema in time order. See {@link DetectorSettings} for how the thresholds adapt. Pure function.
 *
 * <p>Passes over one shared {@link Candidates} state, in order: rules (a)-(c) ({@link Rules}); the turn bridge
 * ({@link TurnBridge}) and the bout ends ({@link BoutEnds}), which take the short, low-swing steps of a turn and
 * of a bout's start and end that rule (a) rejected; pairing into steps and the closing step of each bout; the
 * bout edges ({@link BoutEdges}), which drop what real gait shows is standing; the bumps of a very slow walk that the
 * lateral sway shows are more than two to a stride ({@link SwayStride}); the strides rules (a)-(c) read as one
 * half step ({@link StrideSteps}); and the steps the lateral sway shows were missed inside a walk ({@link SwaySteps})
 * (docs/DEAD_RECKONING.md section 2).
 */
public final class StepDetector {
    /**
     * The body settling after a bout's closing step swings under this share of the walking median peak to peak, and
     * under {@link #SETTLE_MAX_MS2} (real lower backs: 10-36 mg; BoutEdges' bounds, for gap compensation's edges).
     */
    public static final double SETTLE_SWING = BoutEdges.SETTLE_SWING;

    /** The most the body settling swings peak to peak, m/s^2, whatever the walking median. */
    public static final double SETTLE_MAX_MS2 = BoutEdges.SETTLE_MAX;

    private final DetectorSettings settings;

    public StepDetector(DetectorSettings settings) {
        this.settings = settings;
    }

    public DetectedSteps detect(List<Extremum> candidates, double sampleRateHz) {
        Candidates s = new Candidates(candidates, settings, sampleRateHz);
        Rules.apply(s);
        if (settings.turnMaxS() > 0) {
            TurnBridge.apply(s);
        }
        if (settings.endMaxSteps() > 0) {
            BoutEnds.extend(s);
        }
        List<StepPair> paired = s.pairs(true);
        if (BoutEnds.close(s, paired)) {
            paired.sort(Comparator.comparingInt(st -> s.tick(st.max())));
        }
        paired = SwayStride.thin(s, paired); // before the edges: they judge by the walk's period
        paired = BoutEdges.trim(s, paired, s.bouts(paired));
        paired = StrideSteps.fill(s, paired); // the strides read as one half step
        paired = SwaySteps.fill(
                s, paired, s.bouts(paired)); // after the edges: its small steps must not move their medians
        return result(s, paired);
    }

    private static DetectedSteps result(Candidates s, List<StepPair> paired) {
        ExtremumColumns.Builder pairs = new ExtremumColumns.Builder(2 * paired.size()); // a day's walk: 350,000 steps
        // both loops over CHUNK items a call: compiled by invocation, not interpreted until their OSR compile
        for (int k = 0; k < paired.size(); k += CHUNK) {
            addPairs(s, paired, k, Math.min(paired.size(), k + CHUNK), pairs);
        }
        long[] rejected = new long[RejectReason.values().length];
        List<Extremum> orphans = new ArrayList<>();
        for (int i = 0; i < s.size(); i += CHUNK) {
            tally(s, i, Math.min(s.size(), i + CHUNK), rejected, orphans);
        }
        Map<RejectReason, Long> byReason = new EnumMap<>(RejectReason.class);
        for (RejectReason r : RejectReason.values()) {
            byReason.put(r, rejected[r.ordinal()]);
        }
        orphans.sort(Comparator.comparingInt(Extremum::tick));
        ExtremumColumns both = pairs.build();
        return new DetectedSteps(both.everyOther(0), both.everyOther(1), s.size(), byReason, orphans);
    }

    private static final int CHUNK = 64;

    /** Pairs from..to-1's maximum and minimum appended to {@code b}. */
    private static void addPairs(Candidates s, List<StepPair> paired, int from, int to, ExtremumColumns.Builder b) {
        for (int k = from; k < to; k++) {
            StepPair st = paired.get(k);
            s.addTo(b, st.max());
            s.addTo(b, st.min());
        }
    }

    /** Candidates from..to-1's rejections counted by reason, the orphans among them added. */
    private static void tally(Candidates s, int from, int to, long[] rejected, List<Extremum> orphans) {
        for (int i = from; i < to; i++) {
            RejectReason r = s.reason[i];
            if (r != null) {
                rejected[r.ordinal()]++;
            }
            if (r == RejectReason.UNPAIRED || (s.orphan[i] && r != null)) {
                orphans.add(s.at(i));
            }
        }
    }
}
