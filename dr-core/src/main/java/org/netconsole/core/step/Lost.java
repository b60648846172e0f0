package org.netconsole.core.step;

/**
 * Where extremum lines were lost ({@link Candidates#lineBreaks}), for the chains: a chain of maxima may cross a lost
 * minimum to a maximum of walking strength (its swing cannot be measured against a minimum that never arrived, and
 * standing noise does not reach walking strength), and the turn bridge may cross a hole of lost heel strikes that
 * keeps the cadence.
 *
 * @param breaks running count of lost-line places (null: crossing nothing)
 * @param strong extrema of walking strength: accepted by rules (a)-(c), or orphans
 */
record Lost(int[] breaks, boolean[] strong) {
    /** For the bout ends: with no heading cue there, a chain does not cross lost lines. */
    static final Lost NONE = new Lost(null, null);

    boolean between(int i, int j) {
        return breaks != null && breaks[Math.max(i, j)] != breaks[Math.min(i, j)];
    }

    boolean crossable(int from, int to) {
        return between(from, to) && strong[to];
    }
}
