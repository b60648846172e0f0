package org.netconsole.core.step;

/**
 * Rules (a)-(c) of ALGORITHM.md section 2 with the adaptive threshold, in one pass over the candidates: the first
 * pass of {@link StepDetector}. Rule (c) is applied as "keep the more extreme": of two maxima with no accepted
 * minimum between, the higher stays, so a double peak or a lost line costs the weaker extremum, not the step.
 *
 * <p>A step period (maximum to maximum) enters the running median behind the minimum period only when no extremum
 * line was lost between the two maxima: across a lost line it spans two steps, and at the start of a bout (median
 * just reset) one such value sets the minimum period to a whole step period, so every other step is rejected and
 * the periods measured then keep it there.
 */
final class Rules {
    /**
     * A candidate dropped by rule (b) or (c) is still evidence of walking (an extremum whose partner
     * line was lost, or a double peak) when it reaches half the typical step excursion from the
     * baseline during a walking bout; standing noise after a stop (swing reset) never qualifies.
     */
    static final double ORPHAN_SWING = 0.5;
    /** Largest step period, relative to the learnt median, taken as cadence rather than as a lost step. */
    private static final double MAX_PERIOD_JUMP = 1.6;
    /**
     * A step swinging this many times the running median of its bout (half-swings) starts the walk afresh: the
     * pairs before were standing (weight shifts 30-70 mg peak to peak against 270-300 mg of walking on a real lower
     * back), so their period and swing are forgotten. A walk's own first steps swing at least half as much.
     */
    private static final double SWING_JUMP = 2.5;

    private Rules() {}

    /** Sets {@code s.accepted}, the rejections, orphans and each accepted candidate's period and threshold. */
    static void apply(Candidates s) {
        Pass pass = new Pass(s);
        for (int i = 0; i < s.size(); i++) {
            pass.candidate(i);
        }
    }

    /**
     * The pass's running state, candidate by candidate. The loop's body is a method of its own, called once a
     * candidate: a day's session has 262,000, and a loop inside a method called once runs interpreted for its first
     * 60,000 or more iterations (until the JIT's on-stack replacement), where a method called per candidate is
     * compiled after a few hundred calls (the warm-up's lap makes them).
     */
    private static final class Pass {
        private final Candidates s;
        private final DetectorSettings set;
        private final IntList accepted;
        // Baseline: midway between the typical maximum and the typical minimum of the last candidates,
        // a level that tracks g*cos(tilt) whether the subject walks (clusters apart) or stands (together).
        private final Ring maxLevels;
        private final Ring minLevels;
        private final Ring swing;
        private final Ring period;
        private final double minPeriodTicks;
        private final double maxHalfTicks;
        private final double stopMinTicks;
        private int lastStepMaxTick = Integer.MIN_VALUE;
        private int lastStepMaxAt = -1;

        Pass(Candidates s) {
            this.s = s;
            set = s.settings;
            accepted = s.accepted;
            maxLevels = new Ring(Math.max(1, set.baselineWindow() / 2));
            minLevels = new Ring(Math.max(1, set.baselineWindow() / 2));
            swing = new Ring(set.swingWindow());
            period = new Ring(set.swingWindow());
            minPeriodTicks = set.minPeriodS() * s.rate;
            maxHalfTicks = s.maxHalfTicks();
            stopMinTicks = set.stopMinS() * s.rate;
        }

