package org.netconsole.maps.export;

import java.io.IOException;
import java.io.OutputStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.FutureTask;

/**
 * The second half of a day's rows (a CSV's, the GeoJSON's positions) built on a thread of its own while the caller
 * writes the first: each row depends on its point alone, so the bytes are the same as one thread's. Kept in the
 * blocks they came in until {@link #writeTo}.
 */
final class SecondHalf {
    /** Rows {@code from} to {@code to} (exclusive), all of them written to {@code out}. */
    interface Rows {
        void write(int from, int to, OutputStream out) throws IOException;
    }

    /** Rows from which a file is split in two halves built at once (a walk of a few minutes is written whole). */
    static final int SPLIT_ROWS = 20_000;

    private final FutureTask<Blocks> task;

    private SecondHalf(FutureTask<Blocks> task) {
        this.task = task;
    }

    /** Whether {@code rows} rows are split: from {@code splitRows} (tests: any) and on two cores or more. */
    static boolean splits(int rows, int splitRows) {
        return rows >= splitRows && Runtime.getRuntime().availableProcessors() >= 2;
    }

    /** Starts building rows {@code from} to {@code to} on a daemon thread named {@code thread}. */
    static SecondHalf start(String thread, Rows rows, int from, int to) {
        // not a lambda: a cold JVM links each for milliseconds, here at the end of process
        FutureTask<Blocks> task = new FutureTask<>(new Callable<>() {
            @Override
            public Blocks call() throws IOException {
                Blocks b = new Blocks();
                rows.write(from, to, b);
                return b;
            }
        });
        Thread t = new Thread(task, thread);
        t.setDaemon(true);
        t.start();
        return new SecondHalf(task);
    }

    /** Waits for the rows (through interrupts, which are kept) and writes them; their failure as this thread's. */
    void writeTo(OutputStream out) throws IOException {
        for (byte[] block : join().blocks) {
            out.write(block);
        }
    }

    private Blocks join() throws IOException {
        boolean interrupted = false;
        try {
            while (true) {
                try {
                    return task.get();
                } catch (InterruptedException e) {
                    interrupted = true;
                } catch (ExecutionException e) {
                    Throwable c = e.getCause();
                    if (c instanceof IOException io) {
                        throw io;
                    }
                    if (c instanceof RuntimeException r) {
                        throw r;
                    }
                    if (c instanceof Error r) {
                        throw r;
                    }
                    throw new IOException(c);
                }
            }
        } finally {
            if (interrupted) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /** The bytes written to it, kept in the blocks they came in. */
    private static final class Blocks extends OutputStream {
        final List<byte[]> blocks = new ArrayList<>();

        @Override
        public void write(int b) {
            blocks.add(new byte[] {(byte) b});
        }

        @Override
        public void write(byte[] b, int off, int len) {
            blocks.add(Arrays.copyOfRange(b, off, off + len));
        }
    }
}
