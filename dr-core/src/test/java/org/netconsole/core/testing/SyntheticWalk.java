package org.netconsole.core.testing;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.netconsole.core.msg.Line;
import org.netconsole.core.msg.Message;

/**
 * Test data with exact geometry: a sinusoidal gait sampled at 30 Hz through a tilted, hard-iron
 * disturbed sensor, turned into lines by the NavMote's own on-board rule (or kept raw). Deliberately
 * simple and independent of the production code, so tests check the algorithm against physics.
 */
public final class SyntheticWalk {
    public static final double G = 9.80665;
    public static final double RATE = 30.0;

    /** A stretch of walking (or standing) at a constant turn rate. */
    public record Segment(double durationS, double turnRateDegS, boolean walking) {}

    /** Gait and sensor set-up. Accelerations m/s^2, fields microtesla, angles degrees. */
    public record Gait(
            double stepHz,
            double stepLengthM,
            double vertAmp,
            double fwdAmp,
            double latAmp,
            double noise,
            double pitchDeg,
            double rollDeg,
            double hardX,
            double hardY,
            double hardZ,
            double softX,
            double softY,
            double rollOscDeg) {
        public static Gait normal() {
            return new Gait(1.9, 0.72, 3.0, 1.5, 0.8, 0.05, 6, -4, 0, 0, 0, 1, 1, 0);
        }

        /**
         * The pelvis rolled by {@code deg} at the stride frequency (pelvic obliquity), peaking between the extrema: each
         * step's own two extrema are then tilted alike, alternately one way and the other from step to step.
         */
        public Gait withRollOscillation(double deg) {
            return new Gait(
                    stepHz,
                    stepLengthM,
                    vertAmp,
                    fwdAmp,
                    latAmp,
                    noise,
                    pitchDeg,
                    rollDeg,
                    hardX,
                    hardY,
                    hardZ,
                    softX,
                    softY,
                    deg);
        }

        public Gait withAmplitude(double v, double f, double l) {
            return new Gait(
                    stepHz,
                    stepLengthM,
                    v,
                    f,
                    l,
                    noise,
                    pitchDeg,
                    rollDeg,
                    hardX,
                    hardY,
                    hardZ,
                    softX,
                    softY,
                    rollOscDeg);
        }

        public Gait withHardIron(double x, double y, double z, double sx, double sy) {
            return new Gait(
                    stepHz,
                    stepLengthM,
                    vertAmp,
                    fwdAmp,
                    latAmp,
                    noise,
                    pitchDeg,
                    rollDeg,
                    x,
                    y,
                    z,
                    sx,
                    sy,
                    rollOscDeg);
        }

        public Gait withTilt(double pitch, double roll) {
            return new Gait(
                    stepHz,
                    stepLengthM,
                    vertAmp,
                    fwdAmp,
                    latAmp,
                    noise,
                    pitch,
                    roll,
                    hardX,
                    hardY,
                    hardZ,
                    softX,
                    softY,
                    rollOscDeg);
        }
    }

    /** What happened: the lines, true step count and walked distance, true position at every sample. */
    public record Result(
            List<Line> lines, int trueSteps, double trueDistance, double[] east, double[] north, double[] headingDeg) {
        /** EXFIL messages carrying the lines, lineSeq mod 65536. */
        public List<Message> exfil(int navmote, int session) {
            List<Message> out = new ArrayList<>();
            for (int i = 0; i < lines.size(); i++) {
                out.add(new Message.Exfil(101, navmote, session, 1, i & 0xFFFF, lines.get(i)));
            }
            return out;
        }

        /**
         * {@link #exfil} with the header's rate corrupted as a NetMote's EEPROM fault does it under a good CRC: the
         * rate's high byte flipped, 3000 -> 30136 centi-Hz.
         */
        public List<Message> exfilWithCorruptedRate(int navmote, int session) {
            List<Message> out = exfil(navmote, session);
            Message.Exfil x = (Message.Exfil) out.get(0);
            Line.Header h = (Line.Header) x.line();
            out.set(
                    0,
                    x.withLine(new Line.Header(
                            h.tick(),
                            h.navmote(),
                            h.rateCentiHz() ^ 0x7E00,
                            h.startXDm(),
                            h.startYDm(),
                            h.sessionStartGlobalMs())));
            return out;
        }
    }

    private SyntheticWalk() {}

