package org.netconsole.link.source;

import java.io.ByteArrayOutputStream;
import java.util.List;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.wire.Frame;
import org.netconsole.core.wire.FrameDecoder;

/** Keeps what a source delivers: bytes, decoded frames, statuses, the threads and times seen. */
public final class CollectingSink implements ByteSink {
    public final List<Frame> frames = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
    public final List<SourceStatus> statuses = new java.util.concurrent.CopyOnWriteArrayList<>();
    public final List<Long> times = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
    public final List<String> threads = java.util.Collections.synchronizedList(new java.util.ArrayList<>());
    private final ByteArrayOutputStream bytes = new ByteArrayOutputStream();
    private final FrameDecoder decoder = new FrameDecoder(frames::add);

    @Override
    public void onBytes(byte[] data, int off, int len, long timeMicros) {
        synchronized (bytes) {
            bytes.write(data, off, len);
        }
        times.add(timeMicros);
        threads.add(Thread.currentThread().getName());
        decoder.feed(data, off, len, timeMicros);
    }

    @Override
    public void onStatus(SourceStatus status) {
        statuses.add(status);
        threads.add(Thread.currentThread().getName());
    }

    public byte[] bytes() {
        synchronized (bytes) {
            return bytes.toByteArray();
        }
    }

    public int size() {
        synchronized (bytes) {
            return bytes.size();
        }
    }

    public long count(SourceStatus.State s) {
        return statuses.stream().filter(x -> x.state() == s).count();
    }

    public SourceStatus last() {
        return statuses.isEmpty() ? null : statuses.get(statuses.size() - 1);
    }
}
