package org.netconsole.maps.matching;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.LocalPoint;
import org.netconsole.maps.PixelPoint;
import org.netconsole.maps.PixelTransform;
import org.netconsole.maps.TrackPoint;

class WallParticleFilterTest {

    /** 0.1 m/px plan 60 m x 40 m, origin bottom-left; a U of 2 m corridors, walls 0.2 m thick. */
    static final PixelTransform T = PixelTransform.similarity(new PixelPoint(0, 400), 0.1, 0);

    static BufferedImage plan() {
        BufferedImage img = new BufferedImage(600, 400, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, 600, 400);
        g.setColor(new Color(40, 40, 40));
        g.setStroke(new BasicStroke(2f));
        // corridor centre lines: (5,5)->(55,5)->(55,35)->(5,35); walls 1 m either side
        double[][] outer = {{4, 4}, {56, 4}, {56, 36}, {4, 36}};
        double[][] inner = {{6, 6}, {54, 6}, {54, 34}, {6, 34}, {6, 6}};
        for (double[][] w : new double[][][] {outer, inner}) {
            for (int i = 0; i + 1 < w.length; i++) {
                PixelPoint a = T.toPixel(w[i][0], w[i][1]), b = T.toPixel(w[i + 1][0], w[i + 1][1]);
                g.draw(new Line2D.Double(a.x(), a.y(), b.x(), b.y()));
            }
        }
        // the outer ring's left side, and a wall across the left corridor: a U, not a ring
        PixelPoint a = T.toPixel(4, 4), b = T.toPixel(4, 36);
        g.draw(new Line2D.Double(a.x(), a.y(), b.x(), b.y()));
        a = T.toPixel(4, 20);
        b = T.toPixel(6, 20);
        g.draw(new Line2D.Double(a.x(), a.y(), b.x(), b.y()));
        g.dispose();
        return img;
    }

    static final List<LocalPoint> ROUTE =
            List.of(new LocalPoint(5, 5), new LocalPoint(55, 5), new LocalPoint(55, 35), new LocalPoint(5, 35));

    @Test
    void maskClassesWallsAndSeesThroughCorridors() {
        WalkableMask mask = WalkableMask.fromImage(plan(), T);
        assertThat(mask.walkable(5, 5)).isTrue();
        assertThat(mask.walkable(30, 4.0)).isFalse();
        assertThat(mask.clear(5, 5, 55, 5)).isTrue();
        assertThat(mask.clear(5, 5, 5, 35)).isFalse();
        assertThat(mask.wallShare()).isBetween(0.001, 0.1);
    }

    @Test
    void specksLikeLetteringAreRemovedButWallsStay() {
        BufferedImage img = plan();
        Graphics2D g = img.createGraphics();
        g.setColor(Color.BLACK);
        g.setFont(new java.awt.Font(java.awt.Font.SANS_SERIF, java.awt.Font.BOLD, 5)); // 0.5 m lettering
        String text = "ROOM 12";
        for (int i = 0; i < text.length(); i++) {
            // letters 0.6 m apart, as a plan's lettering is at this scale
            PixelPoint at = T.toPixel(20 + 0.6 * i, 4.8);
            g.drawString(text.substring(i, i + 1), (float) at.x(), (float) at.y());
        }
        g.dispose();
        WalkableMask raw = WalkableMask.fromImage(img, T);
        assertThat(raw.clear(18, 5, 30, 5)).isFalse();
        WalkableMask clean = raw.withoutSpecks(0.6);
        assertThat(clean.clear(18, 5, 30, 5)).isTrue();
        assertThat(clean.clear(10, 5, 10, 2)).isFalse();
        assertThat(clean.clear(5, 5, 5, 35)).isFalse();
    }

    @Test
    void filterKeepsABiasedWalkInsideTheCorridorsAndReducesItsError() {
        SyntheticWalk w = SyntheticWalk.along(ROUTE, 0.7, 0.55);
        List<TrackPoint> truth = w.truth();
        WalkableMask mask = WalkableMask.fromImage(plan(), T);
        for (int seed = 0; seed < 3; seed++) {
            // indoor compass: 6 deg bias and 3 deg per-step noise, K 5% long
            List<TrackPoint> rec = w.reconstruct(w.start, 1.05, 6, 0.04, 3, 0, 0, new Random(seed));
            WallParticleFilter.Result r =
                    WallParticleFilter.run(rec, w.start, mask, WallParticleFilter.Config.defaults(seed));
            assertThat(r.path()).hasSize(rec.size());
            LocalPoint prev = w.start;
            for (TrackPoint p : r.path()) {
                assertThat(mask.clear(prev.east(), prev.north(), p.east(), p.north()))
                        .isTrue();
                prev = p.position();
            }
            double plain = Trajectories.pathRms(rec, truth, w.start);
            double filtered = Trajectories.pathRms(r.path(), truth, w.start);
            assertThat(filtered)
                    .as("seed %d: plain %.2f m, filtered %.2f m", seed, plain, filtered)
                    .isLessThan(plain / 2);
            assertThat(r.blockedSteps()).isZero();
        }
    }
}
