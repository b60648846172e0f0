package org.netconsole.e2e.independent;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.function.DoubleUnaryOperator;

/**
 * One tracking session: a plan (stand, walk a stretch of the path at a pace profile), the body
 * kinematics and the DMC-SX readings at 30 Hz in the NavMote body frame (X forward, Y right,
 * Z down, gravity-positive accelerations), and the NavMote firmware of PROTOCOL.md section 5.
 * Ground truth: every step (time, distance along the path), the true position at any time.
 */
final class FieldWalk {
    static final double FS = 30.0;
    static final double G = 9.80665;

    /** Earth field and the body's magnetic distortion, sensor noise. */
    record Environment(
            double fieldUt,
            double inclinationDeg,
            double declinationDeg,
            double[] hardIronUt,
            double[][] softIron,
            double accNoiseMg,
            double[] accBiasMg,
            double magNoiseUt) {
        static Environment field(double declinationDeg) {
            return new Environment(
                    50.0,
                    66.0,
                    declinationDeg,
                    new double[] {2.2, -1.6, 0.9},
                    new double[][] {{1.06, 0.015, 0.01}, {0.015, 0.95, -0.02}, {0.01, -0.02, 1.0}},
                    4.0,
                    new double[] {6.0, -5.0, 4.0},
                    0.06);
        }

        Environment withSoftIronXY(double xy) {
            double[][] s = {softIron[0].clone(), softIron[1].clone(), softIron[2].clone()};
            s[0][1] = xy;
            s[1][0] = xy;
            return new Environment(
                    fieldUt, inclinationDeg, declinationDeg, hardIronUt, s, accNoiseMg, accBiasMg, magNoiseUt);
        }
    }

    /** A true step: a gait cycle from tStart to tEnd covering the path from sStart to sEnd. */
    record Step(double tStart, double tEnd, double sStart, double sEnd) {
        double length() {
            return sEnd - sStart;
        }
    }

    /** Steps re-walked at a bout's end to fit its closing step in ({@link Plan#closeBout}). */
    static final int REPLANNED = 8;
    /** The last regular step's length, of the steady steps before it (real: its pair 0.67-0.94 of the median). */
    static final double LAST_STEP = 0.95;
    /** The closing pair's swing, of a regular pair (real bout ends: 0.56-0.78, median 0.66). */
    static final double CLOSING_PAIR = 0.65;

    /** The pelvis's travel in a bout's first step, of the step (see {@link Plan#walk}). */
    static final double GAIT_INITIATION = 0.5;

    /**
     * Bout ends as real walkers make them: a closing step at every stop ({@link Plan#closeBout}) and half a step of
     * pelvis travel in each bout's first step. The default; {@code -Dindependent.boutEnds=false} walks stop dead after
     * their last heel strike and start with a whole step of travel, as before branch ends4 (docs/INDEPENDENT.md).
     */
    static final boolean BOUT_ENDS = !"false".equals(System.getProperty("independent.boutEnds"));

    /** Builder of the session plan. */
    static final class Plan {
        private final Subject subject;
        private final Path2D path;
        private final Random rnd;
        private final List<Step> steps = new ArrayList<>();
        private final List<double[]> stands = new ArrayList<>(); // {t0, t1}
        private final List<double[]> events = new ArrayList<>(); // {t, code}
        private final List<Double> amplitude = new ArrayList<>(); // filtered p-p per step, m/s^2
        private final java.util.BitSet closing = new java.util.BitSet(); // closing steps, by index
        private double t;
        private double s;

        private final boolean boutEnds;

        Plan(Subject subject, Path2D path, long seed) {
            this(subject, path, seed, BOUT_ENDS);
        }

        /** A plan whose bouts end and start as real walkers' do ({@link #BOUT_ENDS}) or not. */
        Plan(Subject subject, Path2D path, long seed, boolean boutEnds) {
            this.subject = subject;
            this.path = path;
            this.rnd = new Random(seed);
            this.boutEnds = boutEnds;
        }

        Plan stand(double seconds) {
            closeBout();
            stands.add(new double[] {t, t + seconds});
            t += seconds;
            return this;
        }

        Plan event(int code) {
            events.add(new double[] {t, code});
            return this;
        }

