package org.netconsole.maps.matching;

import org.netconsole.core.trajectory.Trajectory;
import org.netconsole.maps.LocalPoint;

/**
 * A walk after a {@link LoopClosure}, with what the closure removed.
 *
 * @param trajectory the closed walk: same steps at the same times, positions moved by the compass rule;
 *        each step's heading and length are those of the closed step vector (previous closed position to
 *        this one), so positions stay the sum of the steps. Built by a {@link LoopClosureBuffer}: its
 *        arrays are that buffer's and valid until its next {@code close}
 * @param openEnd where the walk was at the end of the span before closing (for the whole walk: its
 *        reconstructed end), local metres
 * @param misclosure the gap removed: position at the end of the span minus at its start, before closing
 * @param spanM distance walked over the span before closing, metres
 */
public record ClosedWalk(Trajectory trajectory, LocalPoint openEnd, LocalPoint misclosure, double spanM) {

    public double misclosureM() {
        return Math.hypot(misclosure.east(), misclosure.north());
    }

    /** The misclosure as a share of the distance walked, per cent (0 for a span without distance). */
    public double misclosurePct() {
        return spanM > 0 ? 100 * misclosureM() / spanM : 0;
    }
}
