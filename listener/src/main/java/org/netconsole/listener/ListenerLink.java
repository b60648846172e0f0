package org.netconsole.listener;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.function.Consumer;
import org.netconsole.core.msg.PacketDecoder;
import org.netconsole.core.msg.ReceivedPacket;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.DecoderCounters;
import org.netconsole.core.wire.Dialect;
import org.netconsole.link.heard.DumpTracker;
import org.netconsole.link.record.SessionRecorder;
import org.netconsole.listener.control.ControlClient;

/**
 * The sniffer base station's link, wired once for the GUI and the CLI: bytes from the source go to
 * the recorder (capture, then JSON Lines per packet) and the decoder; packets go to the dump
 * tracker, the control client and any listeners; commands go back out through the same source.
 * Threads: the source's reader thread calls everything registered here; start/close from any thread.
 */
public final class ListenerLink implements ByteSink, AutoCloseable {
    private final ByteSource source;
    private final SessionRecorder recorder;
    private final DumpTracker tracker;
    private final PacketDecoder decoder;
    private final ScheduledExecutorService scheduler;
    private final ControlClient control;
    private final List<Consumer<ReceivedPacket>> packetListeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<SourceStatus>> statusListeners = new CopyOnWriteArrayList<>();
    private volatile SourceStatus status;

    /**
     * @param recorder where to record, or null not to
     * @param dialect  the dialect commands are sent in (both are decoded)
     */
    public ListenerLink(
            ByteSource source,
            SessionRecorder recorder,
            DumpTracker tracker,
            Dialect dialect,
            java.time.Duration ackWait,
            int resends) {
        this.source = source;
        this.recorder = recorder;
        this.tracker = tracker;
        this.scheduler = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "listener-control");
            t.setDaemon(true);
            return t;
        });
        this.control =
                new ControlClient(source::write, dialect, scheduler, ackWait, resends, ControlClient.seqFromClock());
        this.decoder = new PacketDecoder(this::onPacket, control::onFrame, null);
    }

    public ListenerLink(ByteSource source, SessionRecorder recorder, DumpTracker tracker) {
        this(source, recorder, tracker, Dialect.TINYOS1, ControlClient.DEFAULT_ACK_WAIT, ControlClient.DEFAULT_RESENDS);
    }

    public void start() throws java.io.IOException {
        source.start(this);
    }

    public void addPacketListener(Consumer<ReceivedPacket> l) {
        packetListeners.add(l);
    }

    public void addStatusListener(Consumer<SourceStatus> l) {
        statusListeners.add(l);
    }

    @Override
    public void onBytes(byte[] data, int off, int len, long timeMicros) {
        if (recorder != null) {
            recorder.onBytes(data, off, len, timeMicros); // raw bytes first: the capture is the authority
        }
        decoder.onBytes(data, off, len, timeMicros);
    }

    private void onPacket(ReceivedPacket p) {
        if (recorder != null) {
            recorder.onPacket(p);
        }
        tracker.accept(p);
        control.onPacket(p);
        for (Consumer<ReceivedPacket> l : packetListeners) {
            l.accept(p);
        }
    }

    @Override
    public void onStatus(SourceStatus s) {
        status = s;
        for (Consumer<SourceStatus> l : statusListeners) {
            l.accept(s);
        }
    }

    public SourceStatus status() {
        return status;
    }

    public ControlClient control() {
        return control;
    }

    public DumpTracker tracker() {
        return tracker;
    }

    public SessionRecorder recorder() {
        return recorder;
    }

    public ByteSource source() {
        return source;
    }

    /** Decoder counters; read them on the reader thread or after close (they are not synchronized). */
    public DecoderCounters counters() {
        return decoder.frameCounters();
    }

    @Override
    public void close() {
        source.close();
        scheduler.shutdownNow();
        if (recorder != null) {
            try {
                recorder.close();
            } catch (java.io.IOException e) {
                // the data is already with the OS (written per packet); only the final fsync failed
            }
        }
    }
}
