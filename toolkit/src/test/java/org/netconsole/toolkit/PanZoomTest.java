package org.netconsole.toolkit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Rectangle2D;
import javax.swing.JComponent;
import javax.swing.JPanel;
import org.junit.jupiter.api.Test;

class PanZoomTest {
    private final Rectangle2D world = new Rectangle2D.Double(0, 0, 100, 50);

    @Test
    void fitsThenKeepsTheOperatorsViewAcrossAResize() {
        JComponent c = canvas();
        PanZoom p = PanZoom.install(c);
        Viewport v = p.fit(() -> world, 20);
        assertThat(v.scale()).isCloseTo(3.6, within(1e-9)); // (400 - 40) / 100
        assertThat(v.toScreenX(50)).isCloseTo(200, within(1e-9));

        drag(c, 100, 100, 130, 90);
        assertThat(p.fit(() -> world, 20).toScreenX(50)).isCloseTo(230, within(1e-9));
        c.setSize(800, 600); // moved by hand: a resize keeps the view
        assertThat(p.fit(() -> world, 20).scale()).isCloseTo(3.6, within(1e-9));

        c.dispatchEvent(new MouseEvent(c, MouseEvent.MOUSE_CLICKED, 0, 0, 10, 10, 2, false, MouseEvent.BUTTON1));
        assertThat(p.fit(() -> world, 20).scale()).isCloseTo(7.6, within(1e-9)); // (800 - 40) / 100
    }

    @Test
    void aResizeFitsAgainWhenTheViewWasNotMoved() {
        JComponent c = canvas();
        PanZoom p = PanZoom.install(c);
        p.fit(() -> world, 20);
        c.setSize(800, 600);
        assertThat(p.fit(() -> world, 20).scale()).isCloseTo(7.6, within(1e-9));
    }

    @Test
    void theWheelZoomsAboutThePointer() {
        JComponent c = canvas();
        PanZoom p = PanZoom.install(c);
        Viewport before = p.fit(() -> world, 20);
        var under = before.toWorld(120, 80);
        c.dispatchEvent(new MouseWheelEvent(
                c, MouseEvent.MOUSE_WHEEL, 0, 0, 120, 80, 0, false, MouseWheelEvent.WHEEL_UNIT_SCROLL, 1, -1));
        Viewport after = p.viewport();
        assertThat(after.scale()).isCloseTo(before.scale() * PanZoom.WHEEL_STEP, within(1e-9));
        assertThat(after.toScreenX(under.getX())).isCloseTo(120, within(1e-9));
        assertThat(after.toScreenY(under.getY())).isCloseTo(80, within(1e-9));
    }

    private static JComponent canvas() {
        JComponent c = new JPanel();
        c.setSize(400, 300);
        return c;
    }

    private static void drag(JComponent c, int x0, int y0, int x1, int y1) {
        c.dispatchEvent(new MouseEvent(c, MouseEvent.MOUSE_PRESSED, 0, 0, x0, y0, 1, false, MouseEvent.BUTTON1));
        c.dispatchEvent(new MouseEvent(
                c, MouseEvent.MOUSE_DRAGGED, 0, MouseEvent.BUTTON1_DOWN_MASK, x1, y1, 1, false, MouseEvent.BUTTON1));
        c.dispatchEvent(new MouseEvent(c, MouseEvent.MOUSE_RELEASED, 0, 0, x1, y1, 1, false, MouseEvent.BUTTON1));
    }
}
