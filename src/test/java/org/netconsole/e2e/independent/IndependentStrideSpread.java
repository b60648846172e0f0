package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.dr.DeadReckoning;
import org.netconsole.core.dr.PreparedSession;
import org.netconsole.core.dr.TimeSpan;
import org.netconsole.core.heading.CalibrationRefiner;
import org.netconsole.core.heading.CompassCalibration;
import org.netconsole.core.heading.CompassCalibrator;
import org.netconsole.core.msg.Message;
import org.netconsole.core.step.DetectorSettings;
import org.netconsole.core.step.Extremum;
import org.netconsole.core.testing.Measurements.Measurement;
import org.netconsole.link.dump.PacketInput;

/**
 * The measurement behind docs/DEAD_RECKONING.md "Heading bias on straights" (the walk's ellipse from
 * single extrema or from their stride means): on the 1-lap track (lossless) and its K walk, the mean step
 * heading error (4-extremum circular means, against the direction walked plus the mounting yaw) on both
 * straights and on the K walk's straight, with the walk's ellipse fitted to the single extrema, to their
 * stride means (what {@code process} does), and to the single extrema tilt-compensated with the
 * generator's true attitude (the reference), with one generator feature at a time. A measurement command
 * (asserts nothing): {@code mvn -B -q -pl e2e -am test -DskipTests -Dmeasure=IndependentStrideSpread};
 * prints SPREAD lines.
 */
class IndependentStrideSpread {
    final Path dir;

    IndependentStrideSpread(Path dir) {
        this.dir = dir;
    }

    static PreparedSession prepare(Trials.Trial t, Path d) throws Exception {
        Path p = t.write(d);
        List<Message> msgs = new ArrayList<>();
        PacketInput.read(p.resolve("relay.uart"), rp -> msgs.add(rp.message()));
        return DeadReckoning.prepare(DeadReckoning.reassemble(msgs).get(0), DetectorSettings.DEFAULTS);
    }

    /** The generator's attitude {yaw, pitch, roll} deg at sample j, as FieldWalk.synthesise sets it. */
    static double[] attitude(FieldWalk w, int j) {
        Subject u = w.subject;
        double t = j / FieldWalk.FS;
        int si = 0;
        while (si < w.steps.size() - 1 && w.steps.get(si).tEnd() <= t) {
            si++;
        }
        double pitchO = 0;
        double rollO = 0;
        double yawO = 0;
        FieldWalk.Step st = w.steps.get(si);
        if (t >= st.tStart() && t < st.tEnd()) {
            double frac = (t - st.tStart()) / (st.tEnd() - st.tStart());
            double ramp = 1;
            boolean first = si == 0 || w.steps.get(si - 1).tEnd() < st.tStart() - 1e-9;
            boolean last = si == w.steps.size() - 1 || w.steps.get(si + 1).tStart() > st.tEnd() + 1e-9;
            if (first && frac < 0.25) {
                ramp = Math.pow(Math.sin(Math.PI / 2 * frac / 0.25), 2);
            }
            if (last && frac > 0.75) {
                ramp = Math.pow(Math.sin(Math.PI / 2 * (1 - frac) / 0.25), 2);
            }
            double ph = 2 * Math.PI * (frac + 0.25);
            double stride = Math.PI * (si + frac);
            pitchO = ramp * u.pitchOscDeg() * Math.sin(ph + 0.7);
            rollO = ramp * u.rollOscDeg() * Math.sin(stride + 1.1);
            yawO = ramp * u.yawOscDeg() * Math.sin(stride - 0.4);
        }
        double h = w.path.at(w.sAt[j])[2];
        return new double[] {h + u.mountYawDeg() + yawO, u.mountPitchDeg() + pitchO, u.mountRollDeg() + rollO};
    }

