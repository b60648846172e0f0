package org.netconsole.core.step;

/** Why a candidate extremum did not become half of a step. */
public enum RejectReason {
    /** rule (a): not far enough above (maximum) / below (minimum) the baseline: noise, standing, double peaks */
    THRESHOLD,
    /** rule (b): too soon after the last accepted extremum of the same kind */
    MIN_PERIOD,
    /** rule (c): a second extremum of the same kind before the opposite one; the less extreme of the two goes */
    ALTERNATION,
    /** accepted, but no partner: a maximum without its minimum within maxHalfStepS, or a minimum with no maximum */
    UNPAIRED
}
