package org.netconsole.core.disturbance;

import java.util.Arrays;
import java.util.List;
import org.netconsole.core.heading.Angles;
import org.netconsole.core.trajectory.Stop;

/**
 * Magnetic disturbances (steel, radiators, elevators): steps whose field departs from the session's
 * calibrated field beyond its noise, and the bridging of short disturbed stretches walked straight.
 * Runs inside steps 3-6 on every knob move (O(n), no allocation once the workspace has grown).
 *
 * <p><b>Detection.</b> After tilt compensation and calibration, the Earth field seen by the sensor has the
 * same magnitude F = sqrt(H'^2 + Hz^2) and dip angle atan2(Hz, H') whatever the heading: the calibration
 * makes the horizontal ring a circle about the origin and the vertical field is the same at every
 * heading. A local field (a few uT to tens of uT near steel) changes both, and turns the heading by up to
 * its horizontal part over H' (21 uT here: 1 uT is up to 3 degrees). Per step, over the extrema its heading
 * is taken from (the stride window of the step heading: the previous minimum, its maximum and minimum, the
 * next maximum), F is the mean of their magnitudes and the dip that of their mean field, so the step is
 * judged on what its heading saw. The session's reference and noise come from its own received steps,
 * robustly ({@link RobustReference}: most of a building walk can be disturbed). A step is disturbed when F departs
 * by more than {@link #K_SIGMA} noise (at least {@link #MIN_FIELD_UT}), or the dip by more than
 * {@link #K_SIGMA} noise (at least {@link #MIN_DIP_DEG}) on it and on a neighbouring received step; its
 * neighbours too while they depart by {@link #FLANK} of that. The dip, unlike F, also moves with any error
 * of the tilt estimate (one degree of tilt towards the field is one of dip): the first step of a bout after
 * a stop or lost lines, or the tightest turns, can read up to 8 degrees (once 16) off for a step or two with
 * F unchanged, hence its higher floor and the second step. A perturbation that is horizontal and across the
 * Earth's horizontal field changes neither to first order and cannot be seen this way.
 *
 * <p><b>Bridging.</b> A run of disturbed steps of at most {@link #MAX_BRIDGE_STEPS} slots, between
 * received undisturbed steps, is walked straight when the undisturbed headings
 * on both sides (circular mean of up to {@link #ANCHOR_STEPS} steps each side) agree within
 * {@link #SAME_HEADING_DEG} and the accelerometer shows no turn: a turn at speed v and rate omega
 * accelerates the pelvis towards its centre by v*omega, which the stride mean of the lateral specific
 * force keeps (walking's lateral sway cancels over a stride, {@link FieldTrack}); its shift from the
 * undisturbed steps' level on both sides, divided by the walking speed, integrates to the turn, and the
 * largest turn reached inside the run (a jog or a loop returns to the same heading) must stay within
 * {@link #MAX_TURN_DEG}. The pelvis leans into a turn and hides part of v*omega (half, in our simulator's
 * walker), so this bound catches turns of about twice it. A stop inside the run (a door in a steel frame)
 * does not prevent it: the heading after the run is measured where the field is clean again, so a turn made
 * while standing shows as different headings, and turning away and back on the spot is not walking.
 * Bridged steps take the heading interpolated in
 * time between the two sides' (along the shorter arc), like the steps gap compensation infers.
 */
