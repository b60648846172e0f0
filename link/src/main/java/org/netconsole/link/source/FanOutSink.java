package org.netconsole.link.source;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.SourceStatus;

/**
 * Hands a source's bytes and status to several sinks (decoder, recorder, gateway), in the order
 * they were added, on the source's reader thread. Sinks can be added and removed while the source
 * runs (the GUI's "share this connection" toggle adds a gateway to a running source). A sink that
 * throws is not allowed to starve the others: the exception goes to the error handler.
 */
public final class FanOutSink implements ByteSink {

    /** Told when a sink throws; called on the reader thread. */
    @FunctionalInterface
    public interface ErrorHandler {
        void onError(ByteSink sink, RuntimeException e);
    }

    private final List<ByteSink> sinks = new CopyOnWriteArrayList<>();
    private final ErrorHandler errors;

    public FanOutSink(ErrorHandler errors, ByteSink... initial) {
        this.errors = errors;
        sinks.addAll(List.of(initial));
    }

    public void add(ByteSink sink) {
        sinks.add(sink);
    }

    public void remove(ByteSink sink) {
        sinks.remove(sink);
    }

    @Override
    public void onBytes(byte[] data, int off, int len, long timeMicros) {
        for (ByteSink s : sinks) {
            try {
                s.onBytes(data, off, len, timeMicros);
            } catch (RuntimeException e) {
                errors.onError(s, e);
            }
        }
    }

    @Override
    public void onStatus(SourceStatus status) {
        for (ByteSink s : sinks) {
            try {
                s.onStatus(status);
            } catch (RuntimeException e) {
                errors.onError(s, e);
            }
        }
    }
}