        /** Walks to distance {@code to} along the path; pace as a function of distance (1 = normal). */
        Plan walk(double to, DoubleUnaryOperator pace) {
            while (to - s > 1e-9) {
                double p = pace.applyAsDouble(s);
                double len = subject.stepLength() * Math.pow(p, 0.55) * (1 + 0.02 * rnd.nextGaussian());
                double rest = to - s;
                if (rest < 1.5 * len) {
                    len = rest > len ? rest / 2 : rest;
                }
                double f = subject.cadence() * Math.pow(p, 0.45) * (1 + 0.015 * rnd.nextGaussian());
                double dur = (1 + ((steps.size() & 1) == 0 ? subject.asym() : -subject.asym())) / f;
                // Weinberg with scatter: this step's filtered swing for its true length
                double kStep = subject.k() * (1 + subject.scatter() * rnd.nextGaussian());
                amplitude.add(Math.pow(len / kStep, 4));
                // from standing the first foot goes a step ahead, the pelvis (midway between the feet) half of it
                boolean first = steps.isEmpty() || steps.get(steps.size() - 1).tEnd() < t - 1e-9;
                double travel = first && boutEnds ? GAIT_INITIATION * len : len;
                steps.add(new Step(t, t + dur, s, s + travel));
                t += dur;
                s += travel;
            }
            return this;
        }

        Plan walk(double to, double pace) {
            return walk(to, x -> pace);
        }

        /**
         * A walker who stops brings the trailing foot alongside after the last heel strike: the closing step, the
         * pelvis (midway between the feet at that heel strike) moving half a step on to rest over both feet. The
         * bout's last {@link #REPLANNED} steps are walked again over the same stretch, so the stop stays where the
         * plan puts it: steady steps of one length, the last regular one {@link #LAST_STEP} of it, then the closing
         * step of half the last (its distance in truth) taking the last step's time. Each re-walked step keeps its K
         * scatter and duration. Its vertical pair (the last heel strike's impact, the dip as the foot comes
         * alongside) swings {@link #CLOSING_PAIR} of a regular pair: real bout ends with standing after (mobgap
         * HA001/HA002/MS001, 4 straight walks) 0.56-0.78, the last regular pair 0.67-0.94 (docs/INDEPENDENT.md).
         */
        private void closeBout() {
            int end = steps.size();
            if (!boutEnds || end == 0 || steps.get(end - 1).tEnd() < t - 1e-9) {
                return; // standing already
            }
            int first = end - 1;
            while (first > 0 && steps.get(first - 1).tEnd() >= steps.get(first).tStart() - 1e-9) {
                first--;
            }
            int m = Math.min(REPLANNED, end - first - 1); // the bout's first step stays as it started
            if (m < 2) {
                return; // a lone step: no walk to close
            }
            int from = end - m;
            Step head = steps.get(from);
            double typical = head.length(); // the walk's tail splits only its last two steps
            double stretch = s - head.sStart();
            double endTime = t;
            double[] dur = new double[m];
            double[] k = new double[m];
            for (int i = 0; i < m; i++) {
                Step st = steps.get(from + i);
                dur[i] = st.tEnd() - st.tStart();
                k[i] = st.length() / Math.pow(amplitude.get(from + i), 0.25);
            }
            int n = (int) Math.max(2, Math.min(m, Math.round(stretch / typical - (LAST_STEP + LAST_STEP / 2 - 1))));
            double l = stretch / (n - 1 + LAST_STEP * 1.5);
            steps.subList(from, end).clear();
            amplitude.subList(from, end).clear();
            t = head.tStart();
            s = head.sStart();
            for (int i = 0; i < n; i++) {
                double len = i == n - 1 ? LAST_STEP * l : l;
                amplitude.add(Math.pow(len / k[i], 4));
                steps.add(new Step(t, t + dur[i], s, s + len));
                t += dur[i];
                s += len;
            }
            // the pair spans the last regular maximum and the closing minimum: half of each cycle's swing
            double regular = Math.pow(l / k[n - 1], 4);
            closing.set(steps.size());
            amplitude.add(Math.max(0, 2 * CLOSING_PAIR * regular - amplitude.get(amplitude.size() - 1)));
            double last = steps.get(steps.size() - 1).tEnd();
            steps.add(new Step(t, t + dur[n - 1], s, s + LAST_STEP * l / 2));
            t += dur[n - 1];
            s += LAST_STEP * l / 2;
            // a marker pressed as the walk ended (the circle's 'E' 2) stays at its last heel strike
            for (double[] e : events) {
                if (e[0] >= endTime - 1e-9) {
                    e[0] = last;
                }
            }
        }

        double time() {
            return t;
        }

        double distance() {
            return s;
        }
    }

