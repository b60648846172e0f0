package org.netconsole.maps;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.netconsole.maps.geo.GeodeticPoint;
import org.netconsole.maps.geo.LocalTangentPlane;

class GeoreferencerTest {

    private static PixelControlPoint cp(PixelTransform truth, double x, double y) {
        LocalPoint l = truth.toLocal(x, y);
        return PixelControlPoint.metres("p", x, y, l.east(), l.north());
    }

    @Test
    void twoPointsGiveTheExactSimilarity() {
        PixelTransform truth = PixelTransform.similarity(new PixelPoint(320, 240), 0.08, -23);
        Georeferencer.Fit fit = Georeferencer.fit(List.of(cp(truth, 10, 20), cp(truth, 600, 400)), null);
        assertThat(fit.model()).isEqualTo(Georeferencer.Model.SIMILARITY);
        assertThat(fit.transform().metresPerPixel()).isCloseTo(0.08, within(1e-12));
        assertThat(fit.transform().rotationDeg()).isCloseTo(-23, within(1e-9));
        assertThat(fit.transform().originPixel().x()).isCloseTo(320, within(1e-6));
        assertThat(fit.rmsM()).isLessThan(1e-9);
        assertThat(fit.redundancy()).isZero();
    }

    @Test
    void affineRecoversNonUniformScaleAndReportsResiduals() {
        // a scan stretched 3% along x
        PixelTransform truth = new PixelTransform(0.103, 0.0, -5, 0.0, -0.1, 40);
        List<PixelControlPoint> pts =
                new ArrayList<>(List.of(cp(truth, 0, 0), cp(truth, 800, 0), cp(truth, 0, 600), cp(truth, 800, 600)));
        Georeferencer.Fit exact = Georeferencer.fit(pts, null);
        assertThat(exact.model()).isEqualTo(Georeferencer.Model.AFFINE);
        assertThat(exact.transform().metresPerPixelX()).isCloseTo(0.103, within(1e-12));
        assertThat(exact.transform().metresPerPixelY()).isCloseTo(0.1, within(1e-12));
        assertThat(exact.rmsM()).isLessThan(1e-9);

        // one point clicked 5 px off: it shows up in the residuals
        LocalPoint l = truth.toLocal(400, 300);
        pts.add(PixelControlPoint.metres("bad", 405, 300, l.east(), l.north()));
        Georeferencer.Fit fit = Georeferencer.fit(pts, null);
        assertThat(fit.redundancy()).isEqualTo(2);
        assertThat(fit.residuals().get(4).errorM()).isGreaterThan(0.2);
        assertThat(fit.maxErrorM()).isEqualTo(fit.residuals().get(4).errorM());
        assertThat(fit.rmsM()).isGreaterThan(0.1);
    }

    @Test
    void leastSquaresSimilarityAveragesNoise() {
        PixelTransform truth = PixelTransform.similarity(new PixelPoint(500, 500), 0.2, 12);
        Random rnd = new Random(7);
        List<PixelControlPoint> pts = new ArrayList<>();
        for (int i = 0; i < 30; i++) {
            double x = rnd.nextDouble() * 1000, y = rnd.nextDouble() * 1000;
            LocalPoint l = truth.toLocal(x, y);
            pts.add(PixelControlPoint.metres(
                    "n" + i, x + rnd.nextGaussian(), y + rnd.nextGaussian(), l.east(), l.north()));
        }
        Georeferencer.Fit fit = Georeferencer.fit(pts, null, Georeferencer.Model.SIMILARITY);
        assertThat(fit.transform().rotationDeg()).isCloseTo(12, within(0.2));
        assertThat(fit.transform().metresPerPixel()).isCloseTo(0.2, within(0.002));
        // 1 px of noise in each axis is 0.2*sqrt(2) m
        assertThat(fit.rmsM()).isBetween(0.15, 0.45);
    }

    @Test
    void latLonPointsUseTheAnchorOrTheFirstPoint() {
        LocalTangentPlane anchor = LocalTangentPlane.at(45.0, 7.0);
        PixelTransform truth = PixelTransform.similarity(new PixelPoint(50, 60), 0.5, 0);
        List<PixelControlPoint> pts = new ArrayList<>();
        for (double[] xy : new double[][] {{50, 60}, {450, 60}, {50, 460}}) {
            GeodeticPoint g = anchor.toGeodetic(truth.toLocal(xy[0], xy[1]));
            pts.add(PixelControlPoint.latLon("g", xy[0], xy[1], g.latDeg(), g.lonDeg()));
        }
        Georeferencer.Fit withAnchor = Georeferencer.fit(pts, anchor);
        assertThat(withAnchor.transform().originPixel().x()).isCloseTo(50, within(1e-3));
        assertThat(withAnchor.transform().metresPerPixel()).isCloseTo(0.5, within(1e-6));

        Georeferencer.Fit noAnchor = Georeferencer.fit(pts, null);
        assertThat(noAnchor.anchor().anchor().latDeg())
                .isEqualTo(pts.get(0).geodetic().latDeg());
        assertThat(noAnchor.transform().toLocal(50, 60).east()).isCloseTo(0, within(1e-6));
    }

    @Test
    void badInputIsExplained() {
        PixelTransform truth = PixelTransform.similarity(new PixelPoint(0, 0), 1, 0);
        assertThatThrownBy(() -> Georeferencer.fit(List.of(cp(truth, 1, 1)), null))
                .hasMessageContaining("at least 2");
        assertThatThrownBy(() -> Georeferencer.fit(List.of(cp(truth, 1, 1), cp(truth, 1, 1)), null))
                .hasMessageContaining("same pixel");
        assertThatThrownBy(() -> Georeferencer.fit(List.of(cp(truth, 0, 0), cp(truth, 1, 1), cp(truth, 2, 2)), null))
                .hasMessageContaining("one line");
        assertThatThrownBy(() ->
                        Georeferencer.fit(List.of(cp(truth, 0, 0), PixelControlPoint.latLon("g", 5, 5, 1, 1)), null))
                .hasMessageContaining("anchor");
    }
}
