package org.netconsole.link.source;

import java.io.IOException;
import java.time.Clock;
import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;
import org.netconsole.core.source.SourceStatus.State;

/**
 * The reader thread shared by the sources that hold one link and get it back when it is lost (a
 * serial port, a SerialForwarder connection). {@link #start} opens the link at once, so an
 * unreachable one is a clear error there; afterwards the reader thread owns it: when a read says
 * the link is lost it reports {@code RECONNECTING}, retries {@link #open} with
 * {@link ReconnectPolicy} backoff (reporting each new error once) and reports {@code CONNECTED}
 * again when the link is back; {@link #close} ends the thread with {@code DISCONNECTED}.
 *
 * <p>Threads: the sink is called on the reader thread only; {@link #link} may be read from any
 * thread (it is null while the link is down).
 *
 * @param <L> the open link
 */
abstract class ReconnectingSource<L> implements ByteSource {
    private final String readerName;
    private final ReconnectPolicy reconnect;
    private final Clock clock;

    private volatile L link;
    private volatile boolean closed;
    private Thread reader;

    ReconnectingSource(String readerName, ReconnectPolicy reconnect, Clock clock) {
        this.readerName = readerName;
        this.reconnect = reconnect;
        this.clock = clock;
    }

    /** Opens a new link; the message of the exception is the one line shown to the user. */
    protected abstract L open() throws IOException;

    protected abstract void closeLink(L l);

    /**
     * One read on the reader thread: delivers what came to the sink and returns null, or returns
     * why the link is lost ("port lost (...)"). Returns within a poll interval so close() is seen.
     */
    protected abstract String readOnce(L l, ByteSink sink);

    /** Called on the reader thread after a lost link is closed, before reconnecting. */
    protected void linkLost() {}

    protected abstract String connectedMessage(L l);

    protected abstract String reconnectedMessage(L l, long downMillis);

    /** The current link, or null while it is down or closed. */
    protected final L link() {
        return link;
    }

    protected final boolean isClosed() {
        return closed;
    }

    protected final long nowMicros() {
        return Micros.now(clock);
    }

    @Override
    public final synchronized void start(ByteSink sink) throws IOException {
        if (reader != null) {
            throw new IllegalStateException(describe() + " already started");
        }
        if (closed) {
            throw new IOException(describe() + " is closed");
        }
        link = open();
        reader = new Thread(() -> run(sink), readerName);
        reader.setDaemon(true);
        reader.start();
    }

    @Override
    public final void close() {
        Thread r;
        synchronized (this) {
            if (closed) {
                return;
            }
            closed = true;
            r = reader;
        }
        L l = link;
        if (l != null) {
            closeLink(l);
        }
        if (r != null && r != Thread.currentThread()) {
            r.interrupt();
            try {
                r.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    private void run(ByteSink sink) {
        sink.onStatus(status(State.CONNECTED, connectedMessage(link)));
        while (!closed) {
            L l = link;
            String lost = readOnce(l, sink);
            if (closed) {
                break;
            }
            if (lost != null) {
                link = null;
                closeLink(l);
                linkLost();
                sink.onStatus(status(State.RECONNECTING, describe() + ": " + lost + ", reconnecting"));
                if (!reconnect(sink)) {
                    break;
                }
            }
        }
        L l = link;
        link = null;
        if (l != null) {
            closeLink(l);
        }
        sink.onStatus(status(State.DISCONNECTED, describe() + ": closed"));
    }

    // Returns true once the link is back, false when closed meanwhile.
    private boolean reconnect(ByteSink sink) {
        long since = System.nanoTime();
        String lastError = null;
        for (int attempt = 0; !closed; attempt++) {
            try {
                Thread.sleep(reconnect.delay(attempt).toMillis());
            } catch (InterruptedException e) {
                if (closed) {
                    return false;
                }
            }
            if (closed) {
                return false;
            }
            try {
                L l = open();
                synchronized (this) {
                    if (closed) {
                        closeLink(l);
                        return false;
                    }
                    link = l;
                }
                long ms = (System.nanoTime() - since) / 1_000_000;
                sink.onStatus(status(State.CONNECTED, reconnectedMessage(l, ms)));
                return true;
            } catch (IOException e) {
                if (!e.getMessage().equals(lastError)) {
                    lastError = e.getMessage();
                    sink.onStatus(status(State.RECONNECTING, lastError + "; retrying"));
                }
            }
        }
        return false;
    }

    private SourceStatus status(State s, String msg) {
        return new SourceStatus(s, msg, nowMicros());
    }
}
