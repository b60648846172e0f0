package org.netconsole.core.heading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class CalibrationRefinerTest {
    static final double R = 21; // horizontal field at 65 deg inclination, uT

    /**
     * The raw (Hx, Hy) of a walk along the given headings (degrees), with hard iron (cx, cy) and axis
     * scale (rx, ry)/R, plus noise: what a waist NavMote sees walking.
     */
    static double[][] walk(List<Double> headingsDeg, double cx, double cy, double rx, double ry, long seed) {
        Random rnd = new Random(seed);
        double[] x = new double[headingsDeg.size()];
        double[] y = new double[headingsDeg.size()];
        for (int i = 0; i < x.length; i++) {
            double a = Math.toRadians(headingsDeg.get(i));
            x[i] = cx + rx * Math.cos(a) + 0.3 * rnd.nextGaussian();
            y[i] = cy + ry * Math.sin(a) + 0.3 * rnd.nextGaussian();
        }
        return new double[][] {x, y};
    }

    /**
     * Headings of a stadium lap, sampled per step extremum: two straights (half the extrema, at two
     * headings 180 deg apart) and two bends turning through 180 deg each.
     */
    static List<Double> stadiumLaps(int laps, double straightDeg) {
        List<Double> h = new ArrayList<>();
        for (int l = 0; l < laps; l++) {
            for (int side = 0; side < 2; side++) {
                double base = straightDeg + 180 * side;
                for (int i = 0; i < 230; i++) {
                    h.add(base + 3 * Math.sin(i)); // pelvis yaw around the straight
                }
                for (int i = 0; i < 200; i++) {
                    h.add(base + 180.0 * i / 200);
                }
            }
        }
        return h;
    }

    @Test
    void removesWhatTheCalibrationWalkLeftOnAStadiumWalk() {
        // the percentile method left 20% of a 3 uT hard iron and a 2% scale mismatch: over 2 degrees
        double cx = 2.5;
        double cy = -1.8;
        double rx = R * 1.02;
        double ry = R;
        CompassCalibration base = new CompassCalibration(1, 1.0, -0.8 * cx, -0.8 * cy, "percentile");
        assertThat(CompassCalibratorTest.maxHeadingError(base, cx, cy, rx, ry)).isGreaterThan(1.5);
        double[][] w = walk(stadiumLaps(3, 20), cx, cy, rx, ry, 1);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.refined()).as(r.reason()).isTrue();
        assertThat(r.calibration().method()).isEqualTo("percentile+walk");
        assertThat(CompassCalibratorTest.maxHeadingError(r.calibration(), cx, cy, rx, ry))
                .isLessThan(0.3);
        assertThat(r.radiusUt()).isCloseTo(R, within(1.0));
    }

    @Test
    void aWalkThatDoesNotTurnThroughAllHeadingsKeepsTheBase() {
        CompassCalibration base = new CompassCalibration(1, 1, -1, 1, "percentile");
        // out and back with a U-turn: two headings and one half circle
        List<Double> h = new ArrayList<>();
        for (int i = 0; i < 300; i++) {
            h.add(i < 140 ? 10.0 : i < 160 ? 10.0 + 180 * (i - 140) / 20.0 : 190.0);
        }
        double[][] w = walk(h, 1.2, -0.9, R, R, 3);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.refined()).isFalse();
        assertThat(r.calibration()).isSameAs(base);
        assertThat(r.reason()).contains("does not go round the compass");
    }

    @Test
    void corruptedLinesDoNotMoveTheRefinement() {
        double cx = 2;
        double cy = 1;
        CompassCalibration base = new CompassCalibration(1, 1, -1.6, -0.8, "percentile");
        double[][] w = walk(stadiumLaps(2, 0), cx, cy, R, R, 4);
        Random rnd = new Random(5);
        for (int i = 0; i < w[0].length; i += 97) {
            w[0][i] = 200 * (rnd.nextDouble() - 0.5); // a line corrupted in EEPROM: wild field values
            w[1][i] = 200 * (rnd.nextDouble() - 0.5);
        }
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.refined()).as(r.reason()).isTrue();
        assertThat(CompassCalibratorTest.maxHeadingError(r.calibration(), cx, cy, R, R))
                .isLessThan(0.3);
    }

    @Test
    void thousandsOfExtremaInAllHeadingsOutweighAShortCircle() {
        // the circle (40 extrema) left its ring stretched 20% across: a refusal by shape alone, but three clean laps
        // (2580 extrema, their field on one ring) are the better evidence
        CompassCalibration base = new CompassCalibration(1.2, 1, -2.4, 0, "circle");
        double[][] w = walk(stadiumLaps(3, 0), 2, 0, R, R, 8);
        CalibrationRefiner.Result refused =
                CalibrationRefiner.refine(base, w[0], w[1], w[0].length, null, null, w[0].length / 5);
        assertThat(refused.refined()).as(refused.reason()).isFalse();
        assertThat(refused.reason())
                .contains("differs from the calibration walk")
                .contains("against " + w[0].length / 5);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length, null, null, 40);
        assertThat(r.refined()).as(r.reason()).isTrue();
        assertThat(r.reason()).contains("outweighs");
        assertThat(CompassCalibratorTest.maxHeadingError(r.calibration(), 2, 0, R, R))
                .isLessThan(0.3);
        // a field that does not lie on one ring (steel by the walk) is not clean evidence, however much of it
        Random rnd = new Random(9);
        for (int i = 0; i < w[0].length; i++) {
            w[0][i] += 2.5 * rnd.nextGaussian();
            w[1][i] += 2.5 * rnd.nextGaussian();
        }
        assertThat(CalibrationRefiner.refine(base, w[0], w[1], w[0].length, null, null, 40)
                        .refined())
                .isFalse();
    }

    @Test
    void aFewDirectionsLeaveALevelledCircleAlone() {
        // corridors east, north, west, south: a centre of their own, 1.5 uT from the base's
        List<Double> h = new ArrayList<>();
        for (double d : new double[] {90, 0, 270, 180}) {
            for (int i = 0; i < 120; i++) {
                h.add(d + 3 * Math.sin(i));
            }
        }
        CompassCalibration base = new CompassCalibration(1, 1, -2, -1, "circle");
        double[][] off = walk(h, 3.5, 0.98, R, R, 10);
        CalibrationRefiner.Result moved =
                CalibrationRefiner.refine(base, off[0], off[1], off[0].length, null, null, 80);
        assertThat(moved.refined()).as(moved.reason()).isTrue();
        assertThat(moved.shiftUt()).isCloseTo(1.5, within(0.2));
        CalibrationRefiner.Result kept =
                CalibrationRefiner.refine(base, off[0], off[1], off[0].length, null, null, 80, true);
        assertThat(kept.refined()).isFalse();
        assertThat(kept.calibration()).isSameAs(base);
        assertThat(kept.reason()).contains("levelled with the walk");
        // every heading, but one small lap's worth against the circle's: the circle stands; three laps replace it
        List<Double> small = new ArrayList<>();
        for (int i = 0; i < 120; i++) {
            small.add(360.0 * i / 120); // a lap of a small circle: 10 extrema per sector
        }
        double[][] lap = walk(small, 3.5, 0.98, R, R, 11);
        CalibrationRefiner.Result one = CalibrationRefiner.refine(base, lap[0], lap[1], 120, null, null, 80, true);
        assertThat(one.refined()).isFalse();
        assertThat(one.reason()).contains("every heading but with 120 extrema");
        double[][] laps = walk(stadiumLaps(3, 0), 3.5, 0.98, R, R, 11);
        assertThat(CalibrationRefiner.refine(base, laps[0], laps[1], laps[0].length, null, null, 80, true)
                        .refined())
                .isTrue();
    }

    @Test
    void aWalkFieldFarFromTheCalibrationWalksIsReportedNotApplied() {
        // the circle was walked near steel: the laps' ring sits 8 uT away from where the base put it
        CompassCalibration base = new CompassCalibration(1, 1, 0, 0, "percentile");
        double[][] w = walk(stadiumLaps(1, 0), 8, 0, R, R, 6);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.refined()).isFalse();
        assertThat(r.calibration()).isSameAs(base);
        assertThat(r.shiftUt()).isCloseTo(8, within(0.5));
        assertThat(r.reason()).contains("differs from the calibration walk");
    }

    @Test
    void withoutACalibrationWalkTheLapsCalibrateAlone() {
        double cx = 7;
        double cy = -4;
        double[][] w = walk(stadiumLaps(1, 30), cx, cy, R * 1.04, R, 7);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(CompassCalibration.NONE, w[0], w[1], w[0].length);
        assertThat(r.refined()).as(r.reason()).isTrue();
        assertThat(r.calibration().method()).isEqualTo("walk");
        assertThat(CompassCalibratorTest.maxHeadingError(r.calibration(), cx, cy, R * 1.04, R))
                .isLessThan(0.4);
    }

    static List<Double> legs(int perLeg, double... headingsDeg) {
        List<Double> h = new ArrayList<>();
        for (double d : headingsDeg) {
            for (int i = 0; i < perLeg; i++) {
                h.add(d + 3 * Math.sin(i)); // pelvis yaw
            }
        }
        return h;
    }

    @Test
    void corridorsInFourDirectionsPlaceTheCentre() {
        // a rectangle of corridors: four headings, nothing between them; the ring's centre is still fixed
        double cx = 2.0;
        double cy = -1.5;
        CompassCalibration base = new CompassCalibration(1, 1, -0.8 * cx, -0.8 * cy, "percentile");
        double[][] w = walk(legs(150, 15, 105, 195, 285), cx, cy, R, R, 8);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.refined()).as(r.reason()).isTrue();
        assertThat(r.reason()).contains("centre refined");
        assertThat(r.calibration().xsf()).isEqualTo(1.0);
        assertThat(r.calibration().ysf()).isEqualTo(1.0);
        assertThat(CompassCalibratorTest.maxHeadingError(base, cx, cy, R, R)).isGreaterThan(1.0);
        assertThat(CompassCalibratorTest.maxHeadingError(r.calibration(), cx, cy, R, R))
                .isLessThan(0.2);
    }

    @Test
    void unevenLegsDoNotPullTheCentreOfAnEllipticRing() {
        // four directions, 600 extrema out, 250 back, 60 each across, on a ring 6% wider than tall (soft iron
        // the base's circle did not take out): a plain circle fit shifts its centre towards the long leg
        // (it trades the long leg's residual for the short one's); opposite headings weighed alike do not
        double cx = 2.0;
        double cy = -1.5;
        CompassCalibration base = new CompassCalibration(1, 1, -0.8 * cx, -0.8 * cy, "percentile");
        List<Double> h = new ArrayList<>(legs(600, 0));
        h.addAll(legs(60, 90));
        h.addAll(legs(250, 180));
        h.addAll(legs(60, 270));
        double[][] w = walk(h, cx, cy, 1.06 * R, R, 10);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.reason()).contains("centre refined");
        CompassCalibration c = r.calibration();
        // where the raw centre lands after the refined calibration: the ring's centre (measured 0.015 uT;
        // 0.061 uT with every extremum weighed alike)
        assertThat(Math.hypot(c.x(cx, cy), c.y(cx, cy))).isLessThan(0.03);
    }

    @Test
    void threeDirectionsWithNoLegOppositePlaceTheCentre() {
        // legs 120 deg apart: no heading sector has a walked one opposite, so nothing is balanced away
        double cx = 2.0;
        double cy = -1.5;
        CompassCalibration base = new CompassCalibration(1, 1, -0.8 * cx, -0.8 * cy, "percentile");
        double[][] w = walk(legs(150, 15, 135, 255), cx, cy, R, R, 11);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.refined()).as(r.reason()).isTrue();
        assertThat(r.points()).isGreaterThan(400);
        assertThat(CompassCalibratorTest.maxHeadingError(base, cx, cy, R, R)).isGreaterThan(1.0);
        assertThat(CompassCalibratorTest.maxHeadingError(r.calibration(), cx, cy, R, R))
                .isLessThan(0.2);
    }

    @Test
    void anLShapedWalkKeepsTheBase() {
        CompassCalibration base = new CompassCalibration(1, 1, -1, 1, "percentile");
        double[][] w = walk(legs(200, 15, 105), 1.2, -0.9, R, R, 9);
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, w[0], w[1], w[0].length);
        assertThat(r.refined()).isFalse();
        assertThat(r.calibration()).isSameAs(base);
    }

    @Test
    void softIronAlongADiagonalIsUndoneWithTheCrossTerm() {
        // symmetric soft iron stretching the field 6% along 30 deg: an ellipse the sensor's axes do not align
        // with; Xsf/Ysf alone leave a two-cycles-per-turn error of about 1.7 deg
        double phi = Math.toRadians(30);
        double e = 0.06;
        double c2 = Math.cos(phi) * Math.cos(phi);
        double s2 = Math.sin(phi) * Math.sin(phi);
        double cs = Math.cos(phi) * Math.sin(phi);
        double[][] soft = {{1 + e * c2, e * cs}, {e * cs, 1 + e * s2}};
        List<Double> h = stadiumLaps(3, 10);
        Random rnd = new Random(11);
        double[] x = new double[h.size()];
        double[] y = new double[h.size()];
        for (int i = 0; i < x.length; i++) {
            double a = Math.toRadians(h.get(i));
            double u = R * Math.cos(a);
            double v = R * Math.sin(a);
            x[i] = 1.5 + soft[0][0] * u + soft[0][1] * v + 0.3 * rnd.nextGaussian();
            y[i] = -0.7 + soft[1][0] * u + soft[1][1] * v + 0.3 * rnd.nextGaussian();
        }
        CompassCalibration base = new CompassCalibration(1, 1.02, -1.2, 0.6, "percentile");
        CalibrationRefiner.Result r = CalibrationRefiner.refine(base, x, y, x.length);
        assertThat(r.refined()).as(r.reason()).isTrue();
        CompassCalibration c = r.calibration();
        assertThat(c.xy()).isNotZero();
        assertThat(worstWithSoftIron(c, soft, 1.5, -0.7)).isLessThan(0.25);
        // the same fit without the cross term (axis-aligned) cannot get there
        CompassCalibration aligned = new CompassCalibration(c.xsf(), c.ysf(), c.xoff(), c.yoff(), "test");
        double worstAligned = worstWithSoftIron(aligned, soft, 1.5, -0.7);
        assertThat(worstAligned).isGreaterThan(1.0);
    }

    /** Largest heading error round the compass of {@code c} on a field through soft iron and hard iron (hx, hy). */
    static double worstWithSoftIron(CompassCalibration c, double[][] soft, double hx0, double hy0) {
        double worst = 0;
        for (int d = 0; d < 360; d += 5) {
            double a = Math.toRadians(d);
            double u = R * Math.cos(a);
            double v = R * Math.sin(a);
            double hx = hx0 + soft[0][0] * u + soft[0][1] * v;
            double hy = hy0 + soft[1][0] * u + soft[1][1] * v;
            worst = Math.max(
                    worst, Math.abs(Math.toDegrees(Angles.shortestArc(a, Math.atan2(c.y(hx, hy), c.x(hx, hy))))));
        }
        return worst;
    }

    @Test
    void theCentreOfAWalkAlongFourDirectionsComesFromTheSingleExtrema() {
        // corridors east, north, west, south: centre only; stride means (here: anything) are for the ellipse
        List<Double> h = new ArrayList<>();
        for (int d = 0; d < 4; d++) {
            for (int i = 0; i < 150; i++) {
                h.add(90.0 * d + 3 * Math.sin(i));
            }
        }
        double[][] w = walk(h, 2.0, -1.5, R, R, 3);
        double[] sx = new double[w[0].length];
        double[] sy = new double[w[0].length];
        java.util.Arrays.fill(sx, 5 * R);
        java.util.Arrays.fill(sy, Double.NaN);
        CalibrationRefiner.Result plain = CalibrationRefiner.refine(CompassCalibration.NONE, w[0], w[1], w[0].length);
        CalibrationRefiner.Result withStride =
                CalibrationRefiner.refine(CompassCalibration.NONE, w[0], w[1], w[0].length, sx, sy);
        assertThat(plain.refined()).isTrue();
        assertThat(plain.reason()).startsWith("centre refined");
        assertThat(withStride).isEqualTo(plain);
    }

    @Test
    void theEllipseOfAWalkInAllHeadingsComesFromTheStrideMeans() {
        double[][] w = walk(stadiumLaps(2, 20), 2.5, -1.8, R * 1.02, R, 4);
        int n = w[0].length;
        // stride means: the same ring without the noise; the first and last two have none
        List<Double> h = stadiumLaps(2, 20);
        double[] sx = new double[n];
        double[] sy = new double[n];
        for (int i = 0; i < n; i++) {
            double a = Math.toRadians(h.get(i));
            sx[i] = i < 2 || i >= n - 2 ? Double.NaN : 2.5 + R * 1.02 * Math.cos(a);
            sy[i] = i < 2 || i >= n - 2 ? Double.NaN : -1.8 + R * Math.sin(a);
        }
        CalibrationRefiner.Result r = CalibrationRefiner.refine(CompassCalibration.NONE, w[0], w[1], n, sx, sy);
        assertThat(r.reason()).startsWith("refined over " + (n - 4) + " walking extrema in all headings");
        assertThat(CompassCalibratorTest.maxHeadingError(r.calibration(), 2.5, -1.8, R * 1.02, R))
                .isLessThan(0.01);
    }
}