        void candidate(int i) {
            // candidate i's tick, kind and az; candidates are indices (no record per read)
            int cTick = s.tick(i);
            boolean cMax = s.isMax(i);
            double cAz = s.az(i);
            (cMax ? maxLevels : minLevels).add(cAz);
            double b;
            if (maxLevels.size() > 0 && minLevels.size() > 0) {
                b = (maxLevels.median() + minLevels.median()) / 2;
            } else {
                // first candidates: the acceleration's direction is roughly gravity's, so g*cos(tilt)
                Extremum c = s.at(i);
                double norm = Math.sqrt(c.ax() * c.ax() + c.ay() * c.ay() + c.az() * c.az());
                b = norm > 0 ? Extremum.G * c.az() / norm : Extremum.G;
            }
            int last = accepted.isEmpty() ? -1 : accepted.get(accepted.size() - 1);
            double medPeriod = period.median();
            if (last >= 0
                    && cTick - s.tick(last)
                            > Math.max(stopMinTicks, set.stopFactor() * (Double.isNaN(medPeriod) ? 0 : medPeriod))) {
                swing.clear(); // a stop: the next bout may walk differently
                period.clear();
                medPeriod = Double.NaN;
                lastStepMaxTick = Integer.MIN_VALUE;
                lastStepMaxAt = -1;
                last = -1; // and alternation starts afresh: what came before the stop cannot pair across it
            }
            double sw = swing.median();
            double d = Math.max(set.minDelta(), Double.isNaN(sw) ? 0 : set.relativeThreshold() * sw);
            if (cMax ? cAz < b + d : cAz > b - d) {
                s.reason[i] = RejectReason.THRESHOLD;
                return;
            }
            // the firmware's extrema alternate: two of a kind next to each other are a lost line between them
            boolean lostBetween = last >= 0
                    && s.isMax(last) == cMax
                    && accepted.get(accepted.size() - 1) == i - 1
                    && s.breaks[i - 1] != s.breaks[i];
            if (last >= 0 && s.isMax(last) == cMax && !lostBetween) {
                boolean moreExtreme = cMax ? cAz > s.az(last) : cAz < s.az(last);
                int weaker = i;
                if (moreExtreme) {
                    weaker = accepted.set(accepted.size() - 1, i);
                }
                if (!Double.isNaN(sw) && Math.abs(s.az(weaker) - b) >= ORPHAN_SWING * sw) {
                    s.orphan[weaker] = true;
                }
                s.reason[weaker] = RejectReason.ALTERNATION;
                return;
            }
            // two of a kind across lost lines: the extremum between them was lost; the first stays accepted, left
            // unpaired (an orphan for gap compensation), and this one pairs with what follows
            int prevSame =
                    lostBetween ? last : last < 0 ? -1 : accepted.size() >= 2 ? accepted.get(accepted.size() - 2) : -1;
            double minP = Math.max(minPeriodTicks, Double.isNaN(medPeriod) ? 0 : set.periodFraction() * medPeriod);
            if (prevSame >= 0 && cTick - s.tick(prevSame) < minP) {
                if (swing.size() >= 2 && Math.abs(cAz - b) > 2 * SWING_JUMP * sw) {
                    // far beyond the small pairs whose beat set the minimum period: the walk starts here (a period
                    // learnt on weight shifts is twice the walk's step, below)
                    swing.clear();
                    period.clear();
                    lastStepMaxTick = Integer.MIN_VALUE;
                } else {
                    if (!Double.isNaN(sw) && Math.abs(cAz - b) >= ORPHAN_SWING * sw) {
                        s.orphan[i] = true;
                    }
                    s.reason[i] = RejectReason.MIN_PERIOD;
                    return;
                }
            }
            accepted.add(i);
            s.periodAt[i] = medPeriod;
            s.deltaAt[i] = d;
            if (!cMax && last >= 0 && cTick - s.tick(last) <= maxHalfTicks) {
                double half = (s.az(last) - cAz) / 2;
                if (swing.size() >= 2 && half > SWING_JUMP * swing.median()) {
                    // the walk starts here: the small pairs before were weight shifts, and their slow beat learnt as
                    // the cadence would make rule (b) reject every other step of the walk (a real lower back)
                    swing.clear();
                    period.clear();
                    lastStepMaxTick = Integer.MIN_VALUE;
                }
                swing.add(half);
                int p = s.tick(last) - lastStepMaxTick;
                int lastAt = accepted.get(accepted.size() - 2);
                // a period across a lost line, or well over the learnt one (a missed extremum), is a step lost
                // in between, not the cadence, which does not halve from one step to the next; learnt, it would
                // make rule (b) reject every other real step from then on
                if (lastStepMaxTick != Integer.MIN_VALUE
                        && p <= stopMinTicks
                        && s.breaks[lastAt] == s.breaks[lastStepMaxAt]
                        && (period.size() < 3 || p <= MAX_PERIOD_JUMP * period.median())) {
                    period.add(p);
                }
                lastStepMaxTick = s.tick(last);
                lastStepMaxAt = lastAt;
            }
        }
    }
}
