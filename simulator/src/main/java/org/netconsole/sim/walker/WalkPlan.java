package org.netconsole.sim.walker;

import java.util.Comparator;
import java.util.List;
import org.netconsole.sim.site.Path;

/**
 * What the subject does: walk {@code path} from its start, standing still at the stops, at the
 * paces given. The first {@code calibrationEndS} metres of the path are the calibration walk
 * (a small circle), bracketed by 'E' lines; a stop must follow it.
 *
 * @param initialStandS standing still before the first step (the NavMote is switched on)
 * @param finalStandS   standing still after the last step (the session keeps recording)
 */
public record WalkPlan(
        Path path,
        List<Stop> stops,
        List<PaceChange> paces,
        double initialStandS,
        double finalStandS,
        double calibrationEndS) {

    /** Stand still for {@code durationS} when reaching arc length {@code atS} (a door, a look around). */
    public record Stop(double atS, double durationS, String reason) {
        public Stop {
            if (!(durationS > 0)) {
                throw new IllegalArgumentException("stop duration must be positive");
            }
        }
    }

    /**
     * From arc length {@code fromS} on, walk at {@code pace} (1 = normal; the speed factor: step
     * length and cadence each scale with sqrt(pace), keeping the walk ratio constant).
     */
    public record PaceChange(double fromS, double pace) {
        public PaceChange {
            if (!(pace >= 0.4 && pace <= 2.0)) {
                throw new IllegalArgumentException("pace " + pace + " outside 0.4..2.0");
            }
        }
    }

    public WalkPlan {
        stops = stops.stream().sorted(Comparator.comparingDouble(Stop::atS)).toList();
        paces = paces.stream()
                .sorted(Comparator.comparingDouble(PaceChange::fromS))
                .toList();
        for (Stop s : stops) {
            if (s.atS() <= 0 || s.atS() >= path.length()) {
                throw new IllegalArgumentException("stop at " + s.atS() + " m is not inside the path");
            }
        }
        if (calibrationEndS > 0 && stops.stream().noneMatch(s -> Math.abs(s.atS() - calibrationEndS) < 1e-6)) {
            throw new IllegalArgumentException("the calibration walk must end with a stop");
        }
    }

    public double paceAt(double s) {
        double p = 1.0;
        for (PaceChange c : paces) {
            if (c.fromS() <= s) {
                p = c.pace();
            }
        }
        return p;
    }
}
