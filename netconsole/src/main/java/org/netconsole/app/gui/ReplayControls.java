package org.netconsole.app.gui;

import java.awt.Dimension;
import java.util.function.Supplier;
import javax.swing.ButtonGroup;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.JToggleButton;
import javax.swing.Timer;
import org.netconsole.app.session.Format;
import org.netconsole.link.replay.ReplaySource;

/**
 * The replay's toolbar controls: Pause (a toggle action), 1x / 10x / Full (toggle actions, one
 * selected), the seek bar and the position; enabled only while a replay runs. ReplaySource's
 * controls only set its fields under a short lock, so they are called on the EDT. EDT only.
 */
final class ReplayControls {
    private static final double[] SPEEDS = {1, 10, ReplaySource.FULL_SPEED};
    private static final String[] SPEED_LABELS = {"1x", "10x", "Full"};

    final UiAction pause;
    private final UiAction[] speed = new UiAction[SPEEDS.length];
    private final JSlider seek = new JSlider(0, 1000, 0);
    private final JLabel position = new JLabel("--");
    private final Supplier<ReplaySource> replay;
    private final Timer timer;
    private boolean seeking;

    /** @param replay the replay running now, or null */
    ReplayControls(Supplier<ReplaySource> replay) {
        this.replay = replay;
        pause = UiAction.toggle("Pause", p -> {
                    ReplaySource r = replay.get();
                    if (r != null) {
                        r.setPaused(p);
                    }
                })
                .tip("Pause / resume the replay");
        for (int i = 0; i < SPEEDS.length; i++) {
            double s = SPEEDS[i];
            int me = i;
            speed[i] = UiAction.toggle(SPEED_LABELS[i], on -> {
                        for (int j = 0; j < speed.length; j++) {
                            speed[j].setSelected(j == me); // one speed at a time, also when clicked twice
                        }
                        ReplaySource r = replay.get();
                        if (r != null) {
                            r.setSpeed(s);
                        }
                    })
                    .tip("Replay at "
                            + (s == ReplaySource.FULL_SPEED ? "full speed" : SPEED_LABELS[i] + " the recorded pace"));
        }
        speed[0].setSelected(true);
        seek.setName("seek");
        seek.setPreferredSize(new Dimension(200, seek.getPreferredSize().height));
        seek.setToolTipText("Seek in the replay");
        seek.addChangeListener(
                e -> { // EDT
                    ReplaySource r = replay.get();
                    if (r != null && !seeking && !seek.getValueIsAdjusting()) {
                        r.seek(r.startMicros() + (r.endMicros() - r.startMicros()) * seek.getValue() / 1000);
                    }
                });
        position.setName("position");
        // as wide as the longest text it shows, so the toolbar does not jump while it counts
        position.setPreferredSize(new Dimension(
                position.getFontMetrics(position.getFont()).stringWidth("00:00:00 / 00:00:00 end") + 8,
                position.getPreferredSize().height));
        timer = new Timer(200, e -> update());
        timer.start();
    }

    /** Pause, the speeds, the seek bar and the position into {@code group} (a toolbar row). */
    void addTo(JPanel group) {
        group.add(SourcePresenter.toolButton(UiAction.named(new JToggleButton(pause), "pause")));
        ButtonGroup g = new ButtonGroup();
        for (int i = 0; i < speed.length; i++) {
            JToggleButton b =
                    SourcePresenter.toolButton(UiAction.named(new JToggleButton(speed[i]), "speed" + SPEED_LABELS[i]));
            g.add(b);
            group.add(b);
        }
        group.add(seek);
        group.add(position);
    }

    double selectedSpeed() {
        for (int i = 0; i < SPEEDS.length; i++) {
            if (speed[i].isSelected()) {
                return SPEEDS[i];
            }
        }
        return 1;
    }

    /** A new replay started: not paused. */
    void started() {
        pause.setSelected(false);
        update();
    }

    void stop() {
        timer.stop();
    }

    void update() {
        ReplaySource r = replay.get();
        boolean on = r != null;
        pause.setEnabled(on);
        seek.setEnabled(on);
        for (UiAction a : speed) {
            a.setEnabled(on);
        }
        if (on) {
            long span = Math.max(1, r.endMicros() - r.startMicros());
            seeking = true;
            try {
                if (!seek.getValueIsAdjusting()) {
                    seek.setValue((int) (1000 * (r.positionMicros() - r.startMicros()) / span));
                }
            } finally {
                seeking = false;
            }
            position.setText(Format.clockDuration((r.positionMicros() - r.startMicros()) / 1e6) + " / "
                    + Format.clockDuration(span / 1e6) + (r.atEnd() ? " end" : ""));
            position.setToolTipText(
                    "replay position / length: " + Format.duration((r.positionMicros() - r.startMicros()) / 1e6)
                            + " of " + Format.duration(span / 1e6));
        } else {
            position.setText("--");
        }
    }
}