    /** Each step extremum's (Hx, Hy) tilt-compensated with the true gravity of its 8-sample window. */
    static double[][] trueTiltField(FieldWalk w, PreparedSession ps) {
        int m = ps.steps().count();
        double[][] out = new double[2][2 * m];
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < 2; j++) {
                Extremum e = j == 0
                        ? ps.steps().maxima().get(i)
                        : ps.steps().minima().get(i);
                double[] g = new double[3];
                for (int q = e.tick() - 7; q <= e.tick(); q++) { // the line's 8 samples end at its tick
                    double[] a = attitude(w, q);
                    double[] gb =
                            FieldWalk.toBody(0, 0, 1, Math.toRadians(a[0]), Math.toRadians(a[1]), Math.toRadians(a[2]));
                    for (int c = 0; c < 3; c++) {
                        g[c] += gb[c];
                    }
                }
                double norm = Math.sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
                double wx = g[0] / norm;
                double wy = g[1] / norm;
                double wz = g[2] / norm;
                double hz = wx * e.mx() + wy * e.my() + wz * e.mz();
                out[0][2 * i + j] = e.mx() - wx * hz;
                out[1][2 * i + j] = wy * e.mz() - wz * e.my();
            }
        }
        return out;
    }

    /** The extrema outside the calibration walk, as PreparedSession hands them to the refinement. */
    static double[][] outside(PreparedSession ps, double[] hx, double[] hy) {
        TimeSpan span = ps.calibrationSpanS().orElseThrow();
        double[] x = new double[hx.length];
        double[] y = new double[hy.length];
        int c = 0;
        for (int i = 0; i < ps.steps().count(); i++) {
            for (int j = 0; j < 2; j++) {
                int tick = j == 0
                        ? ps.steps().maxima().get(i).tick()
                        : ps.steps().minima().get(i).tick();
                double t = tick / ps.sampleRateHz();
                if (!span.contains(t)) {
                    x[c] = hx[2 * i + j];
                    y[c++] = hy[2 * i + j];
                }
            }
        }
        return new double[][] {Arrays.copyOf(x, c), Arrays.copyOf(y, c)};
    }

    /** Mean step heading error (deg) per piece: straight 1, straight 2 of the track, or the K walk's straight. */
    static double[] straights(
            FieldWalk w, PreparedSession ps, double[] hx, double[] hy, CompassCalibration cal, boolean track) {
        int m = ps.steps().count();
        double[] ux = new double[2 * m];
        double[] uy = new double[2 * m];
        for (int k = 0; k < 2 * m; k++) {
            double x = cal.x(hx[k], hy[k]);
            double y = cal.y(hx[k], hy[k]);
            ux[k] = x / Math.hypot(x, y);
            uy[k] = y / Math.hypot(x, y);
        }
        double circle = w.sAtTime(w.events.get(1)[0]); // the calibration circle ends at 'E' 2
        double bend = Math.PI * 36.8;
        double[] sum = new double[2];
        int[] n = new int[2];
        for (int i = 1; i + 1 < m; i++) {
            double s = w.sAt[ps.steps().minima().get(i).tick()] - circle;
            int piece = s < 0 ? -1 : !track ? 0 : s < 84.39 ? 0 : s > 84.39 + bend && s < 2 * 84.39 + bend ? 1 : -1;
            if (piece < 0) {
                continue;
            }
            double x = ux[2 * i - 1] + ux[2 * i] + ux[2 * i + 1] + ux[2 * i + 2];
            double y = uy[2 * i - 1] + uy[2 * i] + uy[2 * i + 1] + uy[2 * i + 2];
            double est = Math.toDegrees(Math.atan2(y, x)) + Trials.DECLINATION_DEG;
            sum[piece] += Operator.wrap(est - w.path.at(s + circle)[2] - w.subject.mountYawDeg());
            n[piece]++;
        }
        return new double[] {sum[0] / n[0], sum[1] / Math.max(1, n[1])};
    }

    void variant(String name, Subject u, FieldWalk.Environment env, long seed) throws Exception {
        String tag = name.replaceAll("[^a-z0-9]", "_") + seed;
        Trials.Trial t = Trials.track(u, 1, Network.Config.lossless(), seed, env);
        PreparedSession ps = prepare(t, dir.resolve("t-" + tag));
        FieldWalk w = t.sessions().get(0).walk();
        Trials.Trial kt = Trials.kTrial(u, Network.Config.lossless(), seed - 1, env, Trials.Circle.drawn(u, seed - 1));
        PreparedSession kps = prepare(kt, dir.resolve("k-" + tag));
        FieldWalk kw = kt.sessions().get(0).walk();
        double[][] f = ps.horizontalField().series();
        double[][] kf = kps.horizontalField().series();
        double[][] tt = trueTiltField(w, ps);
        double[][] ktt = trueTiltField(kw, kps);
        CompassCalibration base =
                ps.autoCalibration(CompassCalibrator.Method.PERCENTILE, false).calibration();
        double[][] single = outside(ps, f[0], f[1]);
        double[][] trueSingle = outside(ps, tt[0], tt[1]);
        CompassCalibration[] cals = {
            CalibrationRefiner.refine(base, single[0], single[1], single[0].length)
                    .calibration(),
            ps.refineOverWalk(
                            base,
                            ps.calibrationSpanS().get().fromS(),
                            ps.calibrationSpanS().get().toS())
                    .calibration(),
            CalibrationRefiner.refine(base, trueSingle[0], trueSingle[1], trueSingle[0].length)
                    .calibration()
        };
        StringBuilder sb = new StringBuilder();
        for (int v = 0; v < cals.length; v++) {
            double[] tr = straights(w, ps, v == 2 ? tt[0] : f[0], v == 2 ? tt[1] : f[1], cals[v], true);
            double[] k = straights(kw, kps, v == 2 ? ktt[0] : kf[0], v == 2 ? ktt[1] : kf[1], cals[v], false);
            sb.append(String.format(
                    Locale.ROOT,
                    " | %+.2f / %+.2f / %+.2f, %.4f, %+.4f",
                    tr[0],
                    tr[1],
                    k[0],
                    cals[v].ysf() / cals[v].xsf(),
                    cals[v].xy()));
        }
        System.out.println(String.format(Locale.ROOT, "SPREAD | %s | %d%s |", name, seed, sb));
    }

    @Measurement
    void strideSpread() throws Exception {
        FieldWalk.Environment env = FieldWalk.Environment.field(Trials.DECLINATION_DEG);
        Subject u = Subject.waistNormal();
        Subject calm = u.withYawOsc(0).withSway(0).withoutTiltOsc();
        // The stride-periodic swings alone, with no sway and no pelvis yaw beside them.
        Subject pitchOnly = calm.withTiltOsc(u.pitchOscDeg(), 0);
        Subject rollOnly = calm.withTiltOsc(0, u.rollOscDeg());
        System.out.println("SPREAD | variant | track seed | single extrema: straight 1 / straight 2 / K walk deg, "
                + "ysf/xsf, xy | stride means (process) | true tilt, single extrema |");
        for (long seed : new long[] {22, 42}) {
            variant("baseline", u, env, seed);
            variant("none of the four", calm, env.withSoftIronXY(0), seed);
        }
        long seed = 22;
        variant("pelvis yaw osc only", calm.withYawOsc(u.yawOscDeg()), env, seed);
        variant("walking sway only", u.withYawOsc(0).withoutTiltOsc(), env, seed);
        variant("pitch osc only", pitchOnly, env, seed);
        variant("roll osc only", rollOnly, env, seed);
        variant("roll osc + yaw osc", rollOnly.withYawOsc(u.yawOscDeg()), env, seed);
        variant("baseline, no soft-iron xy", u, env.withSoftIronXY(0), seed);
    }
}
