package org.netconsole.app.gui;

import java.awt.Dimension;
import java.awt.Insets;
import javax.swing.JTextArea;
import javax.swing.SwingUtilities;
import javax.swing.UIManager;
import javax.swing.text.View;

/**
 * A label that wraps its text at the width it is given and asks for the height of all its lines (an
 * HTML label asks for the height of one unwrapped line, so a narrow column showed only the first).
 * Looks like a label in both themes. EDT only.
 */
final class WrapText extends JTextArea {
    /** The width asked for before the first layout. */
    private final int initialWidth;

    private int laidOutWidth = -1;

    WrapText(int initialWidth) {
        this.initialWidth = initialWidth;
        setLineWrap(true);
        setWrapStyleWord(true);
        setEditable(false);
        setFocusable(false);
        setOpaque(false);
        setBorder(null);
        styleAsLabel();
    }

    @Override
    public void updateUI() {
        super.updateUI();
        styleAsLabel();
    }

    private void styleAsLabel() {
        setFont(UIManager.getFont("Label.font"));
        setForeground(UIManager.getColor("Label.foreground"));
        setBorder(null);
        setOpaque(false);
    }

    @Override
    public Dimension getPreferredSize() {
        int w = getWidth() > 0 ? getWidth() : initialWidth;
        return new Dimension(Math.min(w, initialWidth), heightAt(w));
    }

    /** The height of the text wrapped at {@code width}, from the text's own view (no resize of the component). */
    private int heightAt(int width) {
        Insets in = getInsets();
        View root = getUI().getRootView(this);
        root.setSize(Math.max(1, width - in.left - in.right), Integer.MAX_VALUE);
        return (int) Math.ceil(root.getPreferredSpan(View.Y_AXIS)) + in.top + in.bottom;
    }

    @Override
    public Dimension getMinimumSize() {
        return new Dimension(40, getPreferredSize().height);
    }

    @Override
    public void setBounds(int x, int y, int width, int height) {
        super.setBounds(x, y, width, height);
        if (width > 0 && width != laidOutWidth) {
            laidOutWidth = width;
            // the height of the wrapped text changes with the width: lay the parent out again once
            SwingUtilities.invokeLater(() -> {
                if (getParent() != null && isShowing() && heightAt(getWidth()) != getHeight()) {
                    getParent().revalidate();
                }
            });
        }
    }
}
