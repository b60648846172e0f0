package org.netconsole.e2e.independent;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.netconsole.core.testing.Measurements.Measurement;

/**
 * The generator's pelvis read as tools/realgait/pelvis_speed.py reads the real lower backs (UNISS-UNIGE S001-S010:
 * forward acceleration leads the vertical by 1.42-2.35 rad at 0.63-1.21 of its amplitude; an extremum's 8-sample
 * window holds v^2 1.10 / 0.92 of (mean v)^2 at maxima / minima), so the two can be compared figure for figure:
 * per subject, over the steady steps of a lower-back walk, the fundamental (step frequency, one true step a cycle) of
 * the sensor's forward reading against its vertical one, and the speed (from the true distance along the path) in the
 * windows of the firmware's extrema. A measurement command: {@code mvn -B -q -pl e2e -am test -DskipTests
 * -Dmeasure=IndependentPelvisMeasure}.
 */
class IndependentPelvisMeasure {
    IndependentPelvisMeasure(Path dir) {}

    @Measurement
    void pelvis() {
        for (Subject u : Subject.lowerBackSet()) {
            FieldWalk w = Trials.lowerBackWalk(u, 1.0, 1);
            double re = 0;
            double im = 0;
            List<Double> ratio = new ArrayList<>();
            for (int k = 3; k < w.steps.size() - 3; k++) {
                FieldWalk.Step st = w.steps.get(k);
                int a = (int) Math.ceil(st.tStart() * FieldWalk.FS);
                int b = (int) Math.ceil(st.tEnd() * FieldWalk.FS);
                double[] cu = fundamental(w, a, b, st, 2, 1);
                double[] cf = fundamental(w, a, b, st, 0, -1); // gravity-positive X: forward acceleration is -X
                // cf / cu, as a unit phasor
                double pr = cf[0] * cu[0] + cf[1] * cu[1];
                double pi = cf[1] * cu[0] - cf[0] * cu[1];
                double m = Math.hypot(pr, pi);
                re += pr / m;
                im += pi / m;
                ratio.add(Math.hypot(cf[0], cf[1]) / Math.hypot(cu[0], cu[1]));
            }
            List<Double> atMax = new ArrayList<>();
            List<Double> atMin = new ArrayList<>();
            for (byte[] line : w.lines(1, 0, 0, 0, false)) {
                if (line[0] != 'M' && line[0] != 'm') {
                    continue;
                }
                int tick = (line[1] & 0xff) | (line[2] & 0xff) << 8 | (line[3] & 0xff) << 16;
                int k = stepAt(w, tick / FieldWalk.FS);
                if (k < 3 || k >= w.steps.size() - 3 || tick < 8) {
                    continue;
                }
                FieldWalk.Step st = w.steps.get(k);
                double mean = st.length() / (st.tEnd() - st.tStart());
                double v2 = 0;
                for (int j = tick - 7; j <= tick; j++) {
                    double v = (w.sAt[j + 1] - w.sAt[j - 1]) * FieldWalk.FS / 2;
                    v2 += v * v / 8;
                }
                (line[0] == 'M' ? atMax : atMin).add(v2 / (mean * mean));
            }
            System.out.printf(
                    Locale.ROOT,
                    "MEASURE pelvis %s: window v^2 / V^2 at maxima %.3f, minima %.3f; forward acceleration leads the"
                            + " vertical by %+.2f rad, amplitude %.2f of it%n",
                    u.name(),
                    median(atMax),
                    median(atMin),
                    Math.atan2(im, re),
                    median(ratio));
        }
    }

    /** Fourier coefficient at one cycle per true step of channel {@code axis} (times {@code sign}), mean removed. */
    private static double[] fundamental(FieldWalk w, int a, int b, FieldWalk.Step st, int axis, int sign) {
        double mean = 0;
        for (int j = a; j < b; j++) {
            mean += w.raw[j][axis];
        }
        mean /= b - a;
        double re = 0;
        double im = 0;
        for (int j = a; j < b; j++) {
            double x = 2 * Math.PI * (j / FieldWalk.FS - st.tStart()) / (st.tEnd() - st.tStart());
            double v = sign * (w.raw[j][axis] - mean);
            re += v * Math.cos(x);
            im -= v * Math.sin(x);
        }
        return new double[] {re, im};
    }

    private static int stepAt(FieldWalk w, double t) {
        for (int k = 0; k < w.steps.size(); k++) {
            if (t >= w.steps.get(k).tStart() && t < w.steps.get(k).tEnd()) {
                return k;
            }
        }
        return -1;
    }

    private static double median(List<Double> x) {
        return Operator.median(x.stream().mapToDouble(Double::doubleValue).toArray());
    }
}