    public static Result generate(
            List<Segment> segments,
            double startHeadingDeg,
            Gait g,
            boolean raw,
            long seed,
            double startE,
            double startN,
            List<int[]> events) {
        Random rnd = new Random(seed);
        int total = 0;
        for (Segment s : segments) {
            total += (int) Math.round(s.durationS() * RATE);
        }
        double[] east = new double[total];
        double[] north = new double[total];
        double[] hdg = new double[total];
        int[][] ch = new int[total][6];
        double bh = 20.0;
        double bv = 45.0;
        double psi = Math.toRadians(startHeadingDeg);
        double phase = 0;
        double x = startE;
        double y = startN;
        double dist = 0;
        double th = Math.toRadians(g.pitchDeg());
        double ph = Math.toRadians(g.rollDeg());
        int i = 0;
        for (Segment s : segments) {
            int n = (int) Math.round(s.durationS() * RATE);
            for (int k = 0; k < n; k++, i++) {
                double dt = 1 / RATE;
                double av = 0;
                double af = 0;
                double al = 0;
                if (s.walking()) {
                    double v = g.stepLengthM() * g.stepHz();
                    x += v * dt * Math.sin(psi);
                    y += v * dt * Math.cos(psi);
                    dist += v * dt;
                    phase += 2 * Math.PI * g.stepHz() * dt;
                    psi += Math.toRadians(s.turnRateDegS()) * dt;
                    av = g.vertAmp() * Math.sin(phase);
                    af = g.fwdAmp() * Math.sin(phase);
                    al = g.latAmp() * Math.sin(phase / 2);
                }
                east[i] = x;
                north[i] = y;
                hdg[i] = Math.toDegrees(psi);
                double aN = af * Math.cos(psi) - al * Math.sin(psi);
                double aE = af * Math.sin(psi) + al * Math.cos(psi);
                double aD = -av;
                double roll = ph + (s.walking() ? Math.toRadians(g.rollOscDeg()) * Math.sin(phase / 2) : 0);
                double[] f = toSensor(-aN, -aE, G - aD, psi, th, roll);
                double[] m = toSensor(bh, 0, bv, psi, th, roll);
                ch[i][0] = (int) Math.round((f[0] + g.noise() * rnd.nextGaussian()) / G * 1000);
                ch[i][1] = (int) Math.round((f[1] + g.noise() * rnd.nextGaussian()) / G * 1000);
                ch[i][2] = (int) Math.round((f[2] + g.noise() * rnd.nextGaussian()) / G * 1000);
                ch[i][3] = (int) Math.round((g.softX() * m[0] + g.hardX()) * 100 + 2 * rnd.nextGaussian());
                ch[i][4] = (int) Math.round((g.softY() * m[1] + g.hardY()) * 100 + 2 * rnd.nextGaussian());
                ch[i][5] = (int) Math.round((m[2] + g.hardZ()) * 100 + 2 * rnd.nextGaussian());
            }
        }
        int trueSteps = (int) Math.floor(phase / (2 * Math.PI));
        List<Line> lines = new ArrayList<>();
        lines.add(new Line.Header(0, 0x8001, 3000, (int) Math.round(startE * 10), (int) Math.round(startN * 10), 1000));
        int ev = 0;
        List<int[]> evs = events == null ? List.of() : events;
        if (raw) {
            for (int t = 0; t < total; t++) {
                while (ev < evs.size() && evs.get(ev)[0] <= t) {
                    lines.add(new Line.Event(evs.get(ev)[0], evs.get(ev)[1]));
                    ev++;
                }
                lines.add(new Line.Sample(
                        Line.SampleKind.RAW, t, ch[t][0], ch[t][1], ch[t][2], ch[t][3], ch[t][4], ch[t][5]));
            }
        } else {
            long prev = 0;
            int sign = 0;
            for (int t = 7; t < total; t++) {
                while (ev < evs.size() && evs.get(ev)[0] <= t) {
                    lines.add(new Line.Event(evs.get(ev)[0], evs.get(ev)[1]));
                    ev++;
                }
                long sum = 0;
                for (int j = t - 7; j <= t; j++) {
                    sum += ch[j][2];
                }
                if (t > 7) {
                    int sNew = sum > prev ? 1 : sum < prev ? -1 : sign;
                    if (sign != 0 && sNew != sign) {
                        int e = t - 1;
                        int[] mean = new int[6];
                        for (int c = 0; c < 6; c++) {
                            long acc = 0;
                            for (int j = e - 7; j <= e; j++) {
                                acc += ch[j][c];
                            }
                            mean[c] = (int) Math.round(acc / 8.0);
                        }
                        lines.add(new Line.Sample(
                                sign > 0 ? Line.SampleKind.MAX : Line.SampleKind.MIN,
                                e,
                                mean[0],
                                mean[1],
                                mean[2],
                                mean[3],
                                mean[4],
                                mean[5]));
                    }
                    sign = sNew;
                }
                prev = sum;
            }
        }
        return new Result(lines, trueSteps, dist, east, north, hdg);
    }

    /** NED vector seen by a sensor with heading psi, pitch th, roll ph (Z-Y-X). */
    static double[] toSensor(double n, double e, double d, double psi, double th, double ph) {
        // inverse yaw
        double x1 = Math.cos(psi) * n + Math.sin(psi) * e;
        double y1 = -Math.sin(psi) * n + Math.cos(psi) * e;
        double z1 = d;
        // inverse pitch
        double x2 = Math.cos(th) * x1 - Math.sin(th) * z1;
        double z2 = Math.sin(th) * x1 + Math.cos(th) * z1;
        // inverse roll
        double y3 = Math.cos(ph) * y1 + Math.sin(ph) * z2;
        double z3 = -Math.sin(ph) * y1 + Math.cos(ph) * z2;
        return new double[] {x2, y3, z3};
    }

    /** Straight walk of about {@code metres} heading {@code headingDeg}. */
    public static Result straight(double metres, double headingDeg, Gait g, long seed) {
        double v = g.stepLengthM() * g.stepHz();
        return generate(
                List.of(new Segment(1.0, 0, false), new Segment(metres / v, 0, true), new Segment(1.0, 0, false)),
                headingDeg,
                g,
                false,
                seed,
                0,
                0,
                null);
    }
}
