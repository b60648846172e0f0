package org.netconsole.maps;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;

class PixelTransformTest {

    @Test
    void northUpImageHasXEastAndYSouth() {
        PixelTransform t = PixelTransform.similarity(new PixelPoint(100, 200), 0.5, 0);
        assertThat(t.toLocal(100, 200)).isEqualTo(new LocalPoint(0, 0));
        LocalPoint p = t.toLocal(110, 180);
        assertThat(p.east()).isCloseTo(5, within(1e-12));
        assertThat(p.north()).isCloseTo(10, within(1e-12));
        assertThat(t.isMirrored()).isFalse();
    }

    @Test
    void rotatedImageUpPointsAtTheBearing() {
        // image up at bearing 90: moving up the image goes east
        PixelTransform t = PixelTransform.similarity(new PixelPoint(0, 0), 1, 90);
        LocalPoint up = t.toLocal(0, -10);
        assertThat(up.east()).isCloseTo(10, within(1e-9));
        assertThat(up.north()).isCloseTo(0, within(1e-9));
        assertThat(t.rotationDeg()).isCloseTo(90, within(1e-9));
    }

    @Property(tries = 200)
    void similarityRoundTripsAndReportsItsParameters(
            @ForAll @DoubleRange(min = -2000, max = 2000) double ox,
            @ForAll @DoubleRange(min = -2000, max = 2000) double oy,
            @ForAll @DoubleRange(min = 0.01, max = 5) double mpp,
            @ForAll @DoubleRange(min = -179, max = 179) double rot) {
        PixelTransform t = PixelTransform.similarity(new PixelPoint(ox, oy), mpp, rot);
        assertThat(t.metresPerPixel()).isCloseTo(mpp, within(1e-9 * mpp));
        assertThat(t.rotationDeg()).isCloseTo(rot, within(1e-7));
        assertThat(t.originPixel().x()).isCloseTo(ox, within(1e-6));
        assertThat(t.originPixel().y()).isCloseTo(oy, within(1e-6));
        assertThat(t.anisotropy()).isLessThan(1e-9);
        PixelPoint back = t.toPixel(t.toLocal(123.4, -56.7));
        assertThat(back.x()).isCloseTo(123.4, within(1e-6));
        assertThat(back.y()).isCloseTo(-56.7, within(1e-6));
    }

    @Test
    void java2dTransformAgreesWithToLocal() {
        PixelTransform t = new PixelTransform(0.1, 0.02, -3, -0.01, -0.09, 7);
        java.awt.geom.Point2D p = t.toAffineTransform().transform(new java.awt.geom.Point2D.Double(40, 25), null);
        LocalPoint q = t.toLocal(40, 25);
        assertThat(p.getX()).isCloseTo(q.east(), within(1e-12));
        assertThat(p.getY()).isCloseTo(q.north(), within(1e-12));
    }

    @Test
    void rejectsDegenerateTransforms() {
        assertThatThrownBy(() -> new PixelTransform(1, 2, 0, 2, 4, 0)).hasMessageContaining("degenerate");
        assertThatThrownBy(() -> PixelTransform.similarity(new PixelPoint(0, 0), 0, 0))
                .hasMessageContaining("metres per pixel");
    }
}
