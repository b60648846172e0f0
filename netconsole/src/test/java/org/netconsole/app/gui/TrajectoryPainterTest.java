package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.PathIterator;
import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.netconsole.core.trajectory.Trajectory;

/** The painter's path simplification keeps every step within tolerance of what is drawn. */
class TrajectoryPainterTest {

    private static Trajectory walk(int n, double turnRate, double noise, long seed, int gapEvery) {
        java.util.Random r = new java.util.Random(seed);
        double[] t = new double[n];
        double[] e = new double[n];
        double[] no = new double[n];
        double[] h = new double[n];
        double[] l = new double[n];
        boolean[] interp = new boolean[n];
        double x = 0;
        double y = 0;
        double heading = 0;
        for (int i = 0; i < n; i++) {
            heading += turnRate + noise * r.nextGaussian();
            l[i] = 0.7;
            x += l[i] * Math.sin(heading);
            y += l[i] * Math.cos(heading);
            e[i] = x;
            no[i] = y;
            t[i] = i * 0.55;
            h[i] = Math.toDegrees(heading);
            interp[i] = gapEvery > 0 && (i / gapEvery) % 5 == 4;
        }
        return new Trajectory(n, t, e, no, h, l, interp, 0, 0, 0.7 * n);
    }

    private static List<double[]> segments(Path2D.Float p) {
        List<double[]> out = new ArrayList<>();
        double[] c = new double[6];
        double lx = 0;
        double ly = 0;
        for (PathIterator it = p.getPathIterator(null); !it.isDone(); it.next()) {
            int type = it.currentSegment(c);
            if (type == PathIterator.SEG_LINETO) {
                out.add(new double[] {lx, ly, c[0], c[1]});
            }
            lx = c[0];
            ly = c[1];
        }
        return out;
    }

    @Property(tries = 40)
    void everyStepIsWithinToleranceOfTheDrawnPath(@ForAll @IntRange(min = 2, max = 3000) int n,
                                                   @ForAll @DoubleRange(min = -0.1, max = 0.1) double turn,
                                                   @ForAll @DoubleRange(min = 0, max = 0.5) double noise,
                                                   @ForAll @DoubleRange(min = 0.05, max = 40) double scale,
                                                   @ForAll @IntRange(min = 0, max = 50) int gapEvery) {
        Trajectory t = walk(n, turn, noise, n * 31L + gapEvery, gapEvery);
        Viewport vp = new Viewport(scale, 600, 400);
        Path2D.Float solid = new Path2D.Float();
        Path2D.Float dashed = new Path2D.Float();
        double tol = 0.35;
        TrajectoryPainter.simplify(t, vp, tol, solid, dashed);
        List<double[]> segs = new ArrayList<>(segments(solid));
        segs.addAll(segments(dashed));
        for (int i = 0; i < n; i++) {
            double x = vp.toScreenX(t.east()[i]);
            double y = vp.toScreenY(t.north()[i]);
            double best = Double.MAX_VALUE;
            for (double[] s : segs) {
                best = Math.min(best, Line2D.ptSegDist(s[0], s[1], s[2], s[3], x, y));
            }
            assertThat(best).as("step %d of %d", i, n).isLessThanOrEqualTo(tol + 1e-3);
        }
        assertThat(segs.size()).isLessThanOrEqualTo(n);
    }

    @Property(tries = 5)
    void aSmoothLongWalkNeedsFarFewerSegmentsThanSteps(@ForAll @IntRange(min = 20000, max = 25000) int n) {
        Trajectory t = walk(n, 0.002, 0.01, 7, 0);
        Path2D.Float solid = new Path2D.Float();
        TrajectoryPainter.simplify(t, new Viewport(0.6, 600, 400), 0.35, solid, new Path2D.Float());
        assertThat(segments(solid).size()).isLessThan(n / 10);
    }
}
