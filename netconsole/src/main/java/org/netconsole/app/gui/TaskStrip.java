package org.netconsole.app.gui;

import java.awt.FlowLayout;
import java.util.ArrayList;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;

/**
 * The running background task at the right of the status bar: what it does, its progress and a
 * Cancel button; hidden while nothing runs. EDT only.
 */
final class TaskStrip extends JPanel {
    private final JLabel title = new JLabel();
    private final JProgressBar bar = new JProgressBar(0, 100);
    private final JButton cancel = new JButton("Cancel");
    private final List<BackgroundTask<?>> running = new ArrayList<>();
    /** A task shows only once it has run this long: most finish sooner, and the bar would flicker. */
    private final javax.swing.Timer delay = new javax.swing.Timer(250, e -> {
        due = true;
        refresh();
    });

    private boolean due;

    TaskStrip() {
        super(new FlowLayout(FlowLayout.RIGHT, 6, 2));
        setBorder(BorderFactory.createEmptyBorder(0, 0, 0, 4));
        title.setName("task.title");
        bar.setName("task.progress");
        bar.setPreferredSize(new java.awt.Dimension(110, bar.getPreferredSize().height));
        cancel.setName("task.cancel");
        cancel.putClientProperty("JButton.buttonType", "toolBarButton");
        cancel.addActionListener(e -> {
            if (!running.isEmpty()) {
                running.get(running.size() - 1).cancelTask();
            }
        });
        add(title);
        add(bar);
        add(cancel);
        setVisible(false);
        delay.setRepeats(false);
    }

    void add(BackgroundTask<?> t) {
        running.add(t);
        // called on the EDT: SwingWorker fires its property changes there
        t.addPropertyChangeListener(e -> {
            if ("state".equals(e.getPropertyName()) && t.isDone()) {
                running.remove(t);
            }
            refresh();
        });
        if (!due) {
            delay.restart();
        }
        refresh();
    }

    /** The task shown (the newest still running), or null. */
    BackgroundTask<?> current() {
        running.removeIf(BackgroundTask::isDone);
        return running.isEmpty() ? null : running.get(running.size() - 1);
    }

    private void refresh() {
        BackgroundTask<?> t = current();
        if (t == null) {
            due = false;
            delay.stop();
        }
        setVisible(due);
        if (due) {
            cancel.setEnabled(t.isCancellable());
            title.setText(t.title() + (running.size() > 1 ? " (+" + (running.size() - 1) + ")" : ""));
            bar.setIndeterminate(!t.determinate());
            bar.setValue(t.getProgress());
        }
        revalidate();
    }
}
