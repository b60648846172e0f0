package org.netconsole.app.model;

import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.function.LongSupplier;

/**
 * Publishes {@link LiveModel} snapshots at most {@code maxHz} times a second, and only when
 * something changed: a burst of thousands of packets costs the EDT one repaint per frame.
 */
public final class SnapshotPublisher implements AutoCloseable {
    /** Fastest the window is repainted for data: the display's frame rate is no faster to read. */
    public static final double MAX_HZ = 30.0;

    private final ScheduledExecutorService timer;

    /**
     * @param listener called on the publisher's own thread (never the EDT): a GUI wraps it in invokeLater
     * @param liveClock when non-null, read each tick and fed to {@link LiveModel#advanceClock} (live links)
     */
    public SnapshotPublisher(LiveModel model, double maxHz, LongSupplier liveClock, Consumer<ModelSnapshot> listener) {
        if (!(maxHz > 0 && maxHz <= MAX_HZ)) {
            throw new IllegalArgumentException("rate " + maxHz + " Hz is outside (0, " + MAX_HZ + "]");
        }
        timer = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "snapshot-publisher");
            t.setDaemon(true);
            return t;
        });
        long periodMicros = Math.round(1e6 / maxHz);
        timer.scheduleAtFixedRate(
                () -> {
                    if (liveClock != null) {
                        model.advanceClock(liveClock.getAsLong());
                    }
                    if (model.dirty()) {
                        listener.accept(model.snapshot());
                    }
                },
                0,
                periodMicros,
                TimeUnit.MICROSECONDS);
    }

    @Override
    public void close() {
        timer.shutdownNow();
    }
}
