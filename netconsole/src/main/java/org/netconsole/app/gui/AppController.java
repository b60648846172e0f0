package org.netconsole.app.gui;

import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;
import org.netconsole.app.model.DialectChoice;
import org.netconsole.app.model.LiveModel;
import org.netconsole.app.model.ModelSnapshot;
import org.netconsole.app.model.SnapshotPublisher;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.link.record.RecorderHealth;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.link.replay.ReplaySource;
import org.netconsole.link.replay.Timeline;

/**
 * Wires one byte source at a time to the model, the recorder and the window; no Swing
 * components, so it is tested without a display. {@link #connect}, {@link #replay}, {@link #stop},
 * {@link #share} and {@link #close} open or close links and files and may take seconds: the window
 * calls them on its link thread, never on the EDT; {@link #sourceInfo} and {@link #sharing} may be
 * read from any thread. A live source is recorded (capture + JSON Lines,
 * flushed per packet, in a new folder per connection, created with the first byte received, so a
 * connect that fails or a link that never sends leaves no empty folder); a replay is not, its file
 * is the record.
 */
public final class AppController implements AutoCloseable {

    /** What the window shows about the source; immutable. */
    public record SourceInfo(
            String description, boolean live, ReplaySource replay, Path recordingFolder, String recordingError) {}

    private final LiveModel model = new LiveModel();
    private volatile Path recordingBase;
    private final Consumer<ModelSnapshot> edtSnapshots;
    private final AtomicReference<ModelSnapshot> pending = new AtomicReference<>();
    private final SnapshotPublisher publisher;
    private final AtomicReference<SourceInfo> info =
            new AtomicReference<>(new SourceInfo("no source", false, null, null, null));
    private ByteSource source;
    private Recording recorder;
    private volatile RecorderHealth recorderHealth;
    private volatile boolean live;
    private final java.util.List<ByteSink> extraSinks = new java.util.concurrent.CopyOnWriteArrayList<>();
    // volatile: the EDT asks sharing() while a connect may hold the lock for seconds
    private volatile org.netconsole.app.gateway.Gateway gateway;

    /**
     * @param recordingBase folder under which each live connection gets its own recording folder;
     *                      null records nothing (tests of replay only)
     * @param edtSnapshots  called on the EDT with the newest snapshot, at most 30 times a second
     */
    public AppController(Path recordingBase, Consumer<ModelSnapshot> edtSnapshots) {
        this.recordingBase = recordingBase;
        this.edtSnapshots = edtSnapshots;
        this.publisher = new SnapshotPublisher(
                model,
                SnapshotPublisher.MAX_HZ,
                () -> live ? System.currentTimeMillis() * 1000 : Long.MIN_VALUE,
                this::publish);
    }

    /** Called on the publisher thread; hands the EDT only the newest snapshot, never a queue of them. */
    private void publish(ModelSnapshot s) {
        if (pending.getAndSet(s) == null) {
            SwingUtilities.invokeLater(() -> {
                ModelSnapshot latest = pending.getAndSet(null);
                if (latest != null) {
                    edtSnapshots.accept(latest);
                }
            });
        }
    }

    public LiveModel model() {
        return model;
    }

    public SourceInfo sourceInfo() {
        return info.get();
    }

    /** Where the next live connection records (a connection in progress keeps its folder). Any thread. */
    public void setRecordingBase(Path base) {
        recordingBase = base;
    }

    public Path recordingBase() {
        return recordingBase;
    }

    public void setDialect(DialectChoice d) {
        model.setDialect(d);
    }

    /** Replays a recorded timeline at {@code speed}; the model starts afresh. */
    public synchronized ReplaySource replay(Timeline timeline, double speed) throws IOException {
        stop();
        model.reset();
        ReplaySource r = new ReplaySource(timeline, speed);
        r.setRewindListener(model::reset);
        source = r;
        live = false;
        recorderHealth = null;
        info.set(new SourceInfo(timeline.describe(), false, r, null, null));
        r.start(model);
        return r;
    }

    /**
     * Connects a live source; everything it delivers is recorded in a new folder under the recording
     * base as it is when the connection opens, created when the first byte arrives.
     */
    public synchronized void connect(ByteSource s) throws IOException {
        stop();
        model.reset();
        Path base = recordingBase;
        if (base != null) {
            writableFolder(base); // a base that cannot take recordings refuses the connection, before any data
        }
        Recording rec = base == null ? null : new Recording(base);
        recorder = rec;
        recorderHealth = null;
        source = s;
        live = true;
        if (rec != null) {
            model.addPacketListener(r -> rec.onPacket(r.received()));
        }
        try {
            start(s, rec);
            // live only once the link is open: while it opens, the window offers Cancel, not Disconnect
            info.set(new SourceInfo(
                    s.describe(), true, null, rec == null ? null : rec.folder(), rec == null ? null : rec.error()));
        } catch (IOException | RuntimeException e) {
            // a link that did not open leaves nothing live behind: the window goes back to Connect
            stop();
            info.set(new SourceInfo(s.describe() + ": not connected", false, null, null, null));
            throw e;
        }
    }

    /** The recording base exists (made if missing) and can be written to, or an IOException says why. */
    private static void writableFolder(Path base) throws IOException {
        try {
            java.nio.file.Files.createDirectories(base);
        } catch (IOException e) {
            throw new IOException("cannot record under " + base + ": " + e.getMessage(), e);
        }
        if (!java.nio.file.Files.isWritable(base)) {
            throw new IOException("cannot record under " + base + ": not writable");
        }
    }

