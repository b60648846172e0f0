package org.netconsole.app.gui;

import java.awt.Color;
import java.awt.Font;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import org.netconsole.link.record.RecorderHealth;

/**
 * A status-bar badge for the recorder: green REC while every byte is written, red REC FAILING while
 * writes fail (data is being lost), amber REC GAP once it resumed with a hole, which stays until the
 * next recording. The tooltip has the whole story. EDT only.
 */
public final class RecorderBadge extends JLabel {
    static final Color OK = new Color(0x2E7D32);
    static final Color FAILING = new Color(0xC62828);
    static final Color GAPS = new Color(0xB26A00);

    public RecorderBadge() {
        setName("status.recorder");
        setOpaque(true);
        setForeground(Color.WHITE);
        setFont(getFont().deriveFont(Font.BOLD));
        setBorder(BorderFactory.createEmptyBorder(1, 6, 1, 6));
        setHealth(null);
    }

    /** {@code h} null: nothing is being recorded (a replay, or no source). */
    public void setHealth(RecorderHealth h) {
        if (h == null) {
            setVisible(false);
            return;
        }
        setVisible(true);
        switch (h.state()) {
            case OK -> {
                setText("\u25CF REC");
                setBackground(OK);
            }
            case FAILING -> {
                setText("\u25CF REC FAILING");
                setBackground(FAILING);
            }
            case GAPS -> {
                setText("\u25CF REC GAP" + (h.gaps() == 1 ? "" : "S ×" + h.gaps()));
                setBackground(GAPS);
            }
        }
        setToolTipText(h.line() + " - " + h.folder());
    }
}
