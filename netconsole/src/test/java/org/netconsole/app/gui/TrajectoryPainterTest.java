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
import org.netconsole.toolkit.Palette;
import org.netconsole.toolkit.Viewport;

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
    void everyStepIsWithinToleranceOfTheDrawnPath(
            @ForAll @IntRange(min = 2, max = 3000) int n,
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

    /**
     * Pixels in the square of side 2r about (x, y) that are {@code c} or a blend of it with the light
     * background (antialiased lines): the channel where {@code c} is strongest stays 50 above the others'.
     */
    private static int count(java.awt.image.BufferedImage img, java.awt.Color c, int x, int y, int r) {
        int n = 0;
        int[] cc = {c.getRed(), c.getGreen(), c.getBlue()};
        int top = cc[0] >= cc[1] && cc[0] >= cc[2] ? 0 : cc[1] >= cc[2] ? 1 : 2;
        for (int j = Math.max(0, y - r); j < Math.min(img.getHeight(), y + r); j++) {
            for (int i = Math.max(0, x - r); i < Math.min(img.getWidth(), x + r); i++) {
                int rgb = img.getRGB(i, j);
                int[] p = {rgb >> 16 & 0xFF, rgb >> 8 & 0xFF, rgb & 0xFF};
                n += p[top] > p[(top + 1) % 3] + 50 && p[top] > p[(top + 2) % 3] + 50 ? 1 : 0;
            }
        }
        return n;
    }

    private static java.awt.image.BufferedImage paint(Trajectory t, Viewport vp, TrajectoryPainter.LoopMark m) {
        java.awt.image.BufferedImage img =
                new java.awt.image.BufferedImage(600, 400, java.awt.image.BufferedImage.TYPE_INT_RGB);
        java.awt.Graphics2D g = img.createGraphics();
        g.setFont(new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.PLAIN, 12));
        TrajectoryPainter.paint(g, 600, 400, vp, Palette.LIGHT, t, List.of(), null, Double.NaN, false, m);
        g.dispose();
        return img;
    }

    /** A square walk that ends where it started, as the loop closure leaves it. */
    private static Trajectory closedSquare() {
        int n = 40;
        double[] t = new double[n], e = new double[n], no = new double[n], h = new double[n], l = new double[n];
        for (int i = 0; i < n; i++) {
            int side = i / 10;
            double f = (i % 10 + 1) / 10.0;
            double[][] c = {{0, 0}, {0, 20}, {20, 20}, {20, 0}, {0, 0}};
            e[i] = c[side][0] + f * (c[side + 1][0] - c[side][0]);
            no[i] = c[side][1] + f * (c[side + 1][1] - c[side][1]);
            t[i] = i;
            l[i] = 2;
        }
        return new Trajectory(n, t, e, no, h, l, new boolean[n], 0, 0, 2.0 * n);
    }

    @org.junit.jupiter.api.Test
    void theLoopMarkShowsTheOpenEndAnArrowToTheStartAndTheClosedEndAsARingedStart() {
        Trajectory t = closedSquare();
        Viewport vp = new Viewport(10, 150, 300); // 10 px/m, world origin at (150, 300)
        java.awt.Color end = Palette.LIGHT.end();
        int ox = (int) vp.toScreenX(-8), oy = (int) vp.toScreenY(-6); // the open walk ended 10 m off
        int mx = (int) vp.toScreenX(-4), my = (int) vp.toScreenY(-3); // half-way to the start
        java.awt.image.BufferedImage open = paint(t, vp, null);
        java.awt.image.BufferedImage marked = paint(t, vp, new TrajectoryPainter.LoopMark(-8, -6, 10));
        assertThat(count(open, end, ox, oy, 8)).isZero();
        assertThat(count(marked, end, ox, oy, 8)).as("the open end's outline").isPositive();
        assertThat(count(open, end, mx, my, 3)).isZero();
        assertThat(count(marked, end, mx, my, 3)).as("the arrow").isPositive();
        // the walk ends on its start: no E square, the S marker ringed in the end's colour
        int sx = (int) vp.toScreenX(0), sy = (int) vp.toScreenY(0);
        assertThat(count(open, end, sx, sy, 14)).isPositive();
        assertThat(count(open, Palette.LIGHT.start(), sx, sy, 6)).isPositive();
        // an open end off the view still gets its label inside it
        java.awt.image.BufferedImage edge = paint(t, vp, new TrajectoryPainter.LoopMark(-400, 0, 400));
        // (its frame's top edge, above the arrow's shaft along y = 300)
        assertThat(count(edge, end, 40, 290, 4))
                .as("the label's frame at the left edge")
                .isPositive();
        assertThat(count(marked, end, 40, 290, 4)).isZero();
    }

    /** A straight walk east, 60 steps of 0.7 m; steps 20-29 magnetically disturbed, 24-29 of them bridged. */
    static Trajectory disturbedLine(boolean flag) {
        int n = 60;
        double[] t = new double[n], e = new double[n], no = new double[n], h = new double[n], l = new double[n];
        boolean[] dist = new boolean[n];
        boolean[] br = new boolean[n];
        for (int i = 0; i < n; i++) {
            e[i] = 0.7 * (i + 1);
            t[i] = 0.55 * (i + 1);
            h[i] = 90;
            l[i] = 0.7;
            dist[i] = flag && i >= 20 && i <= 29;
            br[i] = flag && i >= 24 && i <= 29;
        }
        return new Trajectory(n, t, e, no, h, l, new boolean[n], 0, 0, 0.7 * n, dist, br);
    }

    @org.junit.jupiter.api.Test
    void aDisturbedStretchIsShadedUnderTheWalkAndItsBridgedStepsDrawnInTheDisturbanceHue() {
        Viewport vp = new Viewport(12, 300, 200); // 12 px a metre, centred on (0, 0): shift it onto the walk
        vp = vp.pan(-12 * 21, 0);
        java.awt.image.BufferedImage with = paint(disturbedLine(true), vp, null);
        java.awt.image.BufferedImage without = paint(disturbedLine(false), vp, null);
        java.awt.Color band = Palette.LIGHT.disturbed();
        // 4 px beside the line: inside the 11 px band, outside the 2.2 px line
        int xDisturbed = (int) vp.toScreenX(0.7 * 23);
        int xClean = (int) vp.toScreenX(0.7 * 12);
        int y = (int) vp.toScreenY(0) - 4;
        assertThat(tinted(with.getRGB(xDisturbed, y), band))
                .as("shaded beside a disturbed step")
                .isTrue();
        assertThat(tinted(with.getRGB(xClean, y), band))
                .as("not beside a clean one")
                .isFalse();
        assertThat(tinted(without.getRGB(xDisturbed, y), band))
                .as("not without the flags")
                .isFalse();
        // on the line: the bridged steps in the disturbance hue (dotted), the others in the received blue
        int xBridged = (int) vp.toScreenX(0.7 * 27);
        int yLine = (int) vp.toScreenY(0);
        assertThat(count(with, band, xBridged, yLine, 6))
                .as("bridged steps in the disturbance hue")
                .isGreaterThan(3);
        assertThat(count(with, Palette.LIGHT.received(), xBridged, yLine, 6))
                .as("not in the received blue")
                .isZero();
        assertThat(count(without, Palette.LIGHT.received(), xBridged, yLine, 6)).isGreaterThan(3);
    }

    /** Whether a pixel is the background with some of {@code c} blended in (reddest channel lifted). */
    private static boolean tinted(int rgb, java.awt.Color c) {
        int r = rgb >> 16 & 0xFF;
        int g = rgb >> 8 & 0xFF;
        int b = rgb & 0xFF;
        java.awt.Color bg = Palette.LIGHT.background();
        return r - g > 25 && bg.getRed() - bg.getGreen() < 10 && c.getRed() > c.getGreen();
    }
}