    private void start(ByteSource s, Recording rec) throws IOException {
        s.start(new ByteSink() {
            /** Called on the source's reader thread: record first, so a crash in the model loses nothing. */
            @Override
            public void onBytes(byte[] data, int off, int len, long timeMicros) {
                if (rec != null) {
                    rec.onBytes(data, off, len, timeMicros);
                }
                model.onBytes(data, off, len, timeMicros);
                for (ByteSink x : extraSinks) {
                    x.onBytes(data, off, len, timeMicros);
                }
            }

            /** Called on the source's reader thread. */
            @Override
            public void onStatus(SourceStatus status) {
                model.onStatus(status);
                for (ByteSink x : extraSinks) {
                    x.onStatus(status);
                }
            }
        });
    }

    /** Called on the recording thread; a recording that failed once keeps its error shown (the hole stays). */
    private void recorderHealthChanged(RecorderHealth h) {
        recorderHealth = h;
        if (!h.ok()) {
            String why = h.state() == RecorderHealth.State.FAILING
                    ? h.error() + "; received data is being lost"
                    : String.format(
                            java.util.Locale.ROOT,
                            "%s, then resumed; %,d bytes and %,d packets missed, "
                                    + "the hole is marked in the recording",
                            h.error(),
                            h.bytesMissed(),
                            h.packetsMissed());
            info.updateAndGet(i -> new SourceInfo(i.description(), i.live(), i.replay(), i.recordingFolder(), why));
        }
    }

    /** The current (or last) recording's health, for the status bar's badge; null when nothing is recorded. */
    public RecorderHealth recorderHealth() {
        return recorderHealth;
    }

    private void recordingFailed(String message) {
        info.updateAndGet(i -> i.recordingError() != null
                ? i
                : new SourceInfo(i.description(), i.live(), i.replay(), i.recordingFolder(), message));
    }

    /**
     * One connection's recording: the folder and its files are made when the first byte arrives (on the
     * reader thread), so a connect that fails or a link that stays silent leaves nothing on disk.
     */
    private final class Recording {
        private final Path base;
        private SessionRecorder recorder;
        private boolean failed;
        private String error;

        Recording(Path base) {
            this.base = base;
        }

        /** The first recording error, or null. */
        synchronized String error() {
            return error;
        }

        private void failed(String message) {
            if (error == null) {
                error = message;
            }
            recordingFailed(message);
        }

        /** The folder once created, else null. */
        synchronized Path folder() {
            return recorder == null ? null : recorder.folder();
        }

        /** Called on the reader thread. */
        synchronized void onBytes(byte[] data, int off, int len, long timeMicros) {
            if (recorder == null && !failed) {
                try {
                    recorder = SessionRecorder.inNewFolder(base);
                    recorderHealth = recorder.health();
                    recorder.addHealthListener(AppController.this::recorderHealthChanged);
                    Path dir = recorder.folder();
                    info.updateAndGet(i -> i.live() || i.replay() == null
                            ? new SourceInfo(i.description(), i.live(), i.replay(), dir, i.recordingError())
                            : i);
                } catch (IOException e) {
                    failed = true;
                    failed("cannot create a recording folder under " + base + ": " + e.getMessage());
                }
            }
            if (recorder != null) {
                recorder.onBytes(data, off, len, timeMicros); // never throws: a failure shows in its health
            }
        }

        /** Called on the reader thread, after the bytes the packet came in. */
        synchronized void onPacket(org.netconsole.core.msg.ReceivedPacket p) {
            if (recorder != null) {
                recorder.onPacket(p); // never throws: a failure shows in its health
            }
        }

        synchronized void close() throws IOException {
            if (recorder != null) {
                recorder.close();
            }
        }
    }

    /**
     * "Share this connection": serves the live link to SerialForwarder clients (TinyOS 1.x and 2.x
     * on their default ports, loopback, read-only, so no client can write to the motes).
     * Returns a one-line description of what is served.
     */
    public synchronized String share(boolean on, java.util.function.Consumer<String> log) throws IOException {
        if (!on) {
            if (gateway != null) {
                extraSinks.remove(gateway);
                gateway.close();
                gateway = null;
            }
            return "not shared";
        }
        if (!live) {
            throw new IOException("only a live link can be shared");
        }
        if (gateway == null) {
            var cfg = org.netconsole.app.gateway.GatewayConfig.defaults();
            org.netconsole.app.gateway.Gateway g = new org.netconsole.app.gateway.Gateway(cfg, null, log);
            g.start();
            gateway = g;
            extraSinks.add(g);
        }
        return "shared read-only on sf@localhost:" + gateway.port(org.netconsole.link.sf.SfVersion.V1) + " (1.x) and "
                + gateway.port(org.netconsole.link.sf.SfVersion.V2) + " (2.x)";
    }

    /** Any thread; never waits for a connect or disconnect in progress. */
    public boolean sharing() {
        return gateway != null;
    }

    /** Closes the current source and its recording (flushed to disk). */
    public synchronized void stop() {
        try {
            share(false, m -> {});
        } catch (IOException e) {
            // closing never fails
        }
        if (source != null) {
            source.close();
            source = null;
        }
        live = false;
        if (recorder != null) {
            try {
                recorder.close();
            } catch (IOException e) {
                recordingFailed(e.getMessage());
            }
            recorder = null;
        }
        model.clearPacketListeners();
        info.updateAndGet(i -> new SourceInfo(i.description(), false, null, i.recordingFolder(), i.recordingError()));
    }

    @Override
    public void close() {
        stop();
        publisher.close();
    }
}
