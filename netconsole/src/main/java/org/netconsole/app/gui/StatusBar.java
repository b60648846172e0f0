package org.netconsole.app.gui;

import java.awt.Color;
import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.Insets;
import java.awt.LayoutManager;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSeparator;
import javax.swing.SwingConstants;
import javax.swing.UIManager;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.session.Format;

/**
 * The recording is always visible (folder, bytes, packets/s, CRC errors, lines received / expected and
 * the share lost), and so is the latest message: it takes the room the counters leave, at least
 * {@value #MIN_MESSAGE_PX} px (the recording folder is shortened first, then the CRC and byte counters
 * give way), and is cut with "..." when longer, the whole line in its tooltip. Connects, disconnects,
 * warnings and errors also go to the {@link EventLog} with their times; a click on the message opens it.
 * Errors are red, warnings amber. EDT only.
 */
public final class StatusBar extends JPanel {
    /** The message keeps at least this much of the bar (or all that is left on a very narrow window). */
    static final int MIN_MESSAGE_PX = 360;
    /** The recording folder is shortened to this before the message gives anything up. */
    static final int MIN_RECORDING_PX = 110;

    private static final DateTimeFormatter TIME =
            DateTimeFormatter.ofPattern("HH:mm:ss").withZone(ZoneId.systemDefault());

    private final EventLog log;
    private final JLabel recording = label("recording");
    private final JLabel bytes = label("bytes");
    private final JLabel rate = label("rate");
    private final JLabel crc = label("crc");
    private final JLabel lines = label("lines");
    private final JLabel message = label("message");
    private final RecorderBadge recorder = new RecorderBadge();
    private Runnable openLog = () -> {};
    private EventLog.Level level = EventLog.Level.INFO;