    final Subject subject;
    final Path2D path;
    final Environment env;
    final List<Step> steps;
    final List<double[]> stands;
    final List<double[]> events;
    final double[] amplitude;
    /** The closing step of each bout that ends in a stop ({@link Plan#closeBout}). */
    final java.util.BitSet closing;

    final int samples;
    /** Distance along the path at every sample. */
    final double[] sAt;
    /** The six channels at every sample: ax, ay, az (mg), mx, my, mz (10 nT), quantised. */
    final int[][] raw;

    /** Steel near the walk ({@link Steel}); empty outdoors. */
    final List<Steel> steel;

    FieldWalk(Plan plan, Environment env, long seed) {
        this(plan, env, List.of(), seed);
    }

    FieldWalk(Plan plan, Environment env, List<Steel> steel, long seed) {
        this.steel = List.copyOf(steel);
        this.subject = plan.subject;
        this.path = plan.path;
        this.env = env;
        this.steps = List.copyOf(plan.steps);
        this.stands = List.copyOf(plan.stands);
        this.events = List.copyOf(plan.events);
        this.amplitude =
                plan.amplitude.stream().mapToDouble(Double::doubleValue).toArray();
        this.closing = (java.util.BitSet) plan.closing.clone();
        this.samples = (int) Math.floor(plan.t * FS) + 1;
        this.sAt = new double[samples];
        this.raw = new int[samples][];
        synthesise(new Random(seed ^ 0x5DEECE66DL));
    }

    double duration() {
        return (samples - 1) / FS;
    }

    double distance() {
        return steps.isEmpty() ? 0 : steps.get(steps.size() - 1).sEnd();
    }

    /** True distance along the path at time t (linear within a step). */
    double sAtTime(double time) {
        int lo = 0;
        int hi = steps.size() - 1;
        if (hi < 0 || time <= steps.get(0).tStart()) {
            return 0;
        }
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (steps.get(mid).tStart() <= time) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        Step st = steps.get(lo);
        if (time >= st.tEnd()) {
            return st.sEnd();
        }
        return st.sStart() + (time - st.tStart()) / (st.tEnd() - st.tStart()) * st.length();
    }