public final class DisturbanceCheck {
    /** Departure from the session's reference that makes a step disturbed, in robust standard deviations. */
    public static final double K_SIGMA = 6.0;
    /**
     * Least field-magnitude departure that counts, microtesla (3% of the Earth's ~50 uT; a tight
     * calibration circle reads up to 1 uT off the straight walking around it).
     */
    public static final double MIN_FIELD_UT = 1.5;
    /**
     * Least dip departure that counts, degrees: the tilt estimate's own errors move the dip with the field
     * unchanged, by up to 8 degrees for two steps on the simulator's 0.6 m corners and after a door stop (a
     * floor of 5 flagged 6 of 1655 steps of 10 clean building walks; 9 none, and 2-3% fewer hits in steel).
     */
    public static final double MIN_DIP_DEG = 9.0;
    /**
     * A received step next to a disturbed one is disturbed too when it departs by this share of the
     * thresholds: the field of a steel object fades over a metre or two, and its flanks still turn the compass
     * (hysteresis, as an edge detector's: the strict threshold finds the object, the half one its extent).
     */
    public static final double FLANK = 0.5;
    /** Fewest received steps for a reference and a noise estimate. */
    public static final int MIN_STEPS = 30;
    /** Received steps sampled (evenly) for the reference medians: the medians of 1024 are plenty. */
    static final int SAMPLE = 1024;
    /** Longest disturbed run that may be bridged, step slots (received and inferred). */
    public static final int MAX_BRIDGE_STEPS = 16;
    /** Undisturbed received steps each side whose headings give the bridge's heading. */
    public static final int ANCHOR_STEPS = 4;
    /**
     * Undisturbed received steps next to a run left out of its anchors: a dipole's field falls as the cube
     * of the distance, and one step (0.7 m) beyond where it stops showing in F and the dip it still turns the
     * compass by 2-5 degrees (the simulator's steel, against its truth).
     */
    public static final int ANCHOR_SKIP = 1;
    /** Undisturbed received steps each side whose lateral force is the straight-walking level. */
    public static final int LEVEL_STEPS = 10;
    /** A level step's heading is within this of its side's anchor heading, degrees: the walk is straight there. */
    static final double LEVEL_HEADING_DEG = 10.0;
    /** The two sides' headings must agree within this, degrees. */
    public static final double SAME_HEADING_DEG = 15.0;
    /**
     * Largest turn the accelerometer may show inside a bridged run, degrees. Measured on our simulator's walker
     * (which leans half the equilibrium angle into turns), 12 seeds x 2 loss profiles: straight 10-step runs
     * through steel showed 0.8-12.2, a 2.5 m jog (90 degrees left, right, right, left, back on the same
     * heading) 23-120.
     */
    public static final double MAX_TURN_DEG = 15.0;
    /** Longest a step takes, s: a longer interval holds a stop. */
    static final double MAX_STEP_S = 1.0;
    /** Largest share of a run's slots without a lateral reading (lost lines) that still allows a bridge. */
    static final double MAX_BLIND_SHARE = 0.5;
    /**
     * Most consecutive slots without a lateral reading in a bridged run: even the tightest corner at walking
     * speed takes two steps, and one of them would show.
     */
    static final int MAX_BLIND_RUN = 2;

    /** What became of a disturbed run's bridge. */
    public enum Bridge {
        /** Bridged. */
        BRIDGED,
        /** Bridging is off ({@code --no-bridge}). */
        OFF,
        /** The run starts or ends the walk, or touches another (no undisturbed step on a side). */
        EDGE,
        /** Longer than {@link #MAX_BRIDGE_STEPS}. */
        LONG,
        /** The headings on the two sides differ by more than {@link #SAME_HEADING_DEG}: the walk turned. */
        HEADINGS,
        /** The accelerometer shows a turn of more than {@link #MAX_TURN_DEG} inside it. */
        TURN,
        /** Too many lines lost in it for the accelerometer to show whether it turned. */
        BLIND
    }

    private DisturbanceCheck() {}

    /** Scratch and results of one check, reused between runs; one per trajectory buffer (one thread). */
    public static final class Workspace {
        boolean[] disturbed = new boolean[0];
        boolean[] bridged = new boolean[0];
        byte[] note = new byte[0]; // at a disturbed run's first slot: what became of its bridge (Bridge ordinal)
        double[] turnDeg = new double[0]; // and the largest turn the accelerometer showed in it (NaN: not looked at)
        double[] fieldDevUt = new double[0];
        double[] dipDevDeg = new double[0];
        final double[] sampleF = new double[SAMPLE];
        final double[] sampleD = new double[SAMPLE];
        final double[] scratch = new double[SAMPLE];
        final double[] ref = new double[2];
        Slots detectedFor; // the table and key the detection above was run for (see apply)
        Object detectedKey;
        double referenceFieldUt = Double.NaN;
        double referenceDipDeg = Double.NaN;
        double fieldNoiseUt = Double.NaN;
        double dipNoiseDeg = Double.NaN;
        int judged;

        void ensure(int n) {
            if (disturbed.length < n) {
                disturbed = new boolean[n];
                bridged = new boolean[n];
                note = new byte[n];
                turnDeg = new double[n];
                fieldDevUt = new double[n];
                dipDevDeg = new double[n];
            }
        }

