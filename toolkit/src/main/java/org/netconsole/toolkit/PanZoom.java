package org.netconsole.toolkit;

import java.awt.Point;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Rectangle2D;
import java.util.function.Supplier;
import javax.swing.JComponent;

/**
 * Pan and zoom for a map canvas: drag to pan, wheel to zoom about the pointer, double-click to fit.
 * Holds the canvas's {@link Viewport}: fitted to the world on the first paint and after a resize,
 * kept while the operator has moved the view. EDT only.
 */
public final class PanZoom {
    /** One wheel notch zooms by this factor. */
    public static final double WHEEL_STEP = 1.15;

    public static final String TOOLTIP = "Drag to pan, wheel to zoom, double-click to fit";

    private final JComponent canvas;
    private Viewport vp = Viewport.IDENTITY;
    private boolean fitPending = true;
    /** The operator panned or zoomed since the last fit: a resize keeps the view. */
    private boolean moved;

    private int fittedWidth;
    private int fittedHeight;
    private Point dragFrom;

    private PanZoom(JComponent canvas) {
        this.canvas = canvas;
    }

    /** Listens to {@code canvas}'s mouse; the canvas calls {@link #fit} when it paints. */
    public static PanZoom install(JComponent canvas) {
        PanZoom p = new PanZoom(canvas);
        MouseAdapter m = new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                p.dragFrom = e.getPoint();
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                p.dragFrom = null;
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                if (p.dragFrom != null) {
                    p.panBy(e.getX() - p.dragFrom.x, e.getY() - p.dragFrom.y);
                    p.dragFrom = e.getPoint();
                }
            }

            @Override
            public void mouseWheelMoved(MouseWheelEvent e) {
                p.zoomAt(e.getX(), e.getY(), Math.pow(WHEEL_STEP, -e.getPreciseWheelRotation()));
            }

            @Override
            public void mouseClicked(MouseEvent e) {
                if (e.getClickCount() == 2) {
                    p.refit();
                }
            }
        };
        canvas.addMouseListener(m);
        canvas.addMouseMotionListener(m);
        canvas.addMouseWheelListener(m);
        return p;
    }

    /** The current viewport, as the last {@link #fit} or the operator left it. */
    public Viewport viewport() {
        return vp;
    }

    /**
     * The viewport to paint with: {@code world} fitted into the canvas with {@code marginPx} when a fit is due
     * (first paint, double-click, {@link #refit}, or a resize the operator has not overridden by moving).
     */
    public Viewport fit(Supplier<Rectangle2D> world, double marginPx) {
        int w = canvas.getWidth();
        int h = canvas.getHeight();
        if (!moved && w > 0 && (w != fittedWidth || h != fittedHeight)) {
            fitPending = true;
        }
        if (fitPending && w > 0) {
            vp = Viewport.fit(world.get(), w, h, marginPx);
            fitPending = false;
            moved = false;
            fittedWidth = w;
            fittedHeight = h;
        }
        return vp;
    }

    /** Fits again on the next paint (new content, double-click). */
    public void refit() {
        fitPending = true;
        canvas.repaint();
    }

    public void panBy(double dx, double dy) {
        vp = vp.pan(dx, dy);
        moved = true;
        canvas.repaint();
    }

    public void zoomAt(double x, double y, double factor) {
        vp = vp.zoomAt(x, y, factor);
        moved = true;
        canvas.repaint();
    }
}
