package org.netconsole.link.replay;

import org.netconsole.core.source.ByteSink;
import org.netconsole.core.source.ByteSource;
import org.netconsole.core.source.SourceStatus;

/**
 * Replays a {@link Timeline} through the same {@link ByteSink} path as a live link, stamped with
 * the recorded times: 1x, 10x or full speed, pause, and seek. A seek backwards calls the rewind
 * listener (so the model can forget what it saw) and re-delivers from the start at full speed;
 * a seek forwards delivers up to the target at full speed. All delivery is on the replay thread.
 */
public final class ReplaySource implements ByteSource {
    public static final double FULL_SPEED = Double.POSITIVE_INFINITY;
    /** Longest the replay thread sleeps before it looks at pause, seek and speed again. */
    private static final long MAX_WAIT_NANOS = 20_000_000;
    /** Chunks delivered between checks for close/seek when not pacing. */
    private static final int BATCH = 512;

    /** Called on the replay thread before a seek backwards re-delivers from the start. */
    public interface RewindListener {
        void onRewind();
    }

    private final Timeline timeline;
    private final Object lock = new Object();
    private final byte[] buf;
    private double speed;
    private boolean paused;
    private boolean closed;
    private long seekTarget = Long.MIN_VALUE;
    private int next;
    private long anchorWallNanos;
    private long anchorDataMicros;
    private boolean endReported;
    private RewindListener rewindListener = () -> {};
    private Thread thread;

    public ReplaySource(Timeline timeline, double speed) {
        this.timeline = timeline;
        this.buf = new byte[timeline.maxChunk()];
        setSpeed(speed);
    }

    public void setRewindListener(RewindListener l) {
        synchronized (lock) {
            rewindListener = l;
        }
    }

    @Override
    public String describe() {
        return timeline.describe();
    }

    public Timeline timeline() {
        return timeline;
    }

    @Override
    public void start(ByteSink sink) {
        synchronized (lock) {
            if (thread != null) {
                throw new IllegalStateException("already started");
            }
            thread = new Thread(() -> run(sink), "replay " + timeline.describe());
            thread.setDaemon(true);
            thread.start();
        }
    }

    /** {@code factor} times real time; {@link #FULL_SPEED} for as fast as the model takes it. */
    public void setSpeed(double factor) {
        if (!(factor > 0)) {
            throw new IllegalArgumentException("speed must be positive, got " + factor);
        }
        synchronized (lock) {
            speed = factor;
            reanchor();
            lock.notifyAll();
        }
    }

    public double speed() {
        synchronized (lock) {
            return speed;
        }
    }

    public void setPaused(boolean p) {
        synchronized (lock) {
            paused = p;
            reanchor();
            lock.notifyAll();
        }
    }

    public boolean isPaused() {
        synchronized (lock) {
            return paused;
        }
    }

    /** Jumps to data time {@code timeMicros}: everything recorded up to then is delivered at once. */
    public void seek(long timeMicros) {
        synchronized (lock) {
            seekTarget = timeMicros;
            lock.notifyAll();
        }
    }

    public long startMicros() {
        return timeline.size() == 0 ? 0 : timeline.timeMicros(0);
    }

    public long endMicros() {
        return timeline.size() == 0 ? 0 : timeline.timeMicros(timeline.size() - 1);
    }

    /** Data time of the last chunk delivered (the start before any). */
    public long positionMicros() {
        synchronized (lock) {
            return next == 0 ? startMicros() : timeline.timeMicros(next - 1);
        }
    }

    public boolean atEnd() {
        synchronized (lock) {
            return next >= timeline.size();
        }
    }

    private void reanchor() {
        anchorWallNanos = System.nanoTime();
        anchorDataMicros = next == 0 ? startMicros() : timeline.timeMicros(next - 1);
    }

    private void run(ByteSink sink) {
        sink.onStatus(
                new SourceStatus(SourceStatus.State.CONNECTED, "replaying " + timeline.describe(), startMicros()));
        while (true) {
            int from;
            int until;
            boolean rewind = false;
            RewindListener rl;
            synchronized (lock) {
                while (!closed && seekTarget == Long.MIN_VALUE && (paused || next >= timeline.size())) {
                    if (next >= timeline.size() && !endReported) {
                        break;
                    }
                    waitQuietly(0);
                }
                if (closed) {
                    return;
                }
                if (next >= timeline.size() && seekTarget == Long.MIN_VALUE) {
                    endReported = true;
                    from = -1;
                    until = -1;
                } else if (seekTarget != Long.MIN_VALUE) {
                    int target = timeline.indexAfter(seekTarget);
                    seekTarget = Long.MIN_VALUE;
                    if (target < next) {
                        rewind = true;
                        next = 0;
                    }
                    from = next;
                    until = target;
                    endReported = false;
                } else if (speed == FULL_SPEED) {
                    from = next;
                    until = Math.min(timeline.size(), next + BATCH);
                } else {
                    long dueNanos =
                            anchorWallNanos + (long) ((timeline.timeMicros(next) - anchorDataMicros) * 1000 / speed);
                    long wait = dueNanos - System.nanoTime();
                    if (wait > 0) {
                        waitQuietly(Math.min(wait, MAX_WAIT_NANOS));
                        continue;
                    }
                    from = next;
                    until = next + 1;
                }
                rl = rewindListener;
            }
            if (from < 0) {
                sink.onStatus(new SourceStatus(SourceStatus.State.ENDED, "end of " + timeline.describe(), endMicros()));
                continue;
            }
            if (rewind) {
                rl.onRewind();
                sink.onStatus(new SourceStatus(
                        SourceStatus.State.CONNECTED, "replaying " + timeline.describe(), startMicros()));
            }
            for (int i = from; i < until; i++) {
                int n = timeline.chunk(i, buf);
                sink.onBytes(buf, 0, n, timeline.timeMicros(i));
                synchronized (lock) {
                    if (closed) {
                        return;
                    }
                    next = i + 1;
                    if (seekTarget != Long.MIN_VALUE) {
                        break; // a newer seek wins
                    }
                }
            }
            synchronized (lock) {
                if (until - from > 1) {
                    reanchor(); // paced replay continues from where the jump landed
                }
            }
        }
    }

    private void waitQuietly(long nanos) {
        try {
            if (nanos <= 0) {
                lock.wait();
            } else {
                lock.wait(nanos / 1_000_000, (int) (nanos % 1_000_000));
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            closed = true;
        }
    }

    @Override
    public void close() {
        Thread t;
        synchronized (lock) {
            closed = true;
            lock.notifyAll();
            t = thread;
        }
        if (t != null && t != Thread.currentThread()) {
            try {
                t.join(2000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }
}