        /** Per slot: disturbed (valid for the last run's slots). */
        public boolean[] disturbed() {
            return disturbed;
        }

        /** Per slot: disturbed and bridged. */
        public boolean[] bridged() {
            return bridged;
        }

        /** Per slot: field magnitude minus the reference, microtesla (NaN for inferred steps). */
        public double[] fieldDevUt() {
            return fieldDevUt;
        }

        /** Per slot: dip minus the reference, degrees (NaN for inferred steps). */
        public double[] dipDevDeg() {
            return dipDevDeg;
        }
    }

    /**
     * The per-slot view of a step table the check reads (the table's own arrays, fixed per table).
     *
     * @param n            slots
     * @param interpolated per slot: inferred by gap compensation
     * @param stride       per slot: the heading window spans the neighbours' extrema too
     * @param timeS        per slot: step time
     * @param field        per slot: Hz and the lateral turn cue ({@link FieldTrack#bySlot})
     * @param stops        the walk's stops
     */
    public record Slots(
            int n, boolean[] interpolated, boolean[] stride, double[] timeS, FieldTrack field, List<Stop> stops) {}

    /** No check: every slot undisturbed (a table without field data). */
    public static void clear(int n, Workspace w) {
        w.ensure(n);
        w.detectedFor = null;
        Arrays.fill(w.disturbed, 0, n, false);
        Arrays.fill(w.bridged, 0, n, false);
        Arrays.fill(w.fieldDevUt, 0, n, Double.NaN);
        Arrays.fill(w.dipDevDeg, 0, n, Double.NaN);
        w.judged = 0;
        w.referenceFieldUt = w.referenceDipDeg = w.fieldNoiseUt = w.dipNoiseDeg = Double.NaN;
    }

    /**
     * Flags the disturbed slots into {@code w} and, with {@code bridge}, replaces the headings (unit vectors
     * {@code cos}, {@code sin} of the azimuth, received slots only) of the bridged ones.
     *
     * @param lengthM per slot, step length (the speed for the turn cue)
     * @param hMax    per slot, calibrated horizontal field magnitude |(Hx', Hy')| of the maximum, microtesla
     * @param hMin    likewise of the minimum
     */
    public static void apply(
            Slots s,
            double[] lengthM,
            double[] hMax,
            double[] hMin,
            double[] cos,
            double[] sin,
            boolean bridge,
            Workspace w) {
        apply(s, lengthM, hMax, hMin, cos, sin, bridge, w, null);
    }

    /**
     * As above; {@code key} names what the horizontal field magnitudes {@code hMax}, {@code hMin} depend on (the
     * compass calibration): when the same table comes again with an equal non-null key, the detection of the last
     * run is kept and only the bridges are worked out again (K, rotation, declination and the start move neither
     * F nor the dip; the GUI's knobs are mostly those).
     */
    public static void apply(
            Slots s,
            double[] lengthM,
            double[] hMax,
            double[] hMin,
            double[] cos,
            double[] sin,
            boolean bridge,
            Workspace w,
            Object key) {
        int n = s.n();
        if (key == null || w.detectedFor != s || !key.equals(w.detectedKey) || w.disturbed.length < n) {
            detect(s, hMax, hMin, w);
            w.detectedFor = s;
            w.detectedKey = key;
        }
        Arrays.fill(w.bridged, 0, n, false);
        Arrays.fill(w.note, 0, n, (byte) Bridge.OFF.ordinal());
        if (w.judged == 0) {
            return;
        }
        if (bridge) {
            for (int i = 0; i < n; ) {
                if (!w.disturbed[i]) {
                    i++;
                    continue;
                }
                int j = runEnd(w.disturbed, i, n);
                w.turnDeg[i] = Double.NaN;
                w.note[i] = (byte) tryBridge(s, lengthM, i, j, cos, sin, w).ordinal();
                i = j + 1;
            }
        }
    }

    /** The flags, departures and reference of {@link #apply}, for these field magnitudes. */
    private static final int CHUNK = 64;

