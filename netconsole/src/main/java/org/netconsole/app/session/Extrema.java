package org.netconsole.app.session;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.reassembly.SessionLines;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.step.ExtremumExtractor;

/**
 * Every candidate extremum the NavMote reported for a session (accepted and rejected), in time order,
 * and which of them step detection accepted: what the paper's Figs. 9-10 show. Immutable.
 */
public final class Extrema {
    private final List<Extremum> candidates;
    private final Set<Long> accepted = new HashSet<>();

    private Extrema(List<Extremum> candidates, PreparedSession prepared) {
        this.candidates = List.copyOf(candidates);
        for (int i = 0; i < prepared.steps().count(); i++) {
            accepted.add(key(prepared.steps().maxima().get(i)));
            accepted.add(key(prepared.steps().minima().get(i)));
        }
    }

    /** The extrema of the lines {@code prepared} was prepared from. */
    public static Extrema of(PreparedSession prepared) {
        SessionLines lines = prepared.lines();
        return new Extrema(ExtremumExtractor.extract(lines), prepared);
    }

    private static long key(Extremum e) {
        return (long) e.tick() << 1 | (e.max() ? 1 : 0);
    }

    public List<Extremum> candidates() {
        return candidates;
    }

    public boolean isAccepted(Extremum e) {
        return accepted.contains(key(e));
    }
}
