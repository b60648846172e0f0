package org.netconsole.app.gui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Insets;
import javax.swing.JScrollPane;
import javax.swing.SwingUtilities;

/**
 * A {@link FlowLayout} that asks for the height of all its rows at its container's width, so a toolbar
 * whose groups do not fit on one line wraps them onto the next instead of cutting them off (a plain
 * FlowLayout in a BorderLayout's north asks for one row, and the rest is off screen). EDT only.
 */
final class WrapLayout extends FlowLayout {
    WrapLayout(int align, int hgap, int vgap) {
        super(align, hgap, vgap);
    }

    @Override
    public Dimension preferredLayoutSize(Container target) {
        return size(target, true);
    }

    @Override
    public Dimension minimumLayoutSize(Container target) {
        Dimension d = size(target, false);
        d.width -= getHgap() + 1;
        return d;
    }

    private Dimension size(Container target, boolean preferred) {
        synchronized (target.getTreeLock()) {
            // the width to wrap at: the container's, or its ancestor's before the first layout
            int width = target.getSize().width;
            Container c = target;
            while (width == 0 && c.getParent() != null) {
                c = c.getParent();
                width = c.getSize().width;
            }
            if (width == 0) {
                width = Integer.MAX_VALUE;
            }
            Insets in = target.getInsets();
            int max = width - in.left - in.right - getHgap() * 2;
            Dimension d = new Dimension(0, 0);
            int rowW = 0;
            int rowH = 0;
            for (Component m : target.getComponents()) {
                if (!m.isVisible()) {
                    continue;
                }
                Dimension md = preferred ? m.getPreferredSize() : m.getMinimumSize();
                if (rowW + md.width > max && rowW > 0) {
                    d.width = Math.max(d.width, rowW);
                    d.height += rowH + getVgap();
                    rowW = 0;
                    rowH = 0;
                }
                rowW += md.width + (rowW > 0 ? getHgap() : 0);
                rowH = Math.max(rowH, md.height);
            }
            d.width = Math.max(d.width, rowW) + in.left + in.right + getHgap() * 2;
            d.height += rowH + in.top + in.bottom + getVgap() * 2;
            // inside a scroll pane the width would never shrink: let it
            if (SwingUtilities.getAncestorOfClass(JScrollPane.class, target) != null && target.isValid()) {
                d.width -= getHgap() + 1;
            }
            return d;
        }
    }
}