    /** Received slots from..to-1's F (the mean of the extrema's magnitudes) and dip (of the mean H and Z field). */
    private static void deviations(
            boolean[] interp,
            boolean[] stride,
            double[] hMax,
            double[] hMin,
            double[] zMax,
            double[] zMin,
            Workspace w,
            int from,
            int to) {
        for (int i = from; i < to; i++) {
            if (interp[i]) {
                continue;
            }
            // one arctangent a step: the re-run of a 24-hour session has 175,000 of them
            double f = field(hMax[i], zMax[i]) + field(hMin[i], zMin[i]);
            double h = hMax[i] + hMin[i];
            double z = zMax[i] + zMin[i];
            int c = 2;
            if (stride[i]) {
                f += field(hMin[i - 1], zMin[i - 1]) + field(hMax[i + 1], zMax[i + 1]);
                h += hMin[i - 1] + hMax[i + 1];
                z += zMin[i - 1] + zMax[i + 1];
                c = 4;
            }
            w.fieldDevUt[i] = f / c;
            w.dipDevDeg[i] = Angles.fastAtan2(z, h) * (180 / Math.PI);
        }
    }

    /** Received slots from..to-1 judged (of n), prevDip the received slot before from (-1: none); to's. */
    private static int judge(
            boolean[] interp, double tf, double td, Workspace w, int prevDip, int from, int to, int n) {
        for (int i = from; i < to; i++) {
            if (interp[i]) {
                continue;
            }
            // NaN (a zero horizontal field) compares false: not judged rather than disturbed
            boolean dip = Math.abs(w.dipDevDeg[i]) > td;
            int nextRx = i + 1;
            while (nextRx < n && interp[nextRx]) {
                nextRx++;
            }
            boolean dipNear = (prevDip >= 0 && Math.abs(w.dipDevDeg[prevDip]) > td)
                    || (nextRx < n && Math.abs(w.dipDevDeg[nextRx]) > td);
            w.disturbed[i] = Math.abs(w.fieldDevUt[i]) > tf || (dip && dipNear);
            prevDip = i;
        }
        return prevDip;
    }

    private static void detect(Slots s, double[] hMax, double[] hMin, Workspace w) {
        int n = s.n();
        clear(n, w);
        boolean[] interp = s.interpolated();
        int received = 0;
        for (int i = 0; i < n; i++) {
            if (!interp[i]) {
                received++;
            }
        }
        if (received < MIN_STEPS || s.field() == null) {
            return;
        }
        // per received slot: F and dip over the extrema of its heading window (held in the deviation arrays)
        double[] zMax = s.field().hzMax();
        double[] zMin = s.field().hzMin();
        for (int i = 0; i < n; i += CHUNK) { // CHUNK slots a call: compiled by invocation, not interpreted until OSR
            deviations(interp, s.stride(), hMax, hMin, zMax, zMin, w, i, Math.min(n, i + CHUNK));
        }
        int every = Math.max(1, (received + SAMPLE - 1) / SAMPLE);
        int m = 0;
        for (int i = 0, r = 0; i < n; i++) {
            if (!interp[i] && r++ % every == 0 && Double.isFinite(w.fieldDevUt[i]) && Double.isFinite(w.dipDevDeg[i])) {
                w.sampleF[m] = w.fieldDevUt[i];
                w.sampleD[m] = w.dipDevDeg[i];
                m++;
            }
        }
        if (m < MIN_STEPS) {
            Arrays.fill(w.fieldDevUt, 0, n, Double.NaN);
            Arrays.fill(w.dipDevDeg, 0, n, Double.NaN);
            return;
        }
        RobustReference.of(w.sampleF, m, w.scratch, w.ref);
        double f0 = w.ref[0];
        double sf = w.ref[1];
        RobustReference.of(w.sampleD, m, w.scratch, w.ref);
        double d0 = w.ref[0];
        double sd = w.ref[1];
        w.referenceFieldUt = f0;
        w.referenceDipDeg = d0;
        w.fieldNoiseUt = sf;
        w.dipNoiseDeg = sd;
        double tf = fieldThreshold(sf);
        double td = dipThreshold(sd);
        for (int i = 0; i < n; i++) {
            if (!interp[i]) {
                w.fieldDevUt[i] -= f0;
                w.dipDevDeg[i] -= d0;
                w.judged++;
            }
        }
        for (int i = 0, prevDip = -1; i < n; i += CHUNK) {
            prevDip = judge(interp, tf, td, w, prevDip, i, Math.min(n, i + CHUNK), n);
        }
        // the flanks of a disturbed stretch: its neighbours while they depart by half the thresholds
        for (int pass = 0; pass < 2; pass++) {
            int dir = pass == 0 ? 1 : -1;
            for (int k = 0; k < n; k++) {
                int i = dir > 0 ? k : n - 1 - k;
                int j = i - dir;
                if (j < 0 || j >= n || interp[i] || w.disturbed[i] || !w.disturbed[j]) {
                    continue;
                }
                w.disturbed[i] = Math.abs(w.fieldDevUt[i]) > FLANK * tf || Math.abs(w.dipDevDeg[i]) > FLANK * td;
            }
        }
        // a lone received step between two disturbed stretches (two sources a few metres apart) is in both flanks:
        // their fields can cancel in F and the dip there and still turn the compass, and it anchors nothing
        for (int i = 1; i < n - 1; i++) {
            if (!w.disturbed[i]
                    && !interp[i]
                    && w.disturbed[i - 1]
                    && w.disturbed[i + 1]
                    && !interp[i - 1]
                    && !interp[i + 1]) {
                w.disturbed[i] = true;
            }
        }
        // an inferred step inside a disturbed stretch (lost lines there) belongs to it
        for (int i = 0; i < n; i++) {
            if (interp[i]) {
                int a = i;
                while (a >= 0 && interp[a]) {
                    a--;
                }
                int b = i;
                while (b < n && interp[b]) {
                    b++;
                }
                w.disturbed[i] = a >= 0 && b < n && w.disturbed[a] && w.disturbed[b];
            }
        }
    }

