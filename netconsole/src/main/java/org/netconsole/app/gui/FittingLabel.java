package org.netconsole.app.gui;

import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.util.List;
import javax.swing.JLabel;

/**
 * A label given the same text in several lengths, longest first, that shows the longest one its width holds (the
 * last, elided by Swing, when none does). Why: a summary header beside a toolbar is cut with an ellipsis on a 1366
 * px screen where a shorter wording of the same figures fits; the whole text stays in the tooltip.
 *
 * <p>EDT only, like every Swing component; the resize listener is called on the EDT.
 */
final class FittingLabel extends JLabel {
    private List<String> texts = List.of(" ");

    FittingLabel() {
        super(" ");
        addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                fit();
            }
        });
    }

    /** The texts to choose from, longest first; at least one. */
    void setTexts(List<String> alternatives) {
        if (alternatives.isEmpty()) {
            throw new IllegalArgumentException("no text");
        }
        texts = List.copyOf(alternatives);
        fit();
    }

    /** The longest text that fits the width: the full one before the first layout, when there is no width yet. */
    private void fit() {
        var insets = getInsets();
        int room = getWidth() - insets.left - insets.right;
        String chosen = texts.get(texts.size() - 1);
        if (room <= 0) {
            chosen = texts.get(0);
        } else {
            var metrics = getFontMetrics(getFont());
            for (String t : texts) {
                if (metrics.stringWidth(t) <= room) {
                    chosen = t;
                    break;
                }
            }
        }
        if (!chosen.equals(getText())) {
            setText(chosen);
        }
    }
}