    /**
     * The true field where the walk is at distance s: {magnitude uT, dip deg, local steel's magnitude uT, how far
     * the steel turns a compass there (deg, clockwise positive)}.
     */
    double[] trueField(double s) {
        double[] p = path.at(s);
        double decl = Math.toRadians(env.declinationDeg());
        double inc = Math.toRadians(env.inclinationDeg());
        double bN = env.fieldUt() * Math.cos(inc) * Math.cos(decl);
        double bE = env.fieldUt() * Math.cos(inc) * Math.sin(decl);
        double bD = env.fieldUt() * Math.sin(inc);
        double[] l = Steel.sum(steel, p[0], p[1]);
        double n = bN + l[0];
        double e = bE + l[1];
        double d = bD + l[2];
        double turn = Math.toDegrees(Math.atan2(e, n) - Math.atan2(bE, bN));
        turn = ((turn + 180) % 360 + 360) % 360 - 180;
        return new double[] {
            Math.sqrt(n * n + e * e + d * d),
            Math.toDegrees(Math.atan2(d, Math.hypot(n, e))),
            Math.sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]),
            turn
        };
    }

    /** {east, north} true at time t. */
    double[] positionAt(double time) {
        double[] p = path.at(sAtTime(time));
        return new double[] {p[0], p[1]};
    }

    /** 8-sample moving-average gain at frequency f (signed; linear phase, 3.5 samples delay). */
    static double maGain(double f) {
        double x = Math.PI * f / FS;
        return Math.abs(x) < 1e-12 ? 1 : Math.sin(8 * x) / (8 * Math.sin(x));
    }

    /** Peak-to-peak of the filtered unit vertical waveform at step frequency f. */
    double filteredSwingOfUnitShape(double f) {
        Subject u = subject;
        double g1 = maGain(f);
        double g2 = maGain(2 * f);
        double g3 = maGain(3 * f);
        double max = -1e9;
        double min = 1e9;
        for (int i = 0; i < 720; i++) {
            double ph = 2 * Math.PI * i / 720.0;
            double v = g1 * Math.cos(ph)
                    + u.h2() * g2 * Math.cos(2 * ph + u.p2())
                    + u.h3() * g3 * Math.cos(3 * ph + u.p3());
            max = Math.max(max, v);
            min = Math.min(min, v);
        }
        return max - min;
    }

    private void synthesise(Random rnd) {
        Subject u = subject;
        double decl = Math.toRadians(env.declinationDeg());
        double inc = Math.toRadians(env.inclinationDeg());
        double bN = env.fieldUt() * Math.cos(inc) * Math.cos(decl);
        double bE = env.fieldUt() * Math.cos(inc) * Math.sin(decl);
        double bD = env.fieldUt() * Math.sin(inc);
        double[] scale = new double[steps.size()];
        for (int i = 0; i < steps.size(); i++) {
            Step st = steps.get(i);
            scale[i] = amplitude[i] / filteredSwingOfUnitShape(1 / (st.tEnd() - st.tStart()));
        }
        // fidgets while standing: small weight shifts, well under any walking swing
        List<double[]> fidgets = new ArrayList<>();
        for (double[] sd : stands) {
            for (double ft = sd[0] + 1.5 + 4 * rnd.nextDouble(); ft < sd[1] - 1.5; ft += 3 + 5 * rnd.nextDouble()) {
                fidgets.add(new double[] {ft, 0.08 + 0.05 * rnd.nextDouble(), 0.9 + 0.6 * rnd.nextDouble()});
            }
        }
        // first the body's motion at every sample (no random draws here), then what the sensor reads
        double[] upA = new double[samples];
        double[] fwdA = new double[samples];
        double[] latA = new double[samples];
        double[] pitchA = new double[samples];
        double[] rollA = new double[samples];
        double[] yawA = new double[samples]; // trunk yaw: the path's heading plus the pelvis rotation, rad
        double[] vA = new double[samples];
        int si = 0;
        double swayPhase = rnd.nextDouble() * 6.28;
        for (int j = 0; j < samples; j++) {
            double t = j / FS;
            while (si < steps.size() - 1 && steps.get(si).tEnd() <= t) {
                si++;
            }
            double up = 0;
            double fwd = 0;
            double lat = 0;
            double pitchO = 0;
            double rollO = 0;
            double yawO = 0;
            double s;
            double v = 0;
            Step st = steps.isEmpty() ? null : steps.get(si);
            if (st != null && t >= st.tStart() && t < st.tEnd()) {
                double frac = (t - st.tStart()) / (st.tEnd() - st.tStart());
                s = st.sStart() + frac * st.length();
                v = st.length() / (st.tEnd() - st.tStart());
                double ramp = 1;
                boolean first = si == 0 || steps.get(si - 1).tEnd() < st.tStart() - 1e-9;
                boolean last = si == steps.size() - 1 || steps.get(si + 1).tStart() > st.tEnd() + 1e-9;
                if (first && frac < 0.25) {
                    ramp = Math.pow(Math.sin(Math.PI / 2 * frac / 0.25), 2);
                }
                if (last && frac > 0.75) {
                    ramp = Math.pow(Math.sin(Math.PI / 2 * (1 - frac) / 0.25), 2);
                }
                boolean closes = closing.get(si);
                if (closes) {
                    // the dip as the trailing foot comes alongside, then the pelvis at rest: no impact after it
                    // (the 8-sample mean shows the dip a fifth of a step late: the ramp starts after it)
                    ramp = frac <= 0.4
                            ? 1
                            : frac >= 0.85 ? 0 : Math.pow(Math.cos(Math.PI / 2 * (frac - 0.4) / 0.45), 2);
                }
                double c = scale[si] * ramp;
                // sideways and forward the closing step moves the pelvis over a foot as a step does
                double cBody = closes && si > 0 ? scale[si - 1] * ramp : c;
                // phase 0 of each cycle at a descending zero of the fundamental: minimum at 1/4, maximum at 3/4
                double ph = 2 * Math.PI * (frac + 0.25);
                double stride = Math.PI * (si + frac);
                up = c * (Math.cos(ph) + u.h2() * Math.cos(2 * ph + u.p2()) + u.h3() * Math.cos(3 * ph + u.p3()));
                fwd = cBody * u.fwd() * Math.cos(ph + u.pf());
                // the speed and distance that forward acceleration gives (the step's own distance unchanged): the
                // within-step speed swing is in the centripetal acceleration and the lean of a turn too
                double w = 2 * Math.PI / (st.tEnd() - st.tStart());
                v += cBody * u.fwd() / w * Math.sin(ph + u.pf());
                s -= cBody * u.fwd() / (w * w) * (Math.cos(ph + u.pf()) - Math.cos(Math.PI / 2 + u.pf()));
                lat = cBody * u.lat() * Math.sin(stride + u.pl());
                pitchO = ramp * u.pitchOscDeg() * Math.sin(ph + 0.7);
                rollO = ramp * u.rollOscDeg() * Math.sin(stride + 1.1);
                yawO = ramp * u.yawOscDeg() * Math.sin(stride - 0.4);
            } else {
                s = sAtTime(t);
                up = 0.004 * G * Math.sin(2 * Math.PI * 0.3 * t + swayPhase);
                fwd = 0.003 * G * Math.sin(2 * Math.PI * 0.23 * t);
                for (double[] fd : fidgets) {
                    double dt = t - fd[0];
                    if (dt >= 0 && dt < fd[2]) {
                        double w = Math.pow(Math.sin(Math.PI * dt / fd[2]), 2);
                        up += 0.012 * G * w * Math.sin(2 * Math.PI * dt / fd[2] * 1.5);
                        lat += fd[1] * w * Math.sin(2 * Math.PI * dt / fd[2]);
                    }
                }
            }
            sAt[j] = s;
            double[] pos = path.at(s);
            double centripetal = v * v * pos[3]; // to the right for a right turn
            upA[j] = up;
            fwdA[j] = fwd;
            latA[j] = lat + centripetal;
            pitchA[j] = u.mountPitchDeg() + pitchO;
            // the trunk leans into a turn, by most of the angle that balances the centripetal acceleration
            rollA[j] = u.mountRollDeg() + rollO + Math.toDegrees(LEAN_INTO_TURN * Math.atan(centripetal / G));
            yawA[j] = Math.toRadians(pos[2] + yawO);
            vA[j] = v;
        }
        double arm = leverArm(u);
        for (int j = 0; j < samples; j++) {
            // the sensor sits `arm` in front of the trunk's vertical axis: turning pulls it towards the axis
            // (omega^2 arm) and swings it sideways (alpha arm); central differences of the trunk yaw
            int a = Math.max(0, j - 1);
            int b = Math.min(samples - 1, j + 1);
            double omega = b > a ? (yawA[b] - yawA[a]) * FS / (b - a) : 0;
            double alpha = j > 0 && j < samples - 1 ? (yawA[j + 1] - 2 * yawA[j] + yawA[j - 1]) * FS * FS : 0;
            double fwd = fwdA[j] - omega * omega * arm;
            double latAll = latA[j] + alpha * arm;
            double[] pos = path.at(sAt[j]);
            double h = Math.toRadians(pos[2]);
            double aN = fwd * Math.cos(h) - latAll * Math.sin(h);
            double aE = fwd * Math.sin(h) + latAll * Math.cos(h);
            // gravity-positive reading: gravity minus the kinematic acceleration (NED)
            double fN = -aN;
            double fE = -aE;
            double fD = G + upA[j];
            double yaw = yawA[j] + Math.toRadians(u.mountYawDeg());
            double pitch = Math.toRadians(pitchA[j]);
            double roll = Math.toRadians(rollA[j]);
            double[] fb = toBody(fN, fE, fD, yaw, pitch, roll);
            double[] local = steel.isEmpty() ? null : Steel.sum(steel, pos[0], pos[1]);
            double[] bb = local == null
                    ? toBody(bN, bE, bD, yaw, pitch, roll)
                    : toBody(bN + local[0], bE + local[1], bD + local[2], yaw, pitch, roll);
            double[][] sI = env.softIron();
            double[] m = new double[3];
            for (int q = 0; q < 3; q++) {
                m[q] = sI[q][0] * bb[0] + sI[q][1] * bb[1] + sI[q][2] * bb[2] + env.hardIronUt()[q];
            }
            int[] r = new int[6];
            for (int q = 0; q < 3; q++) {
                double mg = fb[q] / G * 1000 + env.accBiasMg()[q] + env.accNoiseMg() * rnd.nextGaussian();
                r[q] = (int) Math.max(-2000, Math.min(2000, Math.round(mg)));
                double ut = m[q] + env.magNoiseUt() * rnd.nextGaussian();
                // the magnetometer's range is +-100 uT (paper III-A); steel can take it there
                r[3 + q] = (int) Math.round(Math.max(-100, Math.min(100, ut)) * 100);
            }
            raw[j] = r;
        }
    }

    /** Share of the balancing angle atan(v^2 kappa / g) by which the trunk leans into a turn. */
    static final double LEAN_INTO_TURN = 0.7;

    /**
     * How far the NavMote sits in front of the trunk's vertical axis of rotation, m: on the belt at the
     * front of the waist about 0.1 m; on the lower back behind it.
     */
    static double leverArm(Subject u) {
        return u.name().startsWith("lowerback") ? -0.08 : 0.10;
    }

    /** NED vector to body axes: yaw about down, then pitch about the new right axis, then roll about forward. */
    static double[] toBody(double n, double e, double d, double yaw, double pitch, double roll) {
        double cy = Math.cos(yaw);
        double sy = Math.sin(yaw);
        double x1 = cy * n + sy * e;
        double y1 = -sy * n + cy * e;
        double z1 = d;
        double cp = Math.cos(pitch);
        double sp = Math.sin(pitch);
        double x2 = cp * x1 - sp * z1;
        double z2 = sp * x1 + cp * z1;
        double cr = Math.cos(roll);
        double sr = Math.sin(roll);
        double y3 = cr * y1 + sr * z2;
        double z3 = -sr * y1 + cr * z2;
        return new double[] {x2, y3, z3};
    }

    // ---------------------------------------------------------------- NavMote firmware

    /** The 16-byte lines of the session in lineSeq order (header first), as the firmware stores them. */
    List<byte[]> lines(int navmote, int startXDm, int startYDm, long sessionStartMs, boolean rawMode) {
        List<byte[]> out = new ArrayList<>();
        byte[] hdr = new byte[16];
        hdr[0] = 'H';
        putU16(hdr, 4, navmote);
        putU16(hdr, 6, 3000);
        putU16(hdr, 8, startXDm);
        putU16(hdr, 10, startYDm);
        putU32(hdr, 12, sessionStartMs);
        out.add(hdr);
        int ev = 0;
        int[][] fifo = new int[8][];
        int sign = 0;
        for (int j = 0; j < samples; j++) {
            if (rawMode) {
                out.add(sampleLine('R', j, raw[j]));
            } else {
                sign = extremum(j, fifo, sign, out);
            }
            // an event of sample j goes after the extremum found at j (whose tick is j-1): tick order holds
            while (ev < events.size() && events.get(ev)[0] * FS <= j) {
                byte[] e = new byte[16];
                e[0] = 'E';
                putTick(e, j);
                e[4] = (byte) events.get(ev)[1];
                out.add(e);
                ev++;
            }
        }
        return out;
    }

    private long prevSum;
    private int[] prevMean;

    /** One sample through the 8-sample FIFO and the sign-change rule; returns the new sign. */
    private int extremum(int j, int[][] fifo, int sign, List<byte[]> out) {
        {
            fifo[j & 7] = raw[j];
            if (j < 7) {
                return sign;
            }
            long[] sum = new long[6];
            for (int[] f : fifo) {
                for (int a = 0; a < 6; a++) {
                    sum[a] += f[a];
                }
            }
            int[] mean = new int[6];
            for (int a = 0; a < 6; a++) {
                mean[a] = (int) (sum[a] >> 3); // the MCU's divide-by-8 is a shift (floor)
            }
            if (j > 7) {
                long diff = sum[2] - prevSum;
                int s = diff > 0 ? 1 : diff < 0 ? -1 : sign; // zero difference keeps the previous sign
                if (sign == 1 && s == -1) {
                    out.add(sampleLine('M', j - 1, prevMean));
                } else if (sign == -1 && s == 1) {
                    out.add(sampleLine('m', j - 1, prevMean));
                }
                sign = s;
            }
            prevSum = sum[2];
            prevMean = mean;
        }
        return sign;
    }

    private static byte[] sampleLine(char kind, int tick, int[] v) {
        byte[] b = new byte[16];
        b[0] = (byte) kind;
        putTick(b, tick);
        for (int a = 0; a < 6; a++) {
            putU16(b, 4 + 2 * a, v[a]);
        }
        return b;
    }

    static void putTick(byte[] b, int tick) {
        b[1] = (byte) tick;
        b[2] = (byte) (tick >>> 8);
        b[3] = (byte) (tick >>> 16);
    }

    static void putU16(byte[] b, int at, int v) {
        b[at] = (byte) v;
        b[at + 1] = (byte) (v >>> 8);
    }

    static void putU32(byte[] b, int at, long v) {
        for (int i = 0; i < 4; i++) {
            b[at + i] = (byte) (v >>> (8 * i));
        }
    }
}