    /** The threshold on the field magnitude's departure for a noise {@code sigma}, microtesla. */
    public static double fieldThreshold(double sigma) {
        return Math.max(K_SIGMA * sigma, MIN_FIELD_UT);
    }

    /** The threshold on the dip's departure for a noise {@code sigma}, degrees. */
    public static double dipThreshold(double sigma) {
        return Math.max(K_SIGMA * sigma, MIN_DIP_DEG);
    }

    private static double field(double h, double z) {
        return Math.sqrt(h * h + z * z);
    }

    /** Bridges the disturbed slots a..b when the rules of the class comment allow it. */
    private static Bridge tryBridge(Slots s, double[] lengthM, int a, int b, double[] cos, double[] sin, Workspace w) {
        int n = s.n();
        int first = a;
        boolean[] interp = s.interpolated();
        int before = a - 1;
        int after = b + 1;
        while (before >= 0 && interp[before] && !w.disturbed[before]) {
            before--; // lost lines next to the run: the received step beyond them
        }
        while (after < n && interp[after] && !w.disturbed[after]) {
            after++;
        }
        if (before < 0 || after >= n || w.disturbed[before] || w.disturbed[after]) {
            return Bridge.EDGE;
        }
        if (after - before - 1 > MAX_BRIDGE_STEPS) {
            return Bridge.LONG;
        }
        a = before + 1;
        b = after - 1;
        double t0 = s.timeS()[before];
        double t1 = s.timeS()[after];
        double hA = anchorHeading(s, before, -1, cos, sin, w);
        double hB = anchorHeading(s, after, +1, cos, sin, w);
        if (Double.isNaN(hA) || Double.isNaN(hB)) {
            return Bridge.EDGE;
        }
        if (Math.abs(Angles.shortestArc(hA, hB)) > Math.toRadians(SAME_HEADING_DEG)) {
            return Bridge.HEADINGS;
        }
        double level = lateralLevel(s, before, after, hA, hB, cos, sin, w);
        if (Double.isNaN(level)) {
            return Bridge.BLIND;
        }
        // the turn the accelerometer shows: sum of (lateral - level) / v * dt over the run, v = length / dt
        double turn = 0;
        double most = 0;
        int blind = 0;
        int blindRun = 0;
        int longestBlind = 0;
        for (int i = a; i <= after; i++) {
            double lat = s.field().lateral()[i];
            // a stop in between is no turn: the subject stood (a turn on the spot while standing and back to
            // the same heading is not walking), and the step after it took one step's time, not the stop's
            double dt = Math.min(MAX_STEP_S, s.timeS()[i] - s.timeS()[i - 1]);
            double len = lengthM[i];
            if (i <= b && (Double.isNaN(lat) || interp[i])) {
                blind++;
                longestBlind = Math.max(longestBlind, ++blindRun);
                continue;
            }
            blindRun = 0;
            if (!Double.isNaN(lat) && len > 0 && dt > 0) {
                turn += (lat - level) * dt * dt / len;
                most = Math.max(most, Math.abs(turn));
            }
        }
        w.turnDeg[first] = Math.toDegrees(most);
        if (blind > MAX_BLIND_SHARE * (b - a + 1) || longestBlind > MAX_BLIND_RUN) {
            return Bridge.BLIND;
        }
        if (Math.toDegrees(most) > MAX_TURN_DEG) {
            return Bridge.TURN;
        }
        double arc = Angles.shortestArc(hA, hB);
        for (int i = a; i <= b; i++) {
            if (interp[i]) {
                continue; // inferred steps interpolate between their received neighbours, bridged ones included
            }
            double h = hA + arc * (s.timeS()[i] - t0) / (t1 - t0);
            cos[i] = Math.cos(h);
            sin[i] = Math.sin(h);
            w.bridged[i] = true;
        }
        return Bridge.BRIDGED;
    }

