package org.netconsole.maps.matching;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.TrackPoint;

/**
 * Test-side walker: true steps along a polyline, and a dead-reckoning reconstruction of them with
 * the knob errors (start, K, rotation) and per-step noise a real compass and Weinberg estimate have.
 */
public final class SyntheticWalk {

    /** One true step: when it ended, its length and heading (deg, clockwise from north). */
    public record Step(double timeS, double lengthM, double headingDeg) {}

    public final LocalPoint start;
    public final List<Step> steps;

    private SyntheticWalk(LocalPoint start, List<Step> steps) {
        this.start = start;
        this.steps = steps;
    }

    /**
     * Steps of {@code stepM} of arc length along the polyline (the last one shorter so the walk ends
     * exactly at the polyline's end), one per {@code periodS}; each step is the chord between
     * consecutive foot positions.
     */
    public static SyntheticWalk along(List<LocalPoint> polyline, double stepM, double periodS) {
        double[] cum = new double[polyline.size()];
        for (int i = 1; i < cum.length; i++) {
            cum[i] = cum[i - 1] + polyline.get(i).distanceTo(polyline.get(i - 1));
        }
        double total = cum[cum.length - 1];
        List<Step> out = new ArrayList<>();
        LocalPoint pos = polyline.get(0);
        int seg = 1;
        double t = 0;
        for (int k = 1; ; k++) {
            double s = Math.min(total, k * stepM);
            while (seg < cum.length - 1 && cum[seg] < s) {
                seg++;
            }
            double f = (s - cum[seg - 1]) / (cum[seg] - cum[seg - 1]);
            LocalPoint a = polyline.get(seg - 1), b = polyline.get(seg);
            LocalPoint next =
                    new LocalPoint(a.east() + f * (b.east() - a.east()), a.north() + f * (b.north() - a.north()));
            double h = Math.toDegrees(Math.atan2(next.east() - pos.east(), next.north() - pos.north()));
            t += periodS;
            out.add(new Step(t, pos.distanceTo(next), h));
            pos = next;
            if (s >= total) {
                break;
            }
        }
        return new SyntheticWalk(polyline.get(0), out);
    }

    public List<TrackPoint> truth() {
        return reconstruct(start, 1, 0, 0, 0, 0, 0, new Random(0));
    }

    /**
     * Dead reckoning of the true steps: start {@code s}, every length times {@code kFactor} and a
     * Gaussian factor of {@code lengthSigma}, every heading plus {@code rotationDeg}, a Gaussian of
     * {@code headingSigmaDeg} and a heading-dependent compass residual
     * {@code compassAmpDeg * sin(h + compassPhaseDeg)} (what an imperfect hard-iron calibration leaves).
     */
    public List<TrackPoint> reconstruct(
            LocalPoint s,
            double kFactor,
            double rotationDeg,
            double lengthSigma,
            double headingSigmaDeg,
            double compassAmpDeg,
            double compassPhaseDeg,
            Random rnd) {
        List<TrackPoint> out = new ArrayList<>();
        double e = s.east(), n = s.north();
        for (Step st : steps) {
            double l = st.lengthM() * kFactor * (1 + lengthSigma * rnd.nextGaussian());
            double h = st.headingDeg()
                    + rotationDeg
                    + headingSigmaDeg * rnd.nextGaussian()
                    + compassAmpDeg * Math.sin(Math.toRadians(st.headingDeg() + compassPhaseDeg));
            e += l * Math.sin(Math.toRadians(h));
            n += l * Math.cos(Math.toRadians(h));
            out.add(new TrackPoint(st.timeS(), e, n, false));
        }
        return out;
    }

    public double durationS() {
        return steps.get(steps.size() - 1).timeS();
    }
}