    public StatusBar(EventLog log) {
        this.log = log;
        setLayout(new Layout());
        setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(3, 8, 3, 8)));
        // in layout order; the separators sit between them
        for (JComponent c : new JComponent[] {recording, bytes, rate, crc, lines, message}) {
            if (getComponentCount() > 0) {
                add(sep());
            }
            add(c);
        }
        add(recorder, 0); // hidden while nothing is recorded, so no separator of its own
        message.setToolTipText("Click for the event log (every connect, disconnect, warning and error)");
        message.addMouseListener(new MouseAdapter() {
            /** Called on the EDT. */
            @Override
            public void mouseClicked(MouseEvent e) {
                openLog.run();
            }
        });
        update(ModelSnapshot.EMPTY, new AppController.SourceInfo("no source", false, null, null, null));
    }

    private static JLabel label(String name) {
        JLabel l = new JLabel(" ");
        l.setName("status." + name);
        return l;
    }

    private static JSeparator sep() {
        JSeparator s = new JSeparator(SwingConstants.VERTICAL);
        s.setPreferredSize(new Dimension(2, 16));
        return s;
    }

    /** What a click on the message does (opens the event log window). */
    void setOpenLog(Runnable r) {
        openLog = r;
    }

    public EventLog log() {
        return log;
    }

    public void update(ModelSnapshot s, AppController.SourceInfo src) {
        String rec;
        if (src.recordingError() != null) {
            rec = "rec FAILED: " + src.recordingError();
            recording.setForeground(errorColor());
        } else if (src.recordingFolder() != null) {
            rec = "rec: " + src.recordingFolder();
            recording.setForeground(null);
        } else {
            rec = src.replay() != null
                    ? "replay (the file is the record)"
                    : src.live() ? "rec: waiting for the first byte" : "not recording";
            recording.setForeground(null);
        }
        recording.setText(rec);
        recording.setToolTipText(rec);
        bytes.setText(Format.bytes(s.counters().bytes()));
        rate.setText(
                String.format("%.1f pkt/s · %s/s", s.packetsPerSecond(), Format.bytes(Math.round(s.bytesPerSecond()))));
        crc.setText("CRC err " + s.counters().crcErrors()
                + (s.foreignDialect() > 0 ? " · other dialect " + s.foreignDialect() : ""));
        long received = s.linesReceived();
        long exp = s.linesExpected();
        lines.setText(
                exp == 0
                        ? "lines 0"
                        : String.format(
                                "lines %d/%d (%s lost)", received, exp, Format.percent(1 - (double) received / exp)));
    }

    /** The recorder's health badge; null: nothing is being recorded. */
    public void showRecorder(org.netconsole.link.record.RecorderHealth h) {
        recorder.setHealth(h);
    }

    /** A passing message (a cursor time, a map chosen): shown, not logged. */
    public void setMessage(String m) {
        show(EventLog.Level.INFO, m, null);
    }

    /** Something the event log keeps (a connect, a replay started): shown and logged. */
    public void info(String m) {
        show(EventLog.Level.INFO, m, log.add(EventLog.Level.INFO, m));
    }

    public void warn(String m) {
        show(EventLog.Level.WARNING, m, log.add(EventLog.Level.WARNING, m));
    }

    public void error(String m) {
        show(EventLog.Level.ERROR, m, log.add(EventLog.Level.ERROR, m));
    }

    private void show(EventLog.Level l, String m, EventLog.Event e) {
        level = l;
        message.setText(m);
        message.setForeground(
                switch (l) {
                    case ERROR -> errorColor();
                    case WARNING -> warningColor();
                    case INFO -> null;
                });
        message.setToolTipText("<html>" + (e == null ? "" : TIME.format(e.time()) + "  ") + escape(m)
                + "<br><i>click for the event log</i></html>");
    }

    /** The message shown now. */
    public String message() {
        return message.getText();
    }

    EventLog.Level level() {
        return level;
    }

    JLabel messageLabel() {
        return message;
    }

    static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    static Color errorColor() {
        Color c = UIManager.getColor("Component.error.focusedBorderColor");
        return c != null ? c : new Color(0xC62828);
    }

    static Color warningColor() {
        return com.formdev.flatlaf.FlatLaf.isLafDark() ? new Color(0xF0B429) : new Color(0x9A6700);
    }

    /**
     * One row: each field at its preferred width, the message the rest. When that leaves the message
     * less than {@link #MIN_MESSAGE_PX}, the recording folder is shortened (to {@link #MIN_RECORDING_PX}),
     * then the CRC and byte counters are left out; the message never goes.
     */
    private final class Layout implements LayoutManager {
        private static final int GAP = 8;

        @Override
        public void addLayoutComponent(String name, Component comp) {}

        @Override
        public void removeLayoutComponent(Component comp) {}

        @Override
        public Dimension preferredLayoutSize(Container parent) {
            Insets in = parent.getInsets();
            int w = 0;
            int h = 0;
            for (Component c : parent.getComponents()) {
                if (c.isVisible()) {
                    w += c.getPreferredSize().width + GAP;
                    h = Math.max(h, c.getPreferredSize().height);
                }
            }
            return new Dimension(w + in.left + in.right, h + in.top + in.bottom);
        }

        @Override
        public Dimension minimumLayoutSize(Container parent) {
            Dimension p = preferredLayoutSize(parent);
            return new Dimension(MIN_MESSAGE_PX, p.height);
        }

        @Override
        public void layoutContainer(Container parent) {
            Insets in = parent.getInsets();
            int width = parent.getWidth() - in.left - in.right;
            int height = parent.getHeight() - in.top - in.bottom;
            Component[] cs = parent.getComponents();
            int[] w = new int[cs.length];
            int fixed = 0;
            for (int i = 0; i < cs.length; i++) {
                if (cs[i] != message && cs[i].isVisible()) {
                    w[i] = cs[i].getPreferredSize().width;
                    fixed += w[i] + GAP;
                }
            }
            int want = Math.min(MIN_MESSAGE_PX, width);
            int rec = index(cs, recording);
            if (width - fixed < want && rec >= 0 && w[rec] > MIN_RECORDING_PX) {
                int cut = Math.min(w[rec] - MIN_RECORDING_PX, want - (width - fixed));
                w[rec] -= cut;
                fixed -= cut;
            }
            for (JComponent drop : new JComponent[] {crc, bytes, rate}) {
                if (width - fixed >= want) {
                    break;
                }
                int d = index(cs, drop);
                if (d >= 0 && w[d] > 0) {
                    fixed -= w[d] + GAP + w[d + 1] + GAP; // with the separator after it
                    w[d] = 0;
                    w[d + 1] = 0;
                }
            }
            int x = in.left;
            for (int i = 0; i < cs.length; i++) {
                int cw = cs[i] == message ? Math.max(0, width - (x - in.left)) : w[i];
                if (cs[i] != message && w[i] == 0) {
                    cs[i].setBounds(0, 0, 0, 0);
                    continue;
                }
                int ch = Math.min(height, cs[i].getPreferredSize().height);
                cs[i].setBounds(x, in.top + (height - ch) / 2, cw, ch);
                x += cw + GAP;
            }
        }

        private int index(Component[] cs, Component c) {
            for (int i = 0; i < cs.length; i++) {
                if (cs[i] == c) {
                    return i;
                }
            }
            return -1;
        }
    }
}
