package org.netconsole.app.gui;

import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Executor;
import java.util.function.Consumer;
import javax.swing.SwingWorker;

/**
 * Work the EDT must not wait for (opening a link, closing one, writing an export, listing maps), in a
 * SwingWorker with progress and cancel, as OpenRocket runs its simulations: the {@link TaskStrip}
 * shows it with a Cancel button while it runs. Cancel interrupts the work and calls
 * {@code onCancel} at once; a body that cannot stop (a socket connect) finishes on its own later and
 * its result is then given to {@code onLateResult} (to close what it opened), never to onSuccess.
 *
 * <p>Threads: the body runs on the executor's thread; every callback runs on the EDT.
 *
 * @param <T> the result
 */
final class BackgroundTask<T> extends SwingWorker<T, Void> {

    /** The work, on a worker thread; it may report progress and should poll {@link Progress#cancelled}. */
    @FunctionalInterface
    interface Body<T> {
        T run(Progress progress) throws Exception;
    }

    /** What the body sees of its task; callable from the worker thread. */
    interface Progress {
        /** 0..100; a task that never calls it is shown as running, without a percentage. */
        void percent(int p);

        boolean cancelled();
    }

    private final String title;
    private final Body<T> body;
    private Consumer<T> onSuccess = t -> {};
    private Consumer<Throwable> onFailure = e -> {};
    private Runnable onCancel = () -> {};
    private Consumer<T> onLateResult = t -> {};
    private Runnable onDone = () -> {};
    private volatile boolean cancelRequested;
    private volatile boolean determinate;
    private boolean interrupt = true;
    private boolean cancellable = true;

    BackgroundTask(String title, Body<T> body) {
        this.title = title;
        this.body = body;
    }

    String title() {
        return title;
    }

    boolean determinate() {
        return determinate;
    }

    /** Called on the EDT with the result. */
    BackgroundTask<T> onSuccess(Consumer<T> c) {
        onSuccess = c;
        return this;
    }

    /** Called on the EDT with the cause when the body threw. */
    BackgroundTask<T> onFailure(Consumer<Throwable> c) {
        onFailure = c;
        return this;
    }

    /** Called on the EDT as soon as the operator (or a newer task) cancels. */
    BackgroundTask<T> onCancel(Runnable r) {
        onCancel = r;
        return this;
    }

    /** Called on the EDT after onSuccess or onFailure (not after a cancel). */
    BackgroundTask<T> addDone(Runnable r) {
        onDone = r;
        return this;
    }

    /** Called on the worker thread with a result that arrived after cancel (close it there). */
    BackgroundTask<T> onLateResult(Consumer<T> c) {
        onLateResult = c;
        return this;
    }

    /**
     * Whether Cancel interrupts the body (the default). Off for work an interrupt would damage, such as
     * opening a link and its recording: that body finishes and {@code onLateResult} undoes it.
     */
    BackgroundTask<T> interruptible(boolean on) {
        interrupt = on;
        return this;
    }

    /** Whether the strip offers Cancel (not for closing a link: there is nothing to go back to). */
    BackgroundTask<T> cancellable(boolean on) {
        cancellable = on;
        return this;
    }

    boolean isCancellable() {
        return cancellable;
    }

    /** Starts on SwingWorker's own threads, shown in {@code strip} (null: not shown). */
    BackgroundTask<T> start(TaskStrip strip) {
        if (strip != null) {
            strip.add(this);
        }
        execute();
        return this;
    }

    /** Starts on {@code executor} (a link's own thread keeps connect and disconnect in order), shown in {@code strip}. */
    BackgroundTask<T> start(TaskStrip strip, Executor executor) {
        if (strip != null) {
            strip.add(this);
        }
        executor.execute(this);
        return this;
    }

    /** Cancels; called on the EDT (the strip's Cancel button). */
    void cancelTask() {
        if (!isDone() && !cancelRequested) {
            cancelRequested = true;
            cancel(interrupt);
            onCancel.run();
        }
    }

    @Override
    protected T doInBackground() throws Exception {
        T result = body.run(new Progress() {
            @Override
            public void percent(int p) {
                determinate = true;
                setProgress(Math.max(0, Math.min(100, p)));
            }

            @Override
            public boolean cancelled() {
                return cancelRequested || Thread.currentThread().isInterrupted();
            }
        });
        if (cancelRequested && result != null) {
            onLateResult.accept(result);
        }
        return result;
    }

    @Override
    protected void done() {
        if (cancelRequested || isCancelled()) {
            return;
        }
        try {
            onSuccess.accept(get());
        } catch (ExecutionException e) {
            onFailure.accept(e.getCause());
        } catch (CancellationException e) {
            return; // cancelled: onCancel has run
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        onDone.run();
    }
}