    /**
     * Circular mean azimuth of up to {@link #ANCHOR_STEPS} consecutive received undisturbed slots from
     * {@code from} going {@code dir}, radians; NaN if {@code from} is not one.
     */
    private static double anchorHeading(Slots s, int from, int dir, double[] cos, double[] sin, Workspace w) {
        double x = 0;
        double y = 0;
        int c = 0;
        int seen = 0;
        double nx = 0;
        double ny = 0;
        for (int i = from; i >= 0 && i < s.n() && c < ANCHOR_STEPS; i += dir) {
            if (w.disturbed[i]) {
                break;
            }
            if (s.interpolated()[i]) {
                continue;
            }
            if (seen++ < ANCHOR_SKIP) { // the field of steel fades over metres: the nearest step still feels it
                nx += cos[i];
                ny += sin[i];
                continue;
            }
            x += cos[i];
            y += sin[i];
            c++;
        }
        if (c == 0) { // a short stretch between two disturbances: the nearest steps are all there is
            x = nx;
            y = ny;
        }
        return x == 0 && y == 0 ? Double.NaN : Math.atan2(y, x);
    }

    /**
     * The straight-walking lateral force around a run: the median over up to {@link #LEVEL_STEPS} undisturbed
     * received steps with a reading on each side (both sides needed; NaN without), going out from the run
     * only as long as the walk goes on straight: each step within {@link #LEVEL_HEADING_DEG} of that side's
     * anchor heading {@code hA} / {@code hB} and no stop in between. A turn before the run (a corner, the
     * calibration circle) has its own centripetal force; in the level it would read as a turn inside.
     */
    private static double lateralLevel(
            Slots s, int before, int after, double hA, double hB, double[] cos, double[] sin, Workspace w) {
        double[] lat = s.field().lateral();
        double[] buf = w.scratch;
        int total = 0;
        for (int dir : new int[] {-1, +1}) {
            int c = 0;
            double h = dir < 0 ? hA : hB;
            int prevRx = -1;
            for (int i = dir < 0 ? before : after; i >= 0 && i < s.n() && c < LEVEL_STEPS; i += dir) {
                if (w.disturbed[i]) {
                    break;
                }
                if (s.interpolated()[i]) {
                    continue;
                }
                if (prevRx >= 0 && Math.abs(s.timeS()[i] - s.timeS()[prevRx]) > MAX_STEP_S) {
                    break; // a stop: the walk before it may have gone another way
                }
                prevRx = i;
                if (Math.abs(Angles.shortestArc(h, Math.atan2(sin[i], cos[i]))) > Math.toRadians(LEVEL_HEADING_DEG)) {
                    break;
                }
                if (!Double.isNaN(lat[i])) {
                    buf[total + c] = lat[i];
                    c++;
                }
            }
            if (c == 0) {
                return Double.NaN;
            }
            total += c;
        }
        return RobustReference.median(buf, total);
    }

    /** The last slot of the run of disturbed slots starting at i. */
    static int runEnd(boolean[] disturbed, int i, int n) {
        int j = i;
        while (j + 1 < n && disturbed[j + 1]) {
            j++;
        }
        return j;
    }
}
