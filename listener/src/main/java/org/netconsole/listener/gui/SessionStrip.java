package org.netconsole.listener.gui;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.util.SortedMap;
import javax.swing.JComponent;
import javax.swing.UIManager;
import org.netconsole.link.heard.HeardLine;

/**
 * One NavMote session's lines as the listener heard them, lineSeq from left to right: acknowledged,
 * retransmitted before the ack, offered without an ack heard, and not heard at all. A column that
 * covers several lines shows the worst of them, so a single problem line stays visible. EDT only.
 */
final class SessionStrip extends JComponent {
    static final Color ACKED = org.netconsole.toolkit.Palette.LIGHT.received();
    static final Color RETRANSMITTED = new Color(0x9467BD);
    static final Color NOT_ACKED = new Color(0xFF7F0E);
    static final Color UNHEARD = new Color(0xD0D0D0);

    private String title = "Select a session";
    private byte[] state = new byte[0]; // per line: 0 unheard, 1 acked, 2 retransmitted, 3 not acked

    SessionStrip() {
        setPreferredSize(new Dimension(800, 110));
    }

    void set(String title, SortedMap<Long, HeardLine> lines) {
        this.title = title;
        int n = lines.isEmpty() ? 0 : (int) Math.min(Integer.MAX_VALUE - 8, lines.lastKey() + 1);
        byte[] s = new byte[n];
        for (HeardLine l : lines.values()) {
            int i = (int) l.seq();
            s[i] = l.acked() ? (l.transmissions() > 1 ? (byte) 2 : (byte) 1) : l.offered() ? (byte) 3 : (byte) 0;
        }
        state = s;
        repaint();
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        Color fg = UIManager.getColor("Label.foreground");
        Font f = getFont() == null ? new Font(Font.SANS_SERIF, Font.PLAIN, 12) : getFont();
        g.setFont(f.deriveFont(Font.BOLD));
        g.setColor(fg);
        g.drawString(title, 12, 20);
        int x0 = 12;
        int w = getWidth() - 24;
        int y = 30;
        int h = Math.max(34, getHeight() - 60);
        if (state.length > 0 && w > 0) {
            for (int px = 0; px < w; px++) {
                int from = (int) ((long) px * state.length / w);
                int to = (int) Math.max(from + 1, (long) (px + 1) * state.length / w);
                int worst = -1;
                for (int i = from; i < to && i < state.length; i++) {
                    worst = Math.max(worst, rank(state[i]));
                }
                g.setColor(colorOfRank(worst));
                g.fillRect(x0 + px, y, 1, h);
            }
            g.setFont(f.deriveFont(f.getSize2D() - 1f));
            FontMetrics fm = g.getFontMetrics();
            g.setColor(fg);
            g.drawString("lineSeq 0", x0, y + h + 14);
            String last = String.format("%,d", state.length - 1);
            g.drawString(last, x0 + w - fm.stringWidth(last), y + h + 14);
            int lx = x0 + 90;
            lx = legend(g, fm, lx, y + h + 14, ACKED, "acknowledged");
            lx = legend(g, fm, lx, y + h + 14, RETRANSMITTED, "acknowledged after a retransmission");
            lx = legend(g, fm, lx, y + h + 14, NOT_ACKED, "offered, no ack heard");
            legend(g, fm, lx, y + h + 14, UNHEARD, "not heard by the listener");
        }
        g.dispose();
    }

    // worst first: not acked, unheard, retransmitted, acked
    private static int rank(byte s) {
        return switch (s) {
            case 3 -> 3;
            case 0 -> 2;
            case 2 -> 1;
            default -> 0;
        };
    }

    private static Color colorOfRank(int r) {
        return switch (r) {
            case 3 -> NOT_ACKED;
            case 2 -> UNHEARD;
            case 1 -> RETRANSMITTED;
            default -> ACKED;
        };
    }

    private static int legend(Graphics2D g, FontMetrics fm, int x, int y, Color c, String text) {
        g.setColor(c);
        g.fillRect(x, y - 9, 10, 10);
        g.setColor(UIManager.getColor("Label.foreground"));
        g.drawString(text, x + 14, y);
        return x + 14 + fm.stringWidth(text) + 20;
    }
}
