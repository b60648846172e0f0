package org.netconsole.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class LabelPlacerTest {
    private static final double R = 7;

    @Test
    void aDenseChainGetsEveryLabelByAlternatingSides() {
        // the demo's backbone: nodes in a row closer together than one label is wide
        LabelPlacer p = new LabelPlacer();
        double spacing = 32;
        double w = 40;
        double h = 30;
        int n = 10;
        for (int i = 0; i < n; i++) {
            p.block(marker(i * spacing, 0));
        }
        List<Rectangle2D> boxes = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double[] links =
                    i == 0 ? new double[] {0} : i == n - 1 ? new double[] {Math.PI} : new double[] {0, Math.PI};
            boxes.add(p.place(i * spacing, 0, R, w, h, links));
        }
        assertThat(boxes).doesNotContainNull();
        for (int i = 0; i < n; i++) {
            assertThat(boxes.get(i).intersects(marker(i * spacing, 0))).isFalse();
            for (int j = i + 1; j < n; j++) {
                assertThat(boxes.get(i).intersects(boxes.get(j)))
                        .as("labels %d and %d", i, j)
                        .isFalse();
            }
        }
        // the end node has its only link to the left: its label goes to the right
        assertThat(boxes.get(n - 1).getMinX()).isGreaterThan((n - 1) * spacing + R);
        // inner nodes alternate above and below their links
        assertThat(boxes.get(1).getMaxY()).isLessThan(0);
        assertThat(boxes.get(2).getMinY()).isGreaterThan(0);
    }

    @Test
    void besideTheMarkerTheFirstLineIsLevelWithIt() {
        LabelPlacer p = new LabelPlacer();
        Rectangle2D box = p.place(0, 0, R, 40, 30, 15, new double[] {Math.PI});
        assertThat(box.getMinX()).isGreaterThan(R);
        assertThat(box.getCenterX()).isGreaterThan(0);
        assertThat(box.getMinY()).isEqualTo(-7.5);
    }

    @Test
    void aLabelWithNoRoomIsLeftOut() {
        LabelPlacer p = new LabelPlacer();
        p.block(new Rectangle2D.Double(-100, -100, 200, 200));
        assertThat(p.place(0, 0, R, 20, 12)).isNull();
    }

    @Test
    void clearanceIsTheAngleToTheNearestLink() {
        assertThat(LabelPlacer.clearance(Math.PI / 2, new double[] {0, Math.PI}))
                .isCloseTo(Math.PI / 2, within());
        assertThat(LabelPlacer.clearance(0, new double[] {Math.PI})).isCloseTo(Math.PI, within());
        assertThat(LabelPlacer.clearance(-3, new double[] {3})).isCloseTo(2 * Math.PI - 6, within());
    }

    private static org.assertj.core.data.Offset<Double> within() {
        return org.assertj.core.data.Offset.offset(1e-9);
    }

    private static Rectangle2D marker(double x, double y) {
        return new Rectangle2D.Double(x - R - 1, y - R - 1, 2 * R + 2, 2 * R + 2);
    }
}
